#!/usr/bin/env bash
# Missions that run but fail: exit 1, one "ascent: " line naming what failed, and an output folder
# holding only summary.json ("status": "failed", reason, every iterate), never a trajectory.
# Reference: interface.md ("Exit status", "Outputs of solve": on exit 1 ... no trajectory). The
# failures are made with --set on problem-1.yaml:
# - targets.1.max_iterations=1: one secant update cannot reach tolerance 2e-6 from the guesses
#   (problem-1 needs several), so the target does not converge;
# - coast1.duration=2000 s: after burn1 (~42 km, 2.2 km/s, climbing) a 2000 s coast falls back
#   to the ground long before it ends, so the very first trial flight hits the ground in coast1.
source "$(dirname "$0")/lib.sh"

# Not converged.
outdir="$SCRATCH/runs/no-convergence"
run max_it "$ASCENT" solve "$PROBLEM1" --out "$outdir" --set targets.1.max_iterations=1
expect_status max_it 1
expect_entries "$SCRATCH/runs" "no-convergence"
expect_entries "$outdir" "summary.json"
summary="$outdir/summary.json"
[[ $(json_field "$summary" 'd["status"]') == failed ]] || fail "status is not failed"
[[ $(json_field "$summary" 'd["termination"]') == max_iterations ]] || fail "termination: $(json_field "$summary" 'd["termination"]')"
[[ $(json_field "$summary" 'len(d["reason"]) > 0') == True ]] || fail "no reason"
# Two guesses and the one secant update allowed: every iterate is kept.
[[ $(json_field "$summary" 'len(d["targets"][0]["iterations"])') == 3 ]] ||
  fail "iterations: $(json_field "$summary" 'd["targets"][0]["iterations"]')"
[[ $(json_field "$summary" 'd["targets"][0]["converged"]') == False ]] || fail "target marked converged"
[[ $(grep -c '^ascent: ' "$SCRATCH/max_it.err") == 1 ]] || fail "expected one error line: $(err max_it)"
expect_err_contains max_it "ascent: rally6-problem-1: target 1 (burn1.tilt.amplitude) failed: "
expect_out_contains max_it "rally6-problem-1: target 1 (burn1.tilt.amplitude) failed: "

# Ground impact, into a folder that holds an earlier good run: afterwards only the failed run's
# summary is there, the old trajectory gone with the rest of that run.
outdir="$SCRATCH/runs/impact"
"$ASCENT" solve "$PROBLEM1" --out "$outdir" >/dev/null 2>&1 || fail "the good run before the impact failed"
[[ -f $outdir/trajectory.csv ]] || fail "the good run wrote no trajectory"
run impact "$ASCENT" solve "$PROBLEM1" --out "$outdir" --set 'coast1.duration=2000 s' --set coast1.intervals=400 --format json
expect_status impact 1
expect_entries "$SCRATCH/runs" "impact no-convergence"
expect_entries "$outdir" "summary.json"
summary="$outdir/summary.json"
[[ $(json_field "$summary" 'd["status"], d["termination"], d["stage"]') == "('failed', 'ground_impact', 'coast1')" ]] ||
  fail "impact summary: $(json_field "$summary" '(d["status"], d["termination"], d.get("stage"))')"
# Burn1 ends at 120 s; the fall takes minutes, and the coast ends at 2120 s.
[[ $(json_field "$summary" '120 < d["time_s"] < 2120') == True ]] || fail "impact time $(json_field "$summary" 'd["time_s"]')"
[[ $(json_field "$summary" 'd["final"] is None') == True ]] || fail "a failed run has a final state"
# Issue 23: the stages it completed (burn1), and where it came down.
[[ $(json_field "$summary" '[s["id"] for s in d["stages"]]') == "['burn1']" ]] ||
  fail "a ground impact's completed stages: $(json_field "$summary" 'd["stages"]')"
[[ $(json_field "$summary" 'sorted(d["impact"]) == ["range_km", "speed_km_s", "time_s"] and d["impact"]["time_s"] == d["time_s"]') == True ]] ||
  fail "a ground impact's impact: $(json_field "$summary" 'd.get("impact")')"
cmp -s "$SCRATCH/impact.out" "$summary" || fail "--format json of a failed run differs from its summary.json"
time_s=$(json_field "$summary" '"{:.6g}".format(d["time_s"])')
[[ $(grep -c '^ascent: ' "$SCRATCH/impact.err") == 1 ]] || fail "expected one error line: $(err impact)"
expect_err_contains impact "ascent: rally6-problem-1: flight failed in stage coast1 at t = $time_s s: "

finish
