#!/usr/bin/env bash
# scripts/check/reflight.py against the program. Reference: the interface spec's "3-D flight over
# a rotating Earth" and "More models", which the re-flight implements on its own (not from
# src/physics). missions/benchmarks/delta-iii.yaml is solved; its mission-resolved.yaml flown
# again by the script must agree with summary.json (every stage end and the final state) and the
# last trajectory row's ECI state to 1e-8 relative (measured: ~1e-11; the program flies dopri5 at
# 1e-10, the script DOP853 at 1e-12), and the loss budget to the script's default 1e-3 m/s
# (measured 2.7e-4 m/s on gravity, 1.9e-4 on steering: ascent's step control does not see the
# loss integrals (StateComponents<BudgetedEciState>), so they are held less tightly than the
# state). The solve optimises (the mission's optimize block), so this
# is the independent re-flight of the optimum: it must reach Betts' target orbit (--orbit, to 1 km
# on a, 1e-4 on e, 0.01 deg on the angles), while the mission's unoptimised guess, flown with the
# block's start values, must not. The comparison must also see a difference: against the summary
# of the optimum with one attitude node moved by 0.01 deg it exits 1. Then the flights with the
# Earth's rotation, a pitch-over and tilt windows (below). A mission outside the script's subset
# (the us1976 atmosphere) exits 2 and names the feature.
source "$(dirname "$0")/lib.sh"

cd "$SOURCE_DIR" || exit 2
REFLIGHT=(scripts/check/reflight.py)
"$PYTHON" -c 'import scipy, ruamel.yaml' 2>/dev/null ||
  { echo "FAIL: $PYTHON lacks scipy or ruamel.yaml: run scripts/setup.sh (python3-scipy, python3-ruamel.yaml)" >&2; exit 1; }

mission=missions/benchmarks/delta-iii.yaml
run solve "$ASCENT" solve "$mission" --out "$SCRATCH/delta"
expect_status solve 0

run agree "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/delta/mission-resolved.yaml" --summary "$SCRATCH/delta/summary.json" \
  --tolerance 1e-8
expect_status agree 0
expect_out_contains agree "summary: agrees"
expect_out_contains agree "end of phase3:"
expect_out_contains agree "trajectory.csv last row"
expect_out_contains agree "final mass      7529.5"

# One node of the optimum moved by 0.01 deg: the re-flight of the optimum must now disagree.
node=$(json_field "$SCRATCH/delta/summary.json" \
  'repr([v["value"] for v in d["optimization"]["variables"] if v["path"] == "phase2.attitude.pitch.2"][0] + 1.7453292519943296e-4)')
run moved "$ASCENT" solve "$SCRATCH/delta/mission-resolved.yaml" --out "$SCRATCH/moved" --set "phase2.attitude.pitch.2=$node"
expect_status moved 0
run disagree "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/delta/mission-resolved.yaml" --summary "$SCRATCH/moved/summary.json" \
  --tolerance 1e-8
expect_status disagree 1
expect_out_contains disagree "summary: DISAGREES"

# --orbit: the optimum reaches Betts' target orbit; so do the elements ascent itself reports.
run orbit_betts "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/delta/mission-resolved.yaml" --orbit 24361.14,0.7308,28.5,269.8,130.5
expect_status orbit_betts 0
expect_out_contains orbit_betts "orbit: holds"
elements=$(json_field "$SCRATCH/delta/summary.json" \
  '",".join(repr(d["injection"][k]) for k in ("semi_major_axis_km", "eccentricity", "inclination_deg", "raan_deg", "argument_of_perigee_deg"))')
run orbit_own "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/delta/mission-resolved.yaml" --orbit "$elements"
expect_status orbit_own 0
expect_out_contains orbit_own "orbit: holds"
# The guess (the mission without its optimize block) misses it.
sed '/^optimize:/,$d' "$mission" > "$SCRATCH/guess.yaml"
run solve_guess "$ASCENT" solve "$SCRATCH/guess.yaml" --out "$SCRATCH/guess"
expect_status solve_guess 0
run orbit_guess "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/guess/mission-resolved.yaml" --orbit 24361.14,0.7308,28.5,269.8,130.5
expect_status orbit_guess 1
expect_out_contains orbit_guess "orbit: DOES NOT HOLD"

