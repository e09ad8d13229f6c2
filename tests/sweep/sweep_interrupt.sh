#!/usr/bin/env bash
# SIGTERM during `ascent sweep --out FILE.csv`: exit 130, no FILE.csv, and FILE.csv.partial holds
# exactly the rows completed in order: the header, then cases 1..k, each row complete and equal
# to what a sweep of just those k cases writes. Reference: interface.md ("Sweeps": interrupted,
# the .partial file keeps exactly the rows completed in order, and the exit status is 130).
# SIGTERM rather than SIGINT: a non-interactive shell starts background jobs with SIGINT ignored
# (see tests/cli/interrupt.sh); both signals share one handler. The sweep has 200001 cases, far
# more than finish before the signal; the reference re-runs the first k with the range cut short
# (the same start and step give the same points).
# shellcheck source=../cli/lib.sh
source "$(dirname "$0")/../cli/lib.sh"

partial=$SCRATCH/big.csv.partial
"$ASCENT" sweep "$PROBLEM1" --vary "burn1.duration=110:130:0.0001" --jobs 2 --out "$SCRATCH/big.csv" \
  >"$SCRATCH/big.out" 2>"$SCRATCH/big.err" &
pid=$!

# Wait for a few rows (header + 3 lines), then interrupt.
for _ in $(seq 1 600); do
  [[ -f $partial && $(wc -l <"$partial") -ge 4 ]] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
kill -TERM "$pid"
wait "$pid"
status=$?

[[ $status == 130 ]] || fail "exit status $status after SIGTERM, expected 130; stderr: $(tail -c 600 "$SCRATCH/big.err")"
[[ ! -e $SCRATCH/big.csv ]] || fail "an interrupted sweep published big.csv"
[[ -f $partial ]] || fail "no .partial file after the interrupt"
grep -q '^ascent: interrupted after [0-9]* of 200001 cases; .*big.csv.partial keeps their rows$' "$SCRATCH/big.err" ||
  fail "no 'interrupted after' line: $(tail -c 600 "$SCRATCH/big.err")"
[[ $(tail -c 1 "$partial" | od -An -c | tr -d ' ') == '\n' ]] || fail "the .partial file ends inside a row"

rows=$(($(wc -l <"$partial") - 1))
((rows >= 3 && rows < 200001)) || fail "$rows rows in the .partial file"
err_lines=$(grep -c '' "$SCRATCH/big.err")
[[ $err_lines == 1 ]] || fail "stderr has more than the interrupt line: $(cat "$SCRATCH/big.err")"
# The reference: the same range cut to its first $rows points.
stop=$("$PYTHON" -c "from decimal import Decimal as D; print(D('110') + (int('$rows') - 1) * D('0.0001'))")
run reference "$ASCENT" sweep "$PROBLEM1" --vary "burn1.duration=110:$stop:0.0001" --jobs 1
expect_status reference 0
cmp -s "$SCRATCH/reference.out" "$partial" || fail "the $rows rows kept are not the first $rows cases' rows"

finish
