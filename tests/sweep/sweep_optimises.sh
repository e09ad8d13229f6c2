#!/usr/bin/env bash
# A sweep over an optimise mission optimises every case, and each row is what `ascent solve --set`
# of the same case gives, bit for bit. Reference: interface.md ("Optimal ascent": a sweep row of
# an optimise mission has objective_value, then one value_PATH column per variable, then the final
# columns; "Sweeps": a case is a full solve). The mission is the Table 6 optimal payload (an
# optimisation of 0.02 s); the cases are two launch latitudes. Shortest round-trip on both sides,
# so the comparison is ==.
# shellcheck source=../cli/lib.sh
source "$(dirname "$0")/../cli/lib.sh"

MISSION="$SOURCE_DIR/missions/vehicle/table6-optimal-payload.yaml"
run sweep "$ASCENT" sweep "$MISSION" --vary "launch_site.latitude=0 deg,40 deg" --jobs 2
expect_status sweep 0
head -1 "$SCRATCH/sweep.out" | grep -q '^case,launch_site.latitude,status,reason,objective_value,value_vehicle.payload,value_burn1.tilt.amplitude,value_burn2.tilt.amplitude,value_coast1.duration,final_time_s' ||
  fail "the header is not the contract's: $(head -1 "$SCRATCH/sweep.out")"

for latitude in 0 40; do
  run "solve$latitude" "$ASCENT" solve "$MISSION" --set "launch_site.latitude=$latitude deg" --format json \
    --out "$SCRATCH/solve-$latitude"
  expect_status "solve$latitude" 0
done

"$PYTHON" - "$SCRATCH" <<'PY' || fail "the sweep's rows and the solves disagree"
import csv, json, sys
scratch = sys.argv[1]
rows = list(csv.DictReader(open(f"{scratch}/sweep.out", newline="")))
assert len(rows) == 2, f"{len(rows)} rows"
bad = 0
for row, latitude in zip(rows, (0, 40)):
    solved = json.load(open(f"{scratch}/solve{latitude}.out"))
    o = solved["optimization"]
    assert row["status"] == "ok" and o["status"] == "optimal", (row["status"], o["status"])
    pairs = [("objective_value", o["objective"]["value"])]
    pairs += [(f"value_{v['path']}", v["value"]) for v in o["variables"]]
    pairs += [(f"final_{k}", solved["final"][k]) for k in ("time_s", "speed_km_s", "altitude_km", "mass_kg")]
    for column, want in pairs:
        if float(row[column]) != want:
            print(f"latitude {latitude}: {column} {row[column]} in the sweep, {want!r} from solve", file=sys.stderr)
            bad += 1
# Farther from the equator, less of the Earth's rotation: less payload.
assert float(rows[0]["objective_value"]) > float(rows[1]["objective_value"]) + 100, rows
sys.exit(1 if bad else 0)
PY

# A path the optimiser varies cannot also be swept: an input error, exit 2.
run varied "$ASCENT" sweep "$MISSION" --vary "coast1.duration=10 s,20 s"
expect_status varied 2

finish