# Rotation on, with a pitch-over, a tilt window and lift (issue 25): the gravity-turn fixture
# (tests/fixtures/good/rotating-earth-gravity-turn.yaml: dopri5 at 1e-12, the pitch-over at 9 s)
# and the same with the pitch-over at 130 m, located as an event (without the tilt window: a
# pitch-over by altitude beside a tilt window is refused, issue 23). Every stage end, the last row and the loss
# budget, rotation_km_s included, must agree: states to 1e-8 relative (measured 3.9e-9 on the
# altitude, 81 km being the difference of two radii; |dr|/|r| 4.9e-11), each loss to 1e-5 m/s
# (1e-8 of the largest, 1279 m/s; measured 1e-7). Each omega x r of the contract dropped from
# src/physics (the launch state, the air velocity of the forces or of the steering, the
# pitch-over, the centrifugal term of the budget) fails here; issue 25's note records by how much.
turn=tests/fixtures/good/rotating-earth-gravity-turn.yaml
sed -e 's/pitch_over: {time: 9 s,/pitch_over: {altitude: 130 m,/; s/^name: .*/name: rotating-earth-gravity-turn-altitude/' \
  -e '/^    tilt: /d' "$turn" > "$SCRATCH/turn-altitude.yaml"
grep -q 'altitude: 130 m' "$SCRATCH/turn-altitude.yaml" || fail "the pitch-over by altitude was not written into the fixture's copy"
grep -q '^    tilt: ' "$SCRATCH/turn-altitude.yaml" && fail "the tilt window was not removed from the fixture's copy"
for variant in altitude timed; do
  if [[ $variant == timed ]]; then file=$turn; else file=$SCRATCH/turn-altitude.yaml; fi
  run "turn_$variant" "$ASCENT" solve "$file" --out "$SCRATCH/turn-$variant"
  expect_status "turn_$variant" 0
  run "turn_${variant}_agree" "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/turn-$variant/mission-resolved.yaml" \
    --summary "$SCRATCH/turn-$variant/summary.json" --tolerance 1e-8 --budget-tolerance 1e-5
  expect_status "turn_${variant}_agree" 0
  expect_out_contains "turn_${variant}_agree" "summary: agrees"
  expect_out_contains "turn_${variant}_agree" "rotation_km_s"
done
# The budget comparison sees a wrong rotation term: 1 mm/s off, it disagrees.
"$PYTHON" -c 'import json,sys; d=json.load(open(sys.argv[1])); d["budget"]["rotation_km_s"] += 1e-6; json.dump(d, open(sys.argv[2], "w"))' \
  "$SCRATCH/turn-altitude/summary.json" "$SCRATCH/turn-altitude/summary-edited.json"
run turn_budget_off "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/turn-altitude/mission-resolved.yaml" \
  --summary "$SCRATCH/turn-altitude/summary-edited.json" --tolerance 1e-8 --budget-tolerance 1e-5
expect_status turn_budget_off 1
expect_out_contains turn_budget_off "summary: DISAGREES"

# The shipped 3-D missions (missions/rotating-earth, rally6 atmosphere and aerodynamics, tilt
# windows, the Earth turning): their `expect` values are the program's own, flown with RK4 on the
# report's mesh. Here each solved mission's resolved file, switched to dopri5 at 1e-12, is flown by
# ascent and by the re-flight: they must agree to 1e-8 (measured 2.2e-10 to 5.6e-10) and the
# budget to 1e-5 m/s. (The report's mesh itself is first-order near the rise's end and the Mach
# 1.28 jump, which it steps across: its pinned altitudes lie 0.1 % to 5.7 % from these flights.)
for name in cape-canaveral-due-east cape-canaveral-polar cape-canaveral-retrograde fig7-perigee-185km; do
  run "solve_$name" "$ASCENT" solve "missions/rotating-earth/$name.yaml" --out "$SCRATCH/$name"
  expect_status "solve_$name" 0
  sed -e 's/^  method: rk4$/  method: dopri5/' -e 's/^  tolerance: 1e-10$/  tolerance: 1e-12/' -e 's/^name: \(.*\)/name: \1-dopri5/' \
    "$SCRATCH/$name/mission-resolved.yaml" > "$SCRATCH/$name-dopri5.yaml"
  grep -q '^  method: dopri5$' "$SCRATCH/$name-dopri5.yaml" || fail "$name: the resolved file was not switched to dopri5"
  run "exact_$name" "$ASCENT" solve "$SCRATCH/$name-dopri5.yaml" --out "$SCRATCH/$name-dopri5"
  expect_status "exact_$name" 0
  run "agree_$name" "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/$name-dopri5.yaml" --summary "$SCRATCH/$name-dopri5/summary.json" \
    --tolerance 1e-8 --budget-tolerance 1e-5
  expect_status "agree_$name" 0
  expect_out_contains "agree_$name" "summary: agrees"
