#!/usr/bin/env bash
# `ascent solve` on a mission that converges: exit 0, the output files, stdout the result only,
# the iteration log on stderr, atomic replacement of an earlier run. Reference: interface.md
# ("Outputs of solve": the CSV header, one row at launch then a start row and one per step for
# each stage; the summary.json keys) and missions/rally6/problem-1.yaml (its intervals).
source "$(dirname "$0")/lib.sh"

outdir="$SCRATCH/runs/p1"
run text "$ASCENT" solve "$PROBLEM1" --out "$outdir"
expect_status text 0
expect_entries "$SCRATCH/runs" "p1"
expect_entries "$outdir" "mission-resolved.yaml summary.json trajectory.csv"

# trajectory.csv. Rows: launch, which is also burn1's start row (one point, one row), then per
# stage one row per step and, from the second stage on, its start row, so that each stage
# boundary appears twice (mass, thrust and alpha jump there): the sum of (1 + intervals).
csv="$outdir/trajectory.csv"
# The contract's 13 columns first, then the extras (the loss budget and the acceleration).
contract_columns="stage,time_s,speed_km_s,flight_path_angle_rad,altitude_km,range_km,mass_kg,alpha_rad,thrust_n,drag_n,lift_n,mach,dynamic_pressure_pa"
extra_columns="ideal_delta_v_km_s,gravity_loss_km_s,drag_loss_km_s,steering_loss_km_s,back_pressure_loss_km_s,acceleration_g"
[[ $(head -1 "$csv") == "$contract_columns,$extra_columns" ]] ||
  fail "CSV header is '$(head -1 "$csv")'"
intervals_sum=0
stage_count=0
for n in $(sed -n 's/^    intervals: \([0-9]*\)$/\1/p' "$PROBLEM1"); do
  intervals_sum=$((intervals_sum + n))
  stage_count=$((stage_count + 1))
done
((stage_count == 4)) || fail "expected problem-1.yaml to have 4 stages with intervals, found $stage_count"
rows=$(($(wc -l <"$csv") - 1))
((rows == stage_count + intervals_sum)) ||
  fail "trajectory.csv has $rows rows, expected $stage_count + $intervals_sum (stage starts, steps)"
[[ $(sed -n 2p "$csv" | cut -d, -f1-3) == "burn1,0,0" ]] || fail "first row is not burn1 at t = 0, v = 0: $(sed -n 2p "$csv")"
[[ $(tail -1 "$csv" | cut -d, -f1-2) == "coast2,290" ]] || fail "last row is not coast2 at t = 290 s: $(tail -1 "$csv")"
awk -F, 'NR > 1 && NF != 19 { exit 1 }' "$csv" || fail "a trajectory row does not have 19 fields"
"$PYTHON" - "$csv" <<'PY' || fail "trajectory.csv stage column or times are not as flown"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["stage"] for r in rows if r["stage"]] == [r["stage"] for r in rows], "empty stage id"
order = []
for r in rows:
    if not order or order[-1] != r["stage"]:
        order.append(r["stage"])
assert order == ["burn1", "coast1", "burn2", "coast2"], order
times = [float(r["time_s"]) for r in rows]
assert times == sorted(times), "time goes backwards"
PY

# summary.json
summary="$outdir/summary.json"
[[ $(json_field "$summary" 'd["status"]') == ok ]] || fail "summary status is not ok"
[[ $(json_field "$summary" 'd["termination"]') == ok ]] || fail "summary termination is not ok"
[[ $(json_field "$summary" 'd["mission"]') == rally6-problem-1 ]] || fail "summary mission name"
[[ $(json_field "$summary" 'd["ascent_version"]') == "$VERSION" ]] || fail "summary ascent_version"
[[ $(json_field "$summary" '[s["id"] for s in d["stages"]]') == "['burn1', 'coast1', 'burn2', 'coast2']" ]] ||
  fail "summary stages: $(json_field "$summary" 'd["stages"]')"
[[ $(json_field "$summary" 'sorted(d["final"])') == "['altitude_km', 'flight_path_angle_rad', 'mass_kg', 'range_km', 'speed_km_s', 'time_s']" ]] ||
  fail "summary final keys"
[[ $(json_field "$summary" 'd["final"] == d["stages"][-1]["end"]') == True ]] || fail "final is not the last stage's end"
[[ $(json_field "$summary" 'd["targets"][0]["converged"] and len(d["targets"][0]["iterations"]) >= 3') == True ]] ||
  fail "the target did not converge through its iterates"
