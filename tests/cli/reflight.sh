#!/usr/bin/env bash
# scripts/check/reflight.py against the program. Reference: the interface spec's "3-D flight over
# a rotating Earth" and "More models", which the re-flight implements on its own (not from
# src/physics). missions/benchmarks/delta-iii.yaml is solved; its mission-resolved.yaml flown
# again by the script must agree with summary.json (every stage end and the final state) and the
# last trajectory row's ECI state to 1e-8 relative (measured: ~1e-11; the program flies dopri5 at
# 1e-10, the script DOP853 at 1e-12). The solve optimises (the mission's optimize block), so this
# is the independent re-flight of the optimum: it must reach Betts' target orbit (--orbit, to 1 km
# on a, 1e-4 on e, 0.01 deg on the angles), while the mission's unoptimised guess, flown with the
# block's start values, must not. The comparison must also see a difference: against the summary
# of the optimum with one attitude node moved by 0.01 deg it exits 1. A mission outside the
# script's subset (a tilt window) exits 2 and names the feature.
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

# Outside the subset: exit 2, naming the feature.
run solve_tilt "$ASCENT" solve missions/rotating-earth/cape-canaveral-due-east.yaml --out "$SCRATCH/cape"
expect_status solve_tilt 0
run tilt "$PYTHON" "${REFLIGHT[@]}" "$SCRATCH/cape/mission-resolved.yaml"
expect_status tilt 2
expect_err_contains tilt "tilt"
run bad_orbit "$PYTHON" "${REFLIGHT[@]}" "$mission" --orbit 1,2,3
expect_status bad_orbit 2

finish
