#!/usr/bin/env bash
# Newton's method (a target whose vary is a list), through the CLI: it converges on the shipped
# two-goal mission, and every way it can fail ends with exit 1, one "ascent: " line giving the
# reason, and summary.json with "status": "failed", the termination and every accepted iterate
# (no trajectory, no injection table). Reference: interface.md ("Several variables, several
# goals"; "Exit status"; "Outputs of solve"). The failures are made with --set on
# tests/fixtures/newton/two-tilts.yaml (the two tilt amplitudes of the Table 6 vehicle for
# psi = 0 and 185.2 km at 290 s, from Run 2's values):
# - singular Jacobian: coast2.diameter in place of burn2's amplitude; coast2 flies above 140 km,
#   where rho = 0 (Table 1), so the diameter moves no goal and its Jacobian column is exactly 0;
# - no convergence: max_iterations 1; one update from Run 2's values leaves steps of ~1e-4 rad/s;
# - unreachable goal: 1000 km at 290 s; the vehicle reaches ~380 km at most with psi = 0, so the
#   residuals stall: goal_missed;
# - a trial that fails in the line search is kept in summary.json with its failure and reason.
# Steps below a coarse tolerance (1e-2 rad/s) while the goals still miss no longer fail (they
# did before issue 15): the iteration goes on until the goals hold.
# The other two goal kinds converge too, on the fixture with the altitude goal swapped for a
# range (680 km) or a speed (7.8 km/s): both within 1 m or 1 mm/s, measured in 4 updates.
source "$(dirname "$0")/lib.sh"
FIXTURE="$SOURCE_DIR/tests/fixtures/newton/two-tilts.yaml"
MISSION="$SOURCE_DIR/missions/rally6/fig7-two-goals.yaml"

# Converges: value and residual are lists in the order of vary, the goals named.
run ok "$ASCENT" solve "$MISSION" --out "$SCRATCH/runs/ok" --format json
expect_status ok 0
summary="$SCRATCH/runs/ok/summary.json"
[[ $(json_field "$summary" 'd["targets"][0]["vary"]') == "['burn1.tilt.amplitude', 'burn2.tilt.amplitude']" ]] ||
  fail "vary: $(json_field "$summary" 'd["targets"][0]["vary"]')"
[[ $(json_field "$summary" 'len(d["targets"][0]["value"]), d["targets"][0]["goals"]') == "(2, ['flight_path_angle', 'altitude'])" ]] ||
  fail "value/goals: $(json_field "$summary" 'd["targets"][0]')"
[[ $(json_field "$summary" 'all(len(i["value"]) == 2 and len(i["residual"]) == 2 for i in d["targets"][0]["iterations"])') == True ]] ||
  fail "iterations are not lists of two"
[[ $(json_field "$summary" 'd["targets"][0]["iterations"][0]["value"]') == "[-0.006, -0.007034643]" ]] ||
  fail "the first iterate is not the start"
[[ $(json_field "$summary" 'abs(d["final"]["altitude_km"] - 185.2) < 1e-3 and abs(d["final"]["flight_path_angle_rad"]) < 1e-6') == True ]] ||
  fail "final state misses the goals: $(json_field "$summary" 'd["final"]')"
# The live log: one line per flight, values and residuals as lists.
grep -qE '^targets\.1 \[burn1\.tilt\.amplitude, burn2\.tilt\.amplitude\]  trial 1: values \[-0\.006, -0\.007034643\], residuals \[' \
  "$SCRATCH/ok.err" || fail "no Newton log line: $(head -c 400 "$SCRATCH/ok.err")"
expect_entries "$SCRATCH/runs/ok" "injection-table.csv mission-resolved.yaml summary.json trajectory.csv"

# expect_failure NAME TERMINATION REASON-SUBSTRING --set ...: the fixture fails that way.
expect_failure() {
  local name=$1 termination=$2 reason=$3
  shift 3
  local outdir="$SCRATCH/runs/$name"
  run "$name" "$ASCENT" solve "$FIXTURE" --out "$outdir" "$@"
  expect_status "$name" 1
  expect_entries "$outdir" "summary.json"
  local summary="$outdir/summary.json"
  [[ $(json_field "$summary" 'd["status"], d["termination"]') == "('failed', '$termination')" ]] ||
    fail "$name: $(json_field "$summary" '(d["status"], d["termination"], d.get("reason"))')"
  [[ $(json_field "$summary" 'len(d["targets"][0]["iterations"]) >= 1 and d["targets"][0]["converged"] is False') == True ]] ||
    fail "$name: iterates $(json_field "$summary" 'd["targets"][0]')"
  [[ $(grep -c '^ascent: ' "$SCRATCH/$name.err") == 1 ]] || fail "$name: expected one error line: $(err "$name")"
  expect_err_contains "$name" "ascent: fixture-two-tilts: target 1 ("
  expect_err_contains "$name" "$reason"
  [[ $(json_field "$summary" "'''$reason''' in d['reason']") == True ]] || fail "$name: reason $(json_field "$summary" 'd["reason"]')"
}

expect_failure singular singular_jacobian "the Jacobian is singular at burn1.tilt.amplitude = -0.006 rad/s, coast2.diameter = 3 m" \
  --set 'targets.1.vary=[burn1.tilt.amplitude, coast2.diameter]' --set 'targets.1.start=[-0.006, 3 m]' \
  --set 'targets.1.tolerance=[1e-9, 1e-6 m]'
expect_failure no-convergence max_iterations "no convergence in 1 Newton updates" --set targets.1.max_iterations=1
expect_failure unreachable goal_missed "the goals look unreachable" --set 'targets.1.altitude=1000 km'

# Regression (issue 15): a coarse step tolerance is not convergence while the goals miss.
run coarse "$ASCENT" solve "$FIXTURE" --out "$SCRATCH/runs/coarse" --format json --set 'targets.1.tolerance=[1e-2, 1e-2]'
expect_status coarse 0
[[ $(json_field "$SCRATCH/runs/coarse/summary.json" 'd["targets"][0]["converged"] and abs(d["final"]["altitude_km"] - 185.2) <= 1e-3 and abs(d["final"]["flight_path_angle_rad"]) <= 1e-6') == True ]] ||
  fail "coarse: the goals do not hold: $(json_field "$SCRATCH/runs/coarse/summary.json" 'd["final"]')"

# A range goal and a speed goal: psi = 0 with them, met to their default goal tolerances.
for goal in "range: 680 km|range_km|680" "speed: 7.8 km/s|speed_km_s|7.8"; do
  IFS='|' read -r line key value <<<"$goal"
  name=${key%%_*}
  sed "s|    altitude: 185.2 km|    $line|" "$FIXTURE" >"$SCRATCH/$name.yaml"
  grep -qF "    $line" "$SCRATCH/$name.yaml" || fail "could not put the $name goal into the fixture"
  run "$name" "$ASCENT" solve "$SCRATCH/$name.yaml" --out "$SCRATCH/runs/$name" --format json
  expect_status "$name" 0
  [[ $(json_field "$SCRATCH/runs/$name/summary.json" "d['targets'][0]['goals']") == "['flight_path_angle', '$name']" ]] ||
    fail "$name: goals $(json_field "$SCRATCH/runs/$name/summary.json" "d['targets'][0]['goals']")"
  [[ $(json_field "$SCRATCH/runs/$name/summary.json" "abs(d['final']['$key'] - $value) < 1e-6 and abs(d['final']['flight_path_angle_rad']) < 1e-6") == True ]] ||
    fail "$name: final state misses the goals: $(json_field "$SCRATCH/runs/$name/summary.json" 'd["final"]')"
done

finish
