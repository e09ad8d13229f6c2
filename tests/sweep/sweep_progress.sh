#!/usr/bin/env bash
# The progress line: on stderr only when stderr is a terminal, nothing at all otherwise.
# Reference: the brief of issue 3 and interface.md ("progress go to stderr; stdout carries only the
# result"). The terminal is a pseudo-terminal from script(1) (util-linux); what it captured must
# hold a line "sweep: 5/5 cases (100.0%), ..." and the file the same bytes as without a terminal.
# shellcheck source=../cli/lib.sh
source "$(dirname "$0")/../cli/lib.sh"

args=(sweep "$PROBLEM1" --vary "burn1.duration=116:120:1" --jobs 2)
run plain "$ASCENT" "${args[@]}" --out "$SCRATCH/plain.csv"
expect_status plain 0
[[ ! -s $SCRATCH/plain.err ]] || fail "progress written to a stderr that is no terminal: $(err plain)"

if command -v script >/dev/null; then
  # script -e passes the exit status on; -q keeps its own banner out; the typescript is discarded.
  printf -v command '%q ' "$ASCENT" "${args[@]}" --out "$SCRATCH/tty.csv"
  script -qec "$command" /dev/null >"$SCRATCH/tty.log" 2>&1
  status=$?
  [[ $status == 0 ]] || fail "the sweep on a terminal exited $status: $(cat "$SCRATCH/tty.log")"
  grep -aq 'sweep: 5/5 cases (100.0%), .* cases/s, ETA 0:00' "$SCRATCH/tty.log" ||
    fail "no progress line on the terminal: $(cat -v "$SCRATCH/tty.log")"
  cmp -s "$SCRATCH/plain.csv" "$SCRATCH/tty.csv" || fail "the CSV differs when stderr is a terminal"
else
  fail "script(1) is missing (Debian: bsdutils), so the terminal case cannot be tested"
fi

finish