[[ $(json_field "$summary" '"mission_resolved" in d and "reason" not in d') == True ]] || fail "summary keys"
# The last CSV row is the end of the final flight, in the same units.
[[ $(json_field "$summary" 'd["final"]["altitude_km"]') == $("$PYTHON" -c 'import sys; print(float(sys.argv[1]))' "$(tail -1 "$csv" | cut -d, -f5)") ]] ||
  fail "final altitude in summary.json differs from the last CSV row"

# stdout: the text result only; stderr: the iteration log.
expect_out_contains text "rally6-problem-1: ok"
expect_out_contains text "target 1: vary burn1.tilt.amplitude"
expect_out_contains text "stage   time (s)  speed (km/s)  flight-path angle (rad)  altitude (km)  range (km)  mass (kg)"
grep -q '^coast2 ' "$SCRATCH/text.out" || fail "no burnout row for coast2"
grep -q 'XN EQ\.' "$SCRATCH/text.out" && fail "the iteration log leaked into stdout"
expect_err_contains text "targets.1 burn1.tilt.amplitude  trial 1: value -0.001, residual "
expect_err_contains text "targets.1 burn1.tilt.amplitude  XN EQ. "
grep -v '^targets\.1 burn1\.tilt\.amplitude  ' "$SCRATCH/text.err" && fail "stderr has lines other than the log"

# --format json: the summary object, byte for byte what summary.json holds.
run json "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/p1-json" --format json
expect_status json 0
"$PYTHON" -c 'import json,sys; json.load(sys.stdin)' <"$SCRATCH/json.out" || fail "--format json is not valid JSON"
cmp -s "$SCRATCH/json.out" "$SCRATCH/runs/p1-json/summary.json" || fail "--format json differs from summary.json"
cmp -s "$summary" "$SCRATCH/runs/p1-json/summary.json" || fail "two runs of the same mission gave different summaries"
cmp -s "$csv" "$SCRATCH/runs/p1-json/trajectory.csv" || fail "two runs of the same mission gave different trajectories"

# Again into the same folder: replaced whole, no temporary sibling left behind.
echo stale >"$outdir/trajectory.csv"
run again "$ASCENT" solve "$PROBLEM1" --out "$outdir"
expect_status again 0
expect_entries "$SCRATCH/runs" "p1 p1-json"
cmp -s "$outdir/trajectory.csv" "$SCRATCH/runs/p1-json/trajectory.csv" || fail "the rerun did not replace trajectory.csv"

# Default folder out/<name>, relative to the working directory; the mission from stdin.
mkdir "$SCRATCH/cwd"
(cd "$SCRATCH/cwd" && "$ASCENT" solve - <"$PROBLEM1" >"$SCRATCH/stdin.out" 2>"$SCRATCH/stdin.err")
echo $? >"$SCRATCH/stdin.rc"
expect_status stdin 0
expect_entries "$SCRATCH/cwd" "out"
expect_entries "$SCRATCH/cwd/out" "rally6-problem-1"
cmp -s "$SCRATCH/cwd/out/rally6-problem-1/trajectory.csv" "$csv" || fail "the mission read from stdin flew differently"

# --set is applied before the flight: a longer last coast ends the flight 10 s later.
run set "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/p1-set" --set 'coast2.duration=20 s' --format json
expect_status set 0
[[ $(json_field "$SCRATCH/runs/p1-set/summary.json" 'd["final"]["time_s"] == 300') == True ]] ||
  fail "--set coast2.duration was not applied: final time $(json_field "$SCRATCH/runs/p1-set/summary.json" 'd["final"]["time_s"]')"


# StdoutWriteErrorsPassedAsSuccess (fixed): a report that cannot be written (here a full disk) is
# an error, exit 2, not a silent success.
if [[ -w /dev/full ]]; then
  "$ASCENT" schema >/dev/full 2>"$SCRATCH/full.err"
  status=$?
  [[ $status == 2 ]] || fail "ascent schema >/dev/full exited $status, expected 2"
  grep -qF "ascent: cannot write standard output: No space left on device" "$SCRATCH/full.err" ||
    fail "no write error on stderr: $(cat "$SCRATCH/full.err")"
fi

finish
