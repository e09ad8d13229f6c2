#!/usr/bin/env bash
# Robust targeting, as issue 15 met it: the sweep of Problem 1's tilt start over 6-16 s in steps
# of 0.25 s converges in every one of its 41 cases. Before, four failed: at starts of 6-6.5 s the
# second guess (-0.005 rad/s) flew into the ground, and at 7.25 s the step fell below tolerance
# with the goal missed by 1.39e-6 rad against a goal_tolerance of 1e-6 rad. Reference:
# interface.md ("Rules of the flight": a trial that fails after a good one is retried closer to
# the best trial so far; a small step is not enough while the goal misses; every trial, failed
# ones included, is reported) and the README's summary keys (`failure`, `reason` of an iterate).
# Every row is checked against the contract's goal (|psi| <= goal_tolerance 1e-6 rad at the
# end), not against recorded numbers, so the test holds for any correct solver.
# shellcheck source=../cli/lib.sh
source "$(dirname "$0")/../cli/lib.sh"

run sweep "$ASCENT" sweep "$PROBLEM1" --vary burn1.tilt.start=6s:16s:0.25s --out "$SCRATCH/starts.csv"
expect_status sweep 0
"$PYTHON" - "$SCRATCH/starts.csv" <<'PY' || fail "not every tilt start converged: $(head -c 1500 "$SCRATCH/starts.csv")"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
assert len(rows) == 41, len(rows)
starts = [float(r["burn1.tilt.start"]) for r in rows]
assert starts == [6 + 0.25 * k for k in range(41)], starts
bad = [(r["case"], r["status"], r["reason"]) for r in rows if r["status"] != "ok"]
assert not bad, bad
for r in rows:
    assert abs(float(r["final_flight_path_angle_rad"])) <= 1e-6, r
PY

# Start 6 s: the second guess hits the ground; the solve steps back, says so on stderr, and keeps
# the failed trial in summary.json with its failure and reason.
run early "$ASCENT" solve "$PROBLEM1" --set 'burn1.tilt.start=6 s' --out "$SCRATCH/early" --format json
expect_status early 0
expect_err_contains early "trial 2: value -0.005 failed: flight failed in stage"
expect_err_contains early "ground impact"
expect_err_contains early "; stepping back to -0.003, halfway to the best trial so far"
"$PYTHON" - "$SCRATCH/early/summary.json" <<'PY' || fail "the failed trial is not in summary.json: $(head -c 1500 "$SCRATCH/early/summary.json")"
import json, sys
d = json.load(open(sys.argv[1]))
t = d["targets"][0]
assert t["converged"] is True, t
second = t["iterations"][1]
assert second["value"] == -0.005 and second["residual"] is None, second
assert second["failure"] == "ground_impact", second
assert second["reason"].startswith("flight failed in stage "), second
assert "ground impact" in second["reason"], second
assert t["iterations"][2]["value"] == -0.003 and "failure" not in t["iterations"][2], t["iterations"][2]
assert all(("failure" in i) == (i["residual"] is None) for i in t["iterations"]), t["iterations"]
PY

# Start 7.25 s: the step fell below tolerance with the goal missed; one more update meets it.
run small_step "$ASCENT" solve "$PROBLEM1" --set 'burn1.tilt.start=7.25 s' --out "$SCRATCH/small" --format json
expect_status small_step 0
"$PYTHON" - "$SCRATCH/small/summary.json" <<'PY' || fail "start 7.25 s: $(head -c 1500 "$SCRATCH/small/summary.json")"
import json, sys
t = json.load(open(sys.argv[1]))["targets"][0]
assert t["converged"] is True and abs(t["residual"]) <= 1e-6, t
steps = [abs(a["value"] - b["value"]) for a, b in zip(t["iterations"], t["iterations"][1:])]
# A step below the 2e-6 tolerance came before the last one: iterating went on past it.
assert any(s < 2e-6 for s in steps[:-1]), steps
PY

finish
