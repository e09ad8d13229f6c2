#!/usr/bin/env bash
# Failures are rows: a sweep with cases that cannot converge or fly completes, writes every row
# (the failed ones with status failed, a reason and empty value columns) and exits 1. Invalid
# input is exit 2 before any case runs, with nothing written. Reference: interface.md ("Sweeps":
# "0 when every case is ok, 1 when any failed, 2 for invalid input"; "A failed row leaves its
# value columns empty"; "Varying a target's own vary path is an input error").
# shellcheck source=../cli/lib.sh
source "$(dirname "$0")/../cli/lib.sh"

# Cases 1-2 fail (a 30 s burn1 cannot hold the 10 s + 25 s tilt window), case 3 allows one
# secant update only (no convergence), case 4 is Run 1 itself.
run failing "$ASCENT" sweep "$PROBLEM1" --vary "burn1.duration=30,120" --vary "targets.1.max_iterations=1,50" \
  --out "$SCRATCH/failing.csv"
expect_status failing 1
expect_err_contains failing "ascent: 3 of 4 cases failed"
"$PYTHON" - "$SCRATCH/failing.csv" <<'PY' || fail "the failed rows are not as the contract says"
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
header, rows = rows[0], rows[1:]
assert header[:5] == ["case", "burn1.duration", "targets.1.max_iterations", "status", "reason"], header
assert [r[0] for r in rows] == ["1", "2", "3", "4"], rows
for r in rows:
    assert len(r) == len(header), r
    if r[0] == "4":
        assert r[3] == "ok" and r[4] == "" and all(r[5:]), r
    else:
        assert r[3] == "failed" and r[4], r
        assert all(v == "" for v in r[5:]), f"a failed row with values: {r}"
assert rows[0][4].startswith("burn1: tilt window ending at 35 s"), rows[0][4]
assert "no convergence in 1 secant updates" in rows[2][4], rows[2][4]
PY
[[ ! -e $SCRATCH/failing.csv.partial ]] || fail "the .partial file was left behind"

# A flight that fails physically: tilting from lift-off (start 0 s) turns the vehicle into the
# ground during the first trial.
run impact "$ASCENT" sweep "$PROBLEM1" --vary "burn1.tilt.start=0,10 s"
expect_status impact 1
grep -q '^1,0,failed,"flight failed in stage burn1 at t = [0-9.]* s: ground impact (altitude -' "$SCRATCH/impact.out" ||
  fail "no ground-impact row: $(out impact)"
grep -q '^2,10,ok,,' "$SCRATCH/impact.out" || fail "the ok case is missing: $(out impact)"

# Invalid input: exit 2, one error line, no output file of any kind.
invalid() {  # NAME EXPECTED_TEXT SWEEP_ARGS...
  local name=$1 text=$2
  shift 2
  run "$name" "$ASCENT" sweep "$@" --out "$SCRATCH/$name.csv"
  expect_status "$name" 2
  expect_err_is_one_error_line "$name"
  expect_err_contains "$name" "$text"
  [[ ! -e $SCRATCH/$name.csv && ! -e $SCRATCH/$name.csv.partial ]] || fail "$name: an output file was written"
}
invalid own_vary "burn1.tilt.amplitude: found the value targets.1 solves for" \
  "$PROBLEM1" --vary "burn1.tilt.amplitude=-0.01,-0.02"
invalid typo "did you mean burn1.duration?" "$PROBLEM1" --vary "burn1.duraton=120"
invalid wrong_unit "a unit of another kind" "$PROBLEM1" --vary "burn1.duration=5 kg"
invalid no_samples "without --samples" "$PROBLEM1" --vary "burn1.duration=normal(120,1)"
invalid backwards "stop before start" "$PROBLEM1" --vary "burn1.duration=130:120:1"
invalid bad_shard "--shard: found \"4/3\"" "$PROBLEM1" --vary "burn1.duration=120" --shard 4/3
invalid zero_shard "--shard: found \"0/3\"" "$PROBLEM1" --vary "burn1.duration=120" --shard 0/3
invalid too_big "at most 1000000000 cases" "$PROBLEM1" --vary "burn1.duration=1:40000:1" --vary "burn2.duration=1:40000:1"
invalid no_mission "no such file" "$SCRATCH/none.yaml" --vary "burn1.duration=120"
run no_vary "$ASCENT" sweep "$PROBLEM1"
expect_status no_vary 2
run zero_jobs "$ASCENT" sweep "$PROBLEM1" --vary "burn1.duration=120" --jobs 0
expect_status zero_jobs 2

finish
