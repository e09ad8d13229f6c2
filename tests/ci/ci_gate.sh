#!/usr/bin/env bash
# CI's gate (.ci/run, scripts/ci/): the README's test command stops CI when it fails, and a skip
# that tests/expected-skips.txt does not name fails CI.
#
# Regression (issue 11, item 9): .ci/run ran `bash scripts/setup.sh && ctest ...` under set -e,
# and bash does not stop on a failure inside an && list, so a failed setup or build went on to the
# sanitizer build and CI could pass. Here .ci/run runs on a README whose test command fails in the
# same position (`exit 3 && ...`): it must exit 3 before the sanitizer stage, which it announces.
# Regression (item 10): ctest counts a skip as passed; check_skips.sh must fail on one.
#   ci_gate.sh SOURCE_DIR
set -u -o pipefail
SOURCE_DIR=${1:?usage: $0 SOURCE_DIR}
SCRATCH=$(mktemp -d "${TMPDIR:-/tmp}/ascent-ci-test.XXXXXX")
trap 'rm -rf "$SCRATCH"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# The real README's test command is what the README's first screen shows.
got=$(bash "$SOURCE_DIR/scripts/ci/readme_commands.sh" "$SOURCE_DIR/README.md" test)
[[ $got == "bash scripts/setup.sh && ctest --test-dir build --output-on-failure -j2" ]] ||
  fail "readme_commands.sh reads the test command as '$got'"

# FirstCommandBuildsOnlyTheProgram (item 11): setup.sh takes the README's `--target ascent` and
# refuses what it does not know before it installs or builds anything.
bash "$SOURCE_DIR/scripts/setup.sh" --bogus >"$SCRATCH/setup.out" 2>&1
status=$?
[[ $status == 2 ]] || fail "FirstCommandBuildsOnlyTheProgram: setup.sh --bogus exited $status, expected 2"
grep -q "usage: setup.sh \[--target TARGET\]" "$SCRATCH/setup.out" ||
  fail "FirstCommandBuildsOnlyTheProgram: setup.sh's usage is not shown: $(cat "$SCRATCH/setup.out")"
first=$(bash "$SOURCE_DIR/scripts/ci/readme_commands.sh" "$SOURCE_DIR/README.md" | sed -n 1p)
[[ $first == "bash scripts/setup.sh --target ascent && "* ]] ||
  fail "FirstCommandBuildsOnlyTheProgram: the README's first command builds more than ascent: '$first'"

# FailedSetupStopsCi: a failing first half of the && list.
cat >"$SCRATCH/README.md" <<'MD'
# fake

```sh
true
bash -c 'echo setup-failed; exit 3' && touch "$CI_GATE_MARKER"
```
MD
CI_GATE_MARKER="$SCRATCH/ran-past-the-failure" ASCENT_CI_README="$SCRATCH/README.md" \
  timeout 120 bash "$SOURCE_DIR/.ci/run" >"$SCRATCH/ci.out" 2>&1
status=$?
[[ $status == 3 ]] || fail "FailedSetupStopsCi: .ci/run exited $status, expected 3; output: $(head -c 800 "$SCRATCH/ci.out")"
grep -q "setup-failed" "$SCRATCH/ci.out" || fail "FailedSetupStopsCi: the README's command did not run"
grep -q "sanitizer build" "$SCRATCH/ci.out" && fail "FailedSetupStopsCi: CI went on to the sanitizer build"
[[ -e $SCRATCH/ran-past-the-failure ]] && fail "FailedSetupStopsCi: the command after && ran"

# UnexpectedSkipFailsCi: ctest's own wording for a skipped test.
cat >"$SCRATCH/ctest.log" <<'LOG'
100% tests passed, 0 tests failed out of 3

The following tests did not run:
	 12 - docs.readme_outputs_fig7 (Skipped)
LOG
: >"$SCRATCH/none-expected.txt"
bash "$SOURCE_DIR/scripts/ci/check_skips.sh" "$SCRATCH/ctest.log" "$SCRATCH/none-expected.txt" \
  >"$SCRATCH/skip.out" 2>&1 && fail "UnexpectedSkipFailsCi: an unexpected skip passed"
grep -q "docs.readme_outputs_fig7" "$SCRATCH/skip.out" || fail "UnexpectedSkipFailsCi: the skipped test is not named"
printf '# allowed here\ndocs.readme_outputs_fig7\n' >"$SCRATCH/expected.txt"
bash "$SOURCE_DIR/scripts/ci/check_skips.sh" "$SCRATCH/ctest.log" "$SCRATCH/expected.txt" >/dev/null 2>&1 ||
  fail "UnexpectedSkipFailsCi: a listed skip failed"
printf '100%% tests passed, 0 tests failed out of 3\n' >"$SCRATCH/clean.log"
bash "$SOURCE_DIR/scripts/ci/check_skips.sh" "$SCRATCH/clean.log" "$SCRATCH/none-expected.txt" >/dev/null 2>&1 ||
  fail "UnexpectedSkipFailsCi: a log without skips failed"

if [[ $failures -gt 0 ]]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "ci gate: all checks passed"
