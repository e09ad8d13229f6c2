#!/usr/bin/env bash
# Robust targeting (issue 15) through the CLI, on Problem 1 and the Newton fixture, each case a
# regression of a solve that used to fail on its first bad trial. Reference: interface.md ("Rules
# of the flight": a trial that fails physically after a good one is retried closer to the best
# trial so far, a bounded number of times, and every trial, failed ones included, is reported)
# and the README's summary keys (`failure`, `reason` of a failed iterate). The checks are the
# contract's: exit codes, goals met to goal_tolerance (1e-6 rad, 1 m), failed trials kept with
# their reasons; no recorded iterates, so any correct solver passes.
# - a low-thrust upper stage (burn2 at 40000 lbf: thrust/weight 0.33 at its start) whose second
#   guess, -0.01 rad/s, turns it into the ground before the end of burn2: one step back, then it
#   converges (before: exit 1, ground impact in trial 2);
# - a goal below the ground (psi = -1 rad at 290 s): every trial steep enough hits the ground,
#   so the solve creeps to the edge and stops with the ground impact, bounded, not a loop;
# - Newton from [-0.002, -0.002] rad/s: a line-search candidate hits the ground, is kept with its
#   failure, and the solve converges.
source "$(dirname "$0")/lib.sh"
FIXTURE="$SOURCE_DIR/tests/fixtures/newton/two-tilts.yaml"

# failed_iterates_have_reasons SUMMARY: every iterate with a null residual says why, and no other.
failed_iterates_have_reasons() {
  "$PYTHON" - "$1" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["targets"][0]
def failed(i):
    r = i["residual"]
    return r is None or (isinstance(r, list) and all(x is None for x in r))
for i in t["iterations"]:
    assert failed(i) == ("failure" in i), i
    assert failed(i) == ("reason" in i), i
    if failed(i):
        assert i["failure"] in ("ground_impact", "mass_exhausted", "non_finite_state", "no_lift_off",
                                "integration_failed", "parameter_out_of_range"), i
        assert i["reason"], i
PY
}

# Regression: a low-thrust upper stage converges after stepping back from a ground impact.
run low_thrust "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/low" --format json \
  --set 'burn2.vacuum_thrust=40000 lbf' --set 'targets.1.guesses=[-0.001, -0.01]'
expect_status low_thrust 0
expect_err_contains low_thrust "trial 2: value -0.01 failed: flight failed in stage burn2"
expect_err_contains low_thrust "stepping back to -0.0055, halfway to the best trial so far"
[[ $(json_field "$SCRATCH/low/summary.json" 'd["targets"][0]["converged"] and abs(d["final"]["flight_path_angle_rad"]) <= 1e-6 and d["targets"][0]["iterations"][1]["failure"] == "ground_impact"') == True ]] ||
  fail "low_thrust: $(json_field "$SCRATCH/low/summary.json" 'd["targets"][0]')"
failed_iterates_have_reasons "$SCRATCH/low/summary.json" || fail "low_thrust: a failed iterate without its reason"

# A goal below the ground fails with the ground impact, after a bounded number of steps back.
run below "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/below" --set 'targets.1.flight_path_angle=-1 rad'
expect_status below 1
expect_err_contains below "ground impact"
expect_err_contains below "steps back from failed trials)"
[[ $(json_field "$SCRATCH/below/summary.json" 'd["status"], d["termination"]') == "('failed', 'ground_impact')" ]] ||
  fail "below: $(json_field "$SCRATCH/below/summary.json" '(d["termination"], d["reason"])')"
# At most ten steps back after each of the 50 updates, and the two guesses.
[[ $(json_field "$SCRATCH/below/summary.json" 'len(d["targets"][0]["iterations"]) <= 2 + 50 * 11') == True ]] ||
  fail "below: too many trials"
failed_iterates_have_reasons "$SCRATCH/below/summary.json" || fail "below: a failed iterate without its reason"

# Regression: Newton's line search steps back from a failed candidate, which summary.json keeps.
run newton "$ASCENT" solve "$FIXTURE" --out "$SCRATCH/newton" --format json --set 'targets.1.start=[-0.002, -0.002]'
expect_status newton 0
grep -qE '^targets\.1 \[burn1\.tilt\.amplitude, burn2\.tilt\.amplitude\]  trial [0-9]+: values \[.*\] failed: flight failed in stage ' \
  "$SCRATCH/newton.err" || fail "newton: no failed trial in the log: $(head -c 800 "$SCRATCH/newton.err")"
[[ $(json_field "$SCRATCH/newton/summary.json" 'd["targets"][0]["converged"] and sum("failure" in i for i in d["targets"][0]["iterations"]) >= 1 and abs(d["final"]["altitude_km"] - 185.2) <= 1e-3') == True ]] ||
  fail "newton: $(json_field "$SCRATCH/newton/summary.json" 'd["targets"][0]')"
failed_iterates_have_reasons "$SCRATCH/newton/summary.json" || fail "newton: a failed iterate without its reason"

finish
