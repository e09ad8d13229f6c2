#!/usr/bin/env bash
# `ascent check`: a PASS/FAIL/INVALID/SKIP line per *.yaml (sorted, recursive), the closing line
# "N passed, N failed" (then ", N invalid" and ", N skipped" when there are any), exit 2 if any
# invalid, else 1 if any failed, else 0, and no files written.
# Reference: interface.md ("expect and ascent check"); problem-1.yaml's expect block holds the
# Appendix D values; the broken copies below change one expected value far outside its tolerance.
source "$(dirname "$0")/lib.sh"

# Missions are made and checked in their own folder, so that anything check wrote would show.
mkdir "$SCRATCH/work" && cd "$SCRATCH/work" || exit 1

run one "$ASCENT" check "$PROBLEM1"
expect_status one 0
[[ $(out one | head -1) == "PASS $PROBLEM1: "* ]] || fail "problem-1 does not pass: $(out one)"
[[ $(out one | tail -1) == "1 passed, 0 failed" ]] || fail "closing line: $(out one | tail -1)"

# A wrong final speed: 9.424 km/s instead of 8.424, a thousand times any tolerance on it.
mkdir -p suite/sub
sed 's/speed: {value: 8.424 km\/s/speed: {value: 9.424 km\/s/' "$PROBLEM1" >suite/sub/wrong-speed.yaml
grep -q '9.424 km/s' suite/sub/wrong-speed.yaml || fail "could not make the wrong-speed copy"
run wrong "$ASCENT" check suite/sub/wrong-speed.yaml
expect_status wrong 1
expect_out_contains wrong "FAIL suite/sub/wrong-speed.yaml: final.speed: got "
expect_out_contains wrong "expected 9.424 km/s ± "  # the mission's value, shown in km/s as it wrote it
[[ $(out wrong | tail -1) == "0 passed, 1 failed" ]] || fail "closing line: $(out wrong | tail -1)"

# A folder: the good mission, the broken one, an invalid one and one without expect, recursive
# and in sorted order. Any invalid file makes it 2. Regression (issue 11, item 15): the closing
# line counted the INVALID file as failed; each verdict is now counted as what it is.
cp "$PROBLEM1" suite/a-good.yaml
sed '/^expect:/,$d' "$PROBLEM1" >suite/c-no-expect.yaml
sed 's/^    intervals: 40$/    intervals: forty/' "$PROBLEM1" >suite/b-invalid.yaml
echo "not a mission" >suite/ignored.txt
run suite "$ASCENT" check suite
expect_status suite 2
"$PYTHON" - "$SCRATCH/suite.out" <<'PY' || fail "check suite printed: $(out suite)"
import sys
lines = open(sys.argv[1]).read().splitlines()
words = [line.split(" ")[:2] for line in lines[:-1]]
assert words == [["PASS", "suite/a-good.yaml:"], ["INVALID", "suite/b-invalid.yaml:"],
                 ["SKIP", "suite/c-no-expect.yaml:"], ["FAIL", "suite/sub/wrong-speed.yaml:"]], words
assert "suite/b-invalid.yaml:" in lines[1].split(": ", 1)[1], "INVALID line lacks the error location"
assert lines[-1] == "1 passed, 1 failed, 1 invalid, 1 skipped", lines[-1]
PY

# Without the invalid file: a failure alone is exit 1.
rm suite/b-invalid.yaml
run suite_failed "$ASCENT" check suite
expect_status suite_failed 1
[[ $(out suite_failed | tail -1) == "1 passed, 1 failed, 1 skipped" ]] || fail "closing line: $(out suite_failed | tail -1)"

# An expected failure: the ground impact of tests/cli/failure.sh, expected.
"$PYTHON" - "$PROBLEM1" impact.yaml <<'PY' || fail "could not make impact.yaml"
import sys
text = open(sys.argv[1]).read().split("\nexpect:")[0] + "\n"
coast1 = "  - id: coast1\n    duration: 10 s\n    initial_mass: 136000 lb\n    thrust_ratio: 1.15\n    diameter: 3 m\n    intervals: 10\n"
assert coast1 in text
open(sys.argv[2], "w").write(text.replace(coast1, coast1.replace("10 s", "2000 s").replace("intervals: 10", "intervals: 400")))
PY
printf 'expect:\n  status: failed\n  reason: "ground impact"\n' >>impact.yaml
run expected_failure "$ASCENT" check impact.yaml
expect_status expected_failure 0
expect_out_contains expected_failure "PASS impact.yaml: failed as expected: "
sed -i 's/reason: "ground impact"/reason: "mass exhausted"/' impact.yaml
run other_failure "$ASCENT" check impact.yaml
expect_status other_failure 1
expect_out_contains other_failure "FAIL impact.yaml: "

# A path that does not exist is invalid input.
run missing "$ASCENT" check no-such-folder
expect_status missing 2
expect_out_contains missing "INVALID no-such-folder: "

# check wrote nothing: the working folder holds only the missions made above.
expect_entries "$SCRATCH/work" "impact.yaml suite"
expect_entries "$SCRATCH/work/suite" "a-good.yaml c-no-expect.yaml ignored.txt sub"

finish
