#!/usr/bin/env bash
# A shell loop of `ascent solve --set ... --format json` and one `ascent sweep` over the same
# values give the same converged values, bit for bit. Reference: interface.md ("Sweeps", and the
# promise that a sweep case is a full solve); the values are typed the way a user would type them
# in both (with units), and the sweep's CSV numbers and the JSON's are both shortest round-trip,
# so equal doubles print equal and the comparison is exact (==, no tolerance).
# shellcheck source=../cli/lib.sh
source "$(dirname "$0")/../cli/lib.sh"

durations=(117 118 119.5)
radii=("6378.145 km" "6390 km")

run sweep "$ASCENT" sweep "$PROBLEM1" --vary "burn1.duration=117 s,118 s,119.5 s" \
  --vary "environment.earth_radius=6378.145 km,6390 km" --jobs 2
expect_status sweep 0
[[ ! -s $SCRATCH/sweep.err ]] || fail "an all-ok sweep wrote to stderr: $(err sweep)"

case_number=0
for duration in "${durations[@]}"; do
  for radius in "${radii[@]}"; do
    case_number=$((case_number + 1))
    run "solve$case_number" "$ASCENT" solve "$PROBLEM1" --set "burn1.duration=$duration s" \
      --set "environment.earth_radius=$radius" --format json --out "$SCRATCH/solve-$case_number"
    expect_status "solve$case_number" 0
  done
done
[[ $case_number == 6 ]] || fail "the loop ran $case_number solves"

# compare SWEEP_NAME SOLVE_PREFIX CASES: each sweep row against the solve of the same case.
compare() {
  "$PYTHON" - "$SCRATCH" "$1" "$2" "$3" <<'PY' || fail "the sweep $1 and the solves disagree"
import csv, json, sys
scratch, sweep, prefix, cases = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
rows = list(csv.DictReader(open(f"{scratch}/{sweep}.out", newline="")))
assert len(rows) == cases, f"{len(rows)} rows"
bad = 0
for row in rows:
    solved = json.load(open(f"{scratch}/{prefix}{row['case']}.out"))
    pairs = [("target1_value", solved["targets"][0]["value"])]
    pairs += [(f"final_{key}", solved["final"][key])
              for key in ("time_s", "speed_km_s", "flight_path_angle_rad", "altitude_km", "range_km", "mass_kg")]
    for column, want in pairs:
        if float(row[column]) != want:
            print(f"case {row['case']}: {column} {row[column]} in the sweep, {want!r} from solve", file=sys.stderr)
            bad += 1
    assert row["status"] == "ok" and solved["status"] == "ok"
sys.exit(1 if bad else 0)
PY
}
compare sweep solve 6

# The report's IMA option in vehicle form: a payload change moves every stage mass, derived again
# per case, exactly as `solve --set vehicle.payload=...` derives them.
VEHICLE="$SOURCE_DIR/missions/vehicle/table6-problem-1.yaml"
payloads=("9000 lb" "11000 lb")
run payload_sweep "$ASCENT" sweep "$VEHICLE" --vary "vehicle.payload=9000 lb,11000 lb" --jobs 2
expect_status payload_sweep 0
case_number=0
for payload in "${payloads[@]}"; do
  case_number=$((case_number + 1))
  run "payload$case_number" "$ASCENT" solve "$VEHICLE" --set "vehicle.payload=$payload" --format json \
    --out "$SCRATCH/payload-$case_number"
  expect_status "payload$case_number" 0
done
compare payload_sweep payload 2

finish
