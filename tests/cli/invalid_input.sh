#!/usr/bin/env bash
# Invalid input is exit 2, reported before any flight, and writes nothing. Reference: interface.md
# ("Exit status": 2 invalid input; "Outputs of solve": on exit 2 nothing is written) and the
# brief (an unwritable output path is checked before any flight). "Before any flight" is seen as
# an empty iteration log: the first trial would print "targets.1 ... trial 1".
source "$(dirname "$0")/lib.sh"

expect_nothing_flown() {  # NAME
  grep -q '^targets\.' "$SCRATCH/$1.err" && fail "$1: a trial was flown before the error"
  expect_out_empty "$1"
  expect_err_is_one_error_line "$1"
}

mkdir "$SCRATCH/runs"

# A value that does not parse, given with --set: an invalid mission.
run bad_set "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/p1" --set 'burn1.duration=soon'
expect_status bad_set 2
expect_nothing_flown bad_set
expect_err_contains bad_set "burn1.duration"
expect_entries "$SCRATCH/runs" ""

# --set without "=".
run no_equals "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/p1" --set burn1.duration
expect_status no_equals 2
expect_nothing_flown no_equals
expect_entries "$SCRATCH/runs" ""

# A semantic error: a tilt window that does not fit its stage.
run window "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/p1" --set 'burn1.tilt.start=110 s'
expect_status window 2
expect_nothing_flown window
expect_entries "$SCRATCH/runs" ""

# Regression (issue 11, item 8): a --set of the value a target varies did nothing, silently.
# It is an input error at the target's vary (missions/rally6/problem-1.yaml line 56, column 11),
# for solve and for sweep alike.
run set_of_varied "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/p1" --set burn1.tilt.amplitude=-0.006
expect_status set_of_varied 2
expect_nothing_flown set_of_varied
expect_err_contains set_of_varied "problem-1.yaml:56:11: targets.1.vary: found burn1.tilt.amplitude, which --set"
expect_entries "$SCRATCH/runs" ""
run sweep_set_of_varied "$ASCENT" sweep "$PROBLEM1" --out "$SCRATCH/runs/s.csv" --vary 'burn1.duration=119 s,120 s' \
  --set burn1.tilt.amplitude=-0.006
expect_status sweep_set_of_varied 2
expect_nothing_flown sweep_set_of_varied
expect_err_contains sweep_set_of_varied "targets.1 solves for it"
expect_entries "$SCRATCH/runs" ""

# Unwritable: the output folder's parent is a regular file.
echo "not a folder" >"$SCRATCH/runs/file"
run parent_is_file "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/file/p1"
expect_status parent_is_file 2
expect_nothing_flown parent_is_file
expect_entries "$SCRATCH/runs" "file"

# A folder of files ascent did not write is never replaced, so `--out .` cannot eat a project.
mkdir "$SCRATCH/runs/mine"
echo "precious" >"$SCRATCH/runs/mine/notes.txt"
run foreign "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/mine"
expect_status foreign 2
expect_nothing_flown foreign
expect_err_contains foreign "notes.txt"
expect_entries "$SCRATCH/runs" "file mine"
expect_entries "$SCRATCH/runs/mine" "notes.txt"

# The output folder path is an existing regular file.
run target_is_file "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/file"
expect_status target_is_file 2
expect_nothing_flown target_is_file
[[ $(cat "$SCRATCH/runs/file") == "not a folder" ]] || fail "the file named by --out was changed"

# An invalid mission leaves an earlier run untouched.
"$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/good" >/dev/null 2>&1 || fail "the good run failed"
cp "$SCRATCH/runs/good/summary.json" "$SCRATCH/good-summary.json"
run keeps_old "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/good" --set 'burn1.intervals=0'
expect_status keeps_old 2
expect_entries "$SCRATCH/runs/good" "mission-resolved.yaml summary.json trajectory.csv"
cmp -s "$SCRATCH/runs/good/summary.json" "$SCRATCH/good-summary.json" || fail "an invalid run changed an earlier output"
expect_entries "$SCRATCH/runs" "file good mine"

finish
