#!/usr/bin/env bash
# SIGTERM or SIGINT during `ascent sweep --out FILE.csv`: exit 130, no FILE.csv, and FILE.csv.partial holds
# exactly the rows completed in order: the header, then cases 1..k, each row complete and equal
# to what a sweep of just those k cases writes. Reference: interface.md ("Sweeps": interrupted,
# the .partial file keeps exactly the rows completed in order, and the exit status is 130).
# Both signals: SIGTERM, and SIGINT (Ctrl-C) with job control on (set -m), because a
# non-interactive shell otherwise starts background jobs with SIGINT ignored (see
# tests/cli/interrupt.sh), and ascent leaves an ignored signal ignored, as a background job should. The sweep has 200001 cases, far
# more than finish before the signal; the reference re-runs the first k with the range cut short
# (the same start and step give the same points).
# shellcheck source=../cli/lib.sh
source "$(dirname "$0")/../cli/lib.sh"

# interrupt_sweep NAME SIGNAL: interrupt a long sweep with SIGNAL and check what it kept.
interrupt_sweep() {
  local name=$1 signal=$2 partial pid status rows err_lines stop
  partial=$SCRATCH/$name.csv.partial
  "$ASCENT" sweep "$PROBLEM1" --vary "burn1.duration=110:130:0.0001" --jobs 2 --out "$SCRATCH/$name.csv" \
    >"$SCRATCH/$name.out" 2>"$SCRATCH/$name.err" &
  pid=$!

  # Wait for a few rows (header + 3 lines), then interrupt.
  for _ in $(seq 1 600); do
    [[ -f $partial && $(wc -l <"$partial") -ge 4 ]] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill "-$signal" "$pid"
  wait "$pid"
  status=$?

  [[ $status == 130 ]] || fail "exit status $status after SIG$signal, expected 130; stderr: $(tail -c 600 "$SCRATCH/$name.err")"
  [[ ! -e $SCRATCH/$name.csv ]] || fail "an interrupted sweep published $name.csv"
  [[ -f $partial ]] || fail "no .partial file after the interrupt"
  grep -q "^ascent: interrupted after [0-9]* of 200001 cases; .*$name\\.csv\\.partial keeps their rows\$" "$SCRATCH/$name.err" ||
    fail "no 'interrupted after' line: $(tail -c 600 "$SCRATCH/$name.err")"
  [[ $(tail -c 1 "$partial" | od -An -c | tr -d ' ') == '\n' ]] || fail "the .partial file ends inside a row"

  rows=$(($(wc -l <"$partial") - 1))
  ((rows >= 3 && rows < 200001)) || fail "$rows rows in the .partial file"
  err_lines=$(grep -c '' "$SCRATCH/$name.err")
  [[ $err_lines == 1 ]] || fail "stderr has more than the interrupt line: $(cat "$SCRATCH/$name.err")"
  # The reference: the same range cut to its first $rows points.
  stop=$("$PYTHON" -c "from decimal import Decimal as D; print(D('110') + (int('$rows') - 1) * D('0.0001'))")
  run "reference-$name" "$ASCENT" sweep "$PROBLEM1" --vary "burn1.duration=110:$stop:0.0001" --jobs 1
  expect_status "reference-$name" 0
  cmp -s "$SCRATCH/reference-$name.out" "$partial" || fail "$name: the $rows rows kept are not the first $rows cases' rows"
}

interrupt_sweep term TERM
set -m  # job control: the next background job is started with SIGINT at its default
interrupt_sweep int INT
set +m

finish
