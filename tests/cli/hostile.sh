#!/usr/bin/env bash
# Hostile inputs at the command line (issue 23, items 8-10): an interrupt while the mission is
# still being read from a FIFO is exit 130, not 2; a steering angle no stage can fly stops at the
# cap on one stage's work with integration_failed (exit 1) and says why; a forgotten unit that
# makes a burn last days is a warning on stderr naming the key, not an error. Reference:
# interface.md ("Exit status": 1 a flight failed, 2 bad input, 130 interrupted).
source "$(dirname "$0")/lib.sh"

# Regression.FifoInterruptWasExit2: SIGTERM (a background job's SIGINT is ignored; both signals
# share one handler) while ascent waits for the rest of a mission written into a FIFO. Opening
# the FIFO for writing returns once ascent has opened it, which it does after installing its
# handlers, so the signal cannot arrive before them.
mkfifo "$SCRATCH/mission.fifo"
"$ASCENT" solve "$SCRATCH/mission.fifo" --out "$SCRATCH/fifo-out" >"$SCRATCH/fifo.out" 2>"$SCRATCH/fifo.err" &
pid=$!
exec 3>"$SCRATCH/mission.fifo"
head -c 200 "$PROBLEM1" >&3
kill -TERM "$pid"
exec 3>&-
wait "$pid"
status=$?
[[ $status == 130 ]] || fail "FIFO: exit status $status after SIGTERM, expected 130; stderr: $(head -c 600 "$SCRATCH/fifo.err")"
grep -q '^ascent: interrupted' "$SCRATCH/fifo.err" || fail "FIFO: no 'ascent: interrupted' line: $(head -c 600 "$SCRATCH/fifo.err")"
[[ ! -e $SCRATCH/fifo-out ]] || fail "FIFO: an interrupted solve wrote its output folder"

# Regression.WildAttitudeAngleRanForMinutes: a 1e9 deg attitude node in the 3-D fixture flown
# with dopri5 made one flight of 50 s; it now fails at the cap, exit 1, naming stage and cause.
cp "$SOURCE_DIR/tests/fixtures/good/rotating-earth-attitude.yaml" "$SCRATCH/wild.yaml"
printf 'integrator:\n  method: dopri5\n' >>"$SCRATCH/wild.yaml"
run wild "$ASCENT" solve "$SCRATCH/wild.yaml" --out "$SCRATCH/wild-out" --set 'burn1.attitude.pitch.3=1e9 deg'
expect_status wild 1
expect_err_contains wild "flight failed in stage burn1"
expect_err_contains wild "steps in this stage, its cap"
json_field "$SCRATCH/wild-out/summary.json" 'd["termination"]' | grep -qx integration_failed ||
  fail "wild: summary.json's termination is not integration_failed"

# Regression.ForgottenThrustUnitWarns: `vacuum_thrust: 60` is 60 N; validate still says OK
# (exit 0), with one warning line per implausible value on stderr, each naming its key.
sed 's/vacuum_thrust: 220000 lbf/vacuum_thrust: 60/' "$SOURCE_DIR/missions/vehicle/table6-problem-1.yaml" >"$SCRATCH/thrust.yaml"
run thrust "$ASCENT" validate "$SCRATCH/thrust.yaml"
expect_status thrust 0
expect_out_contains thrust "OK $SCRATCH/thrust.yaml"
expect_err_contains thrust "ascent: warning: $SCRATCH/thrust.yaml: burn2.duration: a burn of"
expect_err_contains thrust "vehicle.second.vacuum_thrust: a thrust-to-weight ratio at ignition of"
run plausible "$ASCENT" validate "$PROBLEM1"
[[ ! -s $SCRATCH/plausible.err ]] || fail "problem 1 warns: $(err plausible)"

finish
