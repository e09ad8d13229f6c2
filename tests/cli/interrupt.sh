#!/usr/bin/env bash
# SIGTERM during a solve: exit 130 and no output folder, not even a half-written or temporary one.
# Reference: interface.md ("Exit status": 130 interrupted; "Outputs of solve": atomic). SIGTERM
# rather than SIGINT because a non-interactive shell starts background jobs with SIGINT ignored,
# and ascent, like any well-behaved program, leaves an ignored SIGINT ignored; both signals share
# one handler. The solve is made long with many RK4 steps per stage (the limit is 10^6).
source "$(dirname "$0")/lib.sh"

mkdir "$SCRATCH/runs"
sets=()
for stage in burn1 coast1 burn2 coast2; do sets+=(--set "$stage.intervals=1000000"); done
"$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/runs/p1" "${sets[@]}" >"$SCRATCH/long.out" 2>"$SCRATCH/long.err" &
pid=$!

# Wait until the flights have begun (the staging folder exists), then interrupt.
for _ in $(seq 1 300); do
  compgen -G "$SCRATCH/runs/.p1.tmp-*" >/dev/null && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
compgen -G "$SCRATCH/runs/.p1.tmp-*" >/dev/null || fail "the solve never staged its output folder: $(cat "$SCRATCH/long.err")"
kill -TERM "$pid"
wait "$pid"
status=$?

[[ $status == 130 ]] || fail "exit status $status after SIGTERM, expected 130; stderr: $(tail -c 600 "$SCRATCH/long.err")"
expect_entries "$SCRATCH/runs" ""
grep -q '^ascent: interrupted' "$SCRATCH/long.err" || fail "no 'ascent: interrupted' line: $(tail -c 600 "$SCRATCH/long.err")"
[[ ! -s $SCRATCH/long.out ]] || fail "an interrupted solve printed a result"

# The same inside an optimisation: the signal lands in a flight the optimiser's C code called
# (NLopt), which must stop the solver and unwind to the same exit, with nothing written. The
# Delta III benchmark optimises for seconds; its progress lines on stderr say it has begun.
DELTA=$SOURCE_DIR/missions/benchmarks/delta-iii.yaml
"$ASCENT" solve "$DELTA" --out "$SCRATCH/runs/delta" >"$SCRATCH/opt.out" 2>"$SCRATCH/opt.err" &
pid=$!
for _ in $(seq 1 300); do
  grep -q '^optimising: iteration 3,' "$SCRATCH/opt.err" 2>/dev/null && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.05
done
grep -q '^optimising: iteration' "$SCRATCH/opt.err" || fail "the optimisation never reported progress: $(tail -c 600 "$SCRATCH/opt.err")"
kill -TERM "$pid"
wait "$pid"
status=$?
[[ $status == 130 ]] || fail "optimisation: exit status $status after SIGTERM, expected 130; stderr: $(tail -c 600 "$SCRATCH/opt.err")"
expect_entries "$SCRATCH/runs" ""
grep -q '^ascent: interrupted' "$SCRATCH/opt.err" || fail "optimisation: no 'ascent: interrupted' line: $(tail -c 600 "$SCRATCH/opt.err")"
[[ ! -s $SCRATCH/opt.out ]] || fail "an interrupted optimisation printed a result"

finish
