#!/usr/bin/env bash
# One row of the README's failure catalogue ("Failures and exit codes"), caused for real: the
# exit code and the example message in the row must be what ascent gives. Reference: the README
# row itself (its message was copied from a real run) and interface.md ("Exit status").
# Usage: failure_catalogue.sh ASCENT SOURCE_DIR VERSION ROW, ROW as the ctest name failures.ROW.
# Runs happen in a scratch folder where missions/ and tests/ are the source tree's, so the
# relative paths in the README's messages are the ones printed.
source "$(dirname "$0")/lib.sh"
row=${4:?usage: $0 ASCENT SOURCE_DIR VERSION ROW}

readme="$SOURCE_DIR/README.md"
section=$(sed -n '/<!-- section:failures -->/,/<!-- \/section:failures -->/p' "$readme" 2>/dev/null)
if [[ -z $section ]]; then
  fail "README.md has no <!-- section:failures --> catalogue"
  finish
fi
# The row whose first cell gives ROW (lower case, words joined by _), its exit code and message.
line=$(while IFS= read -r l; do
  [[ $l =~ ^\|\ ([^|]*[^\ |])\ +\|\ ([0-9]+)\ \| ]] || continue
  name=$(tr 'A-Z' 'a-z' <<<"${BASH_REMATCH[1]}" | sed -E 's/[^a-z0-9]+/_/g')
  [[ $name == "$row" ]] && echo "$l"
done <<<"$section")
[[ -n $line ]] || { fail "no catalogue row '$row'"; finish; }
expected_status=$(sed -E 's/^\| [^|]* \| ([0-9]+) \|.*/\1/' <<<"$line")
# The message: the last cell's code span, without the backticks.
message=$(sed -E 's/.*\| `(.*)` \|$/\1/' <<<"$line")
[[ $message != "$line" ]] || { fail "row '$row': no \`message\` in its last cell"; finish; }

cd "$SCRATCH" || exit 1
ln -s "$SOURCE_DIR/missions" missions
mkdir tests && ln -s "$SOURCE_DIR/tests/fixtures" tests/fixtures
P1=missions/rally6/problem-1.yaml

# expect ...: runs ascent with the arguments, then checks the row's exit code and message
# (stderr and stdout together: `check` reports on stdout).
expect() {
  run case "$ASCENT" "$@"
  expect_status case "$expected_status"
  cat "$SCRATCH/case.out" "$SCRATCH/case.err" >"$SCRATCH/case.all"
  grep -qF -- "$message" "$SCRATCH/case.all" ||
    fail "$row: the output lacks the README's message '$message'; it was: $(head -c 1500 "$SCRATCH/case.all")"
}

case $row in
  usage)
    expect solve ;;
  unreadable_mission)
    expect solve missions/rally6/problem-9.yaml ;;
  not_the_yaml_ascent_reads)
    expect solve tests/fixtures/bad/two-documents.yaml ;;
  wrong_shape)
    expect solve tests/fixtures/bad/unknown-key.yaml ;;
  semantic_error)
    expect solve "$P1" --set 'burn1.tilt.start=110 s' ;;
  bad_set)
    expect solve "$P1" --set burn1.duration ;;
  unwritable_output)
    expect solve "$P1" --out /dev/null/p1 ;;
  invalid_file_in_check)
    expect check tests/fixtures/bad/unknown-key.yaml ;;
  ground_impact)
    expect solve "$P1" --set 'coast1.duration=2000 s' --set coast1.intervals=400 ;;
  no_lift_off)
    # The first guess: a later trial that cannot lift off is stepped back from (solve/secant.h).
    expect solve "$P1" --set targets.1.vary=burn1.vacuum_thrust --set 'targets.1.guesses=[300000 lbf, 665000 lbf]' ;;
  non_finite_state)
    expect solve "$P1" --set 'burn1.diameter=1e200 m' ;;
  parameter_out_of_range)
    expect solve "$P1" --set targets.1.vary=burn2.duration --set 'targets.1.guesses=[180 s, 150 s]' ;;
  no_convergence)
    expect solve "$P1" --set targets.1.max_iterations=1 ;;
  equal_residuals)
    expect solve "$P1" --set environment.atmosphere=vacuum --set targets.1.vary=burn1.diameter \
      --set 'targets.1.guesses=[3 m, 4 m]' ;;
  runaway_secant_step)
    expect solve "$P1" --set targets.1.vary=burn2.diameter --set 'targets.1.guesses=[3 m, 4 m]' ;;
  singular_jacobian)
    expect solve tests/fixtures/newton/two-tilts.yaml --set 'targets.1.vary=[burn1.tilt.amplitude, coast2.diameter]' \
      --set 'targets.1.start=[-0.006, 3 m]' --set 'targets.1.tolerance=[1e-9, 1e-6 m]' ;;
  capability_not_bracketed)
    expect solve missions/vehicle/table6-payload-capability.yaml --set 'capability.bracket=[5000 lb, 8000 lb]' ;;
  guidance_propellant)
    expect solve missions/guided/cape-canaveral-upfg.yaml --set 'guidance.target.apogee_altitude=100000 km' ;;
  guidance_failed)
    expect solve missions/guided/cape-canaveral-upfg.yaml --set 'launch_site.azimuth=45 deg' \
      --set 'guidance.target.inclination=28.5 deg' ;;
  infeasible)
    expect solve missions/vehicle/table6-optimal-payload.yaml --set 'optimize.constraints.1.altitude=2000 km' ;;
  not_optimal)
    expect solve missions/vehicle/table6-optimal-payload.yaml --set optimize.max_evaluations=60 ;;
  goal_missed)
    # A goal tolerance below the rounding of psi: the steps reach zero with the goal still missed.
    expect solve "$P1" --set 'targets.1.goal_tolerance=1e-18 rad' ;;
  check_mismatch)
    sed 's/^    speed: {value: 8.424 km\/s/    speed: {value: 8.5 km\/s/' "$SOURCE_DIR/$P1" >"$SCRATCH/problem-1.yaml"
    grep -q 'value: 8.5 km/s' "$SCRATCH/problem-1.yaml" || fail "could not edit problem-1's expected speed"
    expect check problem-1.yaml ;;
  angle_of_attack_warning)
    expect solve tests/fixtures/good/angle-of-attack-warning.yaml ;;
  interrupted)
    sets=()
    for stage in burn1 coast1 burn2 coast2; do sets+=(--set "$stage.intervals=1000000"); done
    "$ASCENT" solve "$P1" --out "$SCRATCH/long" "${sets[@]}" >"$SCRATCH/case.out" 2>"$SCRATCH/case.err" &
    pid=$!
    for _ in $(seq 1 300); do
      compgen -G "$SCRATCH/.long.tmp-*" >/dev/null && break
      sleep 0.1
    done
    kill -TERM "$pid"
    wait "$pid"
    echo $? >"$SCRATCH/case.rc"
    expect_status case "$expected_status"
    grep -qF -- "$message" "$SCRATCH/case.err" || fail "$row: stderr lacks '$message': $(tail -c 600 "$SCRATCH/case.err")"
    ;;
  *)
    fail "no test knows how to cause the README's row '$row': add a case to $0" ;;
esac

finish
