#!/usr/bin/env bash
# mission-resolved.yaml from outside (issue 12, item 2). Reference: the interface spec's "The
# resolved mission": every solve that ends ok writes it beside summary.json, and solving it flies
# the same trajectory, bit for bit, without iterating; it validates, and with an expect block it
# passes `ascent check`; a failed solve writes none. Every comparison is exact (cmp, ==): the
# file's numbers are shortest round-trip doubles, so there is nothing for a tolerance to absorb.
#
# For every shipped mission and every fixture under tests/fixtures/good and tests/fixtures/newton:
# solve it; if it ends ok, solve its mission-resolved.yaml and require trajectory.csv (and
# injection-table.csv) byte-identical and summary.json identical but for what the first solve
# iterated (mission name, targets, capability, optimization, mission_resolved), and the file valid against the
# schema as another YAML 1.2 reader (ruamel) reads it; if it fails, require no file.
# Then table files named relative to the new file, and an explicitly failed solve.
source "$(dirname "$0")/lib.sh"

cd "$SOURCE_DIR" || exit 2
ok_count=0
failed_count=0
for mission in missions/*/*.yaml tests/fixtures/good/*.yaml tests/fixtures/newton/*.yaml; do
  key=${mission%.yaml}
  key=${key//\//_}
  first="$SCRATCH/runs/$key"
  run "$key" "$ASCENT" solve "$mission" --out "$first"
  status=$(cat "$SCRATCH/$key.rc")
  resolved="$first/mission-resolved.yaml"
  if [[ $status != 0 ]]; then
    [[ $status == 1 ]] || fail "$mission: solve exited $status: $(head -c 400 "$SCRATCH/$key.err")"
    [[ ! -e $resolved ]] || fail "$mission: a failed solve wrote mission-resolved.yaml"
    failed_count=$((failed_count + 1))
    continue
  fi
  ok_count=$((ok_count + 1))
  if [[ ! -f $resolved ]]; then
    fail "$mission: solved ok but wrote no mission-resolved.yaml"
    continue
  fi
  second="$SCRATCH/runs/$key-again"
  run "$key-again" "$ASCENT" solve "$resolved" --out "$second"
  expect_status "$key-again" 0
  cmp -s "$first/trajectory.csv" "$second/trajectory.csv" ||
    fail "$mission: trajectory.csv of mission-resolved.yaml differs: $(cmp "$first/trajectory.csv" "$second/trajectory.csv" 2>&1)"
  if [[ -e $first/injection-table.csv ]]; then
    cmp -s "$first/injection-table.csv" "$second/injection-table.csv" ||
      fail "$mission: injection-table.csv of mission-resolved.yaml differs"
  fi
  "$PYTHON" - "$first/summary.json" "$second/summary.json" "$resolved" "$SOURCE_DIR/schemas/mission.schema.json" <<'PY' ||
import json, sys
import jsonschema
from ruamel.yaml import YAML
first, second = (json.load(open(p)) for p in sys.argv[1:3])
problems = []
# Another YAML 1.2 reader and the schema editors use take the file as the loader does.
document = YAML(typ="safe", pure=True).load(open(sys.argv[3], "rb").read())
for error in jsonschema.Draft7Validator(json.load(open(sys.argv[4]))).iter_errors(document):
    problems.append(f"schema: {'/'.join(map(str, error.absolute_path))}: {error.message[:200]}")
if second["targets"]:
    problems.append(f"the second solve iterated: {len(second['targets'])} target(s)")
if "capability" in second:
    problems.append("the second solve searched a capability")
if second.get("optimization") is not None:
    problems.append("the second solve optimised")
if second["mission"] != first["mission"] + "-resolved":
    problems.append(f"mission {second['mission']!r}, expected {first['mission']!r} + '-resolved'")
# What the first solve iterated, and the mission's own text, aside: everything else is the flight.
for key in sorted((set(first) | set(second)) - {"mission", "targets", "capability", "optimization", "mission_resolved"}):
    if first.get(key) != second.get(key):
        problems.append(f"{key}: {json.dumps(first.get(key))[:200]} then {json.dumps(second.get(key))[:200]}")
for p in problems:
    print("  " + p, file=sys.stderr)
sys.exit(1 if problems else 0)
PY
    fail "$mission: the second summary or the file differs from what it should be (above)"
  run "$key-validate" "$ASCENT" validate "$resolved"
  expect_status "$key-validate" 0
  if grep -q '^expect:' "$resolved"; then
    run "$key-check" "$ASCENT" check "$resolved"
    expect_status "$key-check" 0
    expect_out_contains "$key-check" "PASS $resolved"
  fi
  grep -q '^targets:' "$resolved" && fail "$mission: mission-resolved.yaml still has targets"
  grep -q '^capability:' "$resolved" && fail "$mission: mission-resolved.yaml still has a capability block"
  grep -q '^optimize:' "$resolved" && fail "$mission: mission-resolved.yaml still has an optimize block"
done
# The suite must keep both kinds, or half of this test would pass vacuously.
((ok_count >= 15)) || fail "only $ok_count missions and fixtures solved ok"
((failed_count >= 2)) || fail "only $failed_count fixtures failed"

# Table files, named relative to the written file: the run's folder and the tables move together.
mkdir -p "$SCRATCH/site/mine/tables" "$SCRATCH/site/out"
cat >"$SCRATCH/site/mine/tables/atmo.csv" <<'CSV'
altitude_km,pressure_pa,density_kg_m3
0,101325,1.225
20,5529,0.0889
50,80,0.00103
100,0.032,5.6e-07
CSV
cat >"$SCRATCH/site/mine/tables/aero.csv" <<'CSV'
mach,cd0,cdl,lift_slope
0,0.3,0.1,2
2,0.5,0.2,3
10,0.25,0.1,2
CSV
sed -e 's|^  atmosphere: rally6$|  atmosphere: {model: table, file: tables/atmo.csv}|' \
    -e 's|^  aerodynamics: rally6$|  aerodynamics: {model: table, file: tables/aero.csv}|' \
    -e '/^expect:/,$d' "$PROBLEM1" >"$SCRATCH/site/mine/tabled.yaml"
grep -q 'file: tables/aero.csv' "$SCRATCH/site/mine/tabled.yaml" || fail "the tabled mission was not made"
run tabled "$ASCENT" solve "$SCRATCH/site/mine/tabled.yaml" --out "$SCRATCH/site/out/tabled"
expect_status tabled 0
grep -qF 'file: "../../mine/tables/atmo.csv"' "$SCRATCH/site/out/tabled/mission-resolved.yaml" ||
  fail "the atmosphere table is not named relative to the file: $(grep 'file:' "$SCRATCH/site/out/tabled/mission-resolved.yaml")"
grep -qF 'file: "../../mine/tables/aero.csv"' "$SCRATCH/site/out/tabled/mission-resolved.yaml" ||
  fail "the aerodynamics table is not named relative to the file"
mv "$SCRATCH/site" "$SCRATCH/moved"
run tabled-again "$ASCENT" solve "$SCRATCH/moved/out/tabled/mission-resolved.yaml" --out "$SCRATCH/moved/again"
expect_status tabled-again 0
cmp -s "$SCRATCH/moved/out/tabled/trajectory.csv" "$SCRATCH/moved/again/trajectory.csv" ||
  fail "the tabled mission's resolved file flies another trajectory"

# A failed solve (ground impact in the final flight; a target that does not converge) writes
# its summary only, also where it replaces the folder of a run that wrote a resolved mission.
run impact "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/impact" --set "coast2.duration=5000 s"
expect_status impact 1
expect_entries "$SCRATCH/runs/impact" "summary.json"
run unconverged "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/missions_rally6_problem-1" --set targets.1.max_iterations=1
expect_status unconverged 1
expect_entries "$SCRATCH/runs/missions_rally6_problem-1" "summary.json"

# --set values are flown, and the default output folder of the resolved mission is another.
mkdir -p "$SCRATCH/cwd"
cp "$PROBLEM1" "$SCRATCH/cwd/p1.yaml"
(cd "$SCRATCH/cwd" && "$ASCENT" solve p1.yaml --set "burn2.duration=149 s" >/dev/null 2>&1) ||
  fail "problem 1 with --set burn2.duration did not solve"
grep -qx '    duration: 149' "$SCRATCH/cwd/out/rally6-problem-1/mission-resolved.yaml" ||
  fail "the --set burn2.duration is not in the resolved mission"
(cd "$SCRATCH/cwd" && "$ASCENT" solve out/rally6-problem-1/mission-resolved.yaml >/dev/null 2>&1) ||
  fail "the resolved mission did not solve from its default folder"
expect_entries "$SCRATCH/cwd/out" "rally6-problem-1 rally6-problem-1-resolved"
cmp -s "$SCRATCH/cwd/out/rally6-problem-1/trajectory.csv" "$SCRATCH/cwd/out/rally6-problem-1-resolved/trajectory.csv" ||
  fail "the resolved mission with a --set flies another trajectory"

echo "$ok_count solved ok and round-tripped, $failed_count failed and wrote no resolved mission"
finish