done

# The dispersions (the contract's "Dispersions and Monte Carlo statistics"): the optimum flown
# through a westerly jet stream with the density 4 % up, which the script implements on its own
# (v_rel = v - omega x r - w, w from the table in the local east/north frame). It must agree to
# 1e-8 (measured: 2.4e-10 on the last burn's altitude, 1e-11 in ECI); the same flight without the
# wind disagrees (2.7e-2), so the wind is seen.
sed -e '/^expect:/,$d' -e 's/^  j2: 0$/  j2: 0\n  density_scale: 1.04\n  wind:\n    table: [[0 km, 0 m\/s, 270 deg], [12 km, 40 m\/s, 260 deg], [30 km, 10 m\/s, 250 deg], [50 km, 0 m\/s, 250 deg]]/' \
  "$SCRATCH/delta/mission-resolved.yaml" > "$SCRATCH/windy.yaml"
grep -q "^  wind:" "$SCRATCH/windy.yaml" || fail "the wind was not written into windy.yaml"
run solve_windy "$ASCENT" solve "$SCRATCH/windy.yaml" --out "$SCRATCH/windy"
expect_status solve_windy 0
run windy "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/windy.yaml" --summary "$SCRATCH/windy/summary.json" --tolerance 1e-8
expect_status windy 0
expect_out_contains windy "summary: agrees"
sed -e '/^  wind:$/,+1d' "$SCRATCH/windy.yaml" > "$SCRATCH/calm.yaml"
run calm "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/calm.yaml" --summary "$SCRATCH/windy/summary.json" --tolerance 1e-8
expect_status calm 1
expect_out_contains calm "summary: DISAGREES"

# The reference amplitude of RotatingEarthTargets.OverTheTurningEarthTheTargetConvergesElsewhere
# (tests/regression/test_rotating_earth_targets.cpp: -0.009008312275183243 rad/s), found again by
# a secant over the re-flight's own flights, to 1e-12 rad/s (another scipy may round the last
# digits otherwise; the test itself allows 1e-11).
run tilt_target "$PYTHON" scripts/check/reflight_tilt_target.py "$SCRATCH/cape-canaveral-due-east-dopri5.yaml" burn1 \
  -0.009 -0.0091
expect_status tilt_target 0
amplitude=$(sed -n 's/^converged: amplitude \([^ ]*\) rad\/s.*/\1/p' "$SCRATCH/tilt_target.out")
"$PYTHON" -c 'import sys; sys.exit(abs(float(sys.argv[1]) + 0.009008312275183243) > 1e-12)' "${amplitude:-nan}" ||
  fail "tilt_target: amplitude ${amplitude:-missing}, expected -0.009008312275183243 rad/s to 1e-12"

# Outside the subset: exit 2, naming the feature.
sed 's/^  atmosphere: rally6$/  atmosphere: us1976/' missions/rotating-earth/cape-canaveral-due-east.yaml > "$SCRATCH/us1976.yaml"
run solve_us1976 "$ASCENT" solve "$SCRATCH/us1976.yaml" --out "$SCRATCH/us1976"
expect_status solve_us1976 0
run us1976 "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/us1976/mission-resolved.yaml"
expect_status us1976 2
expect_err_contains us1976 "us1976"
run bad_orbit "$PYTHON" "${REFLIGHT[@]}" "$mission" --orbit 1,2,3
expect_status bad_orbit 2

finish
