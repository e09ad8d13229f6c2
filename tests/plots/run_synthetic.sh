#!/usr/bin/env bash
# The plotting scripts without the solver: synthetic trajectories in the contract's format
# (tests/plots/synthetic_trajectory.py), one lofted above 140 km so `mach` is empty, one with a
# longer coast so the runs' stage boundaries differ; then the scripts' refusals of bad input.
#
#   run_synthetic.sh SOURCE_DIR WORK_DIR
#
# Exit 0 pass, 1 fail, 77 skip (Debian's python3-matplotlib is not installed).
set -euo pipefail

if [ "$#" -ne 2 ]; then
  echo "usage: $0 SOURCE_DIR WORK_DIR" >&2
  exit 2
fi
src=$1
work=$2
py=/usr/bin/python3

if ! "$py" -c 'import matplotlib' 2>/dev/null; then
  echo "SKIP: $py has no matplotlib (apt-get install python3-matplotlib)"
  exit 77
fi

rm -rf "$work"
mkdir -p "$work/plots"
gen="$src/tests/plots/synthetic_trajectory.py"
"$py" "$gen" "$work/nominal" --name synthetic-nominal
"$py" "$gen" "$work/lofted" --name synthetic-lofted --tilt -0.006
"$py" "$gen" "$work/long-coast" --name synthetic-long-coast --coast1 30
empty_mach="import csv, sys; rows = csv.DictReader(open(sys.argv[1])); "
empty_mach+="sys.exit(not any(r['mach'] == '' for r in rows))"
if ! "$py" -c "$empty_mach" "$work/lofted/trajectory.csv"; then
  echo "FAIL: the lofted synthetic flight has no row with an empty mach" >&2
  exit 1
fi

"$py" "$src/scripts/plot/plot_trajectory.py" "$work/nominal" "$work/lofted" "$work/long-coast" \
  --out "$work/plots/overlay" --separate > "$work/plots/overlay.list"
images=()
while IFS= read -r path; do
  images+=("$path")
done < "$work/plots/overlay.list"
if [ "${#images[@]}" -ne 14 ]; then
  echo "FAIL: expected 14 images (7 figures x png, svg), got ${#images[@]}" >&2
  exit 1
fi
"$py" "$src/tests/plots/check_images.py" "${images[@]}"

# A 3-D trajectory: the nominal one with the 3-D model's latitude_deg and longitude_deg columns
# appended (a track eastward from 28.5 deg, across the antimeridian so the break is drawn):
# plot_trajectory.py adds the ground-track panel, and its own figure with --separate.
mkdir -p "$work/three-d"
three_d="import csv, sys; r = csv.reader(open(sys.argv[1])); w = csv.writer(open(sys.argv[2], 'w', newline=''))
h = next(r); w.writerow(h + ['latitude_deg', 'longitude_deg', 'heading_deg'])
for k, row in enumerate(r):
    x = float(row[5]); lon = 175.0 + x / 111.0; lon = lon - 360.0 if lon > 180.0 else lon
    w.writerow(row + [repr(28.5 - 0.002 * x), repr(lon), '90'])"
"$py" -c "$three_d" "$work/nominal/trajectory.csv" "$work/three-d/trajectory.csv"
"$py" "$src/scripts/plot/plot_trajectory.py" "$work/three-d" "$work/nominal" \
  --out "$work/plots/three-d" --separate > "$work/plots/three-d.list"
images=()
while IFS= read -r path; do
  images+=("$path")
done < "$work/plots/three-d.list"
if [ "${#images[@]}" -ne 16 ]; then
  echo "FAIL: expected 16 images with a 3-D run (8 figures x png, svg), got ${#images[@]}" >&2
  exit 1
fi
if ! grep -q 'three-d-ground-track.png$' "$work/plots/three-d.list"; then
  echo "FAIL: no ground-track figure for a 3-D trajectory" >&2
  exit 1
fi
"$py" "$src/tests/plots/check_images.py" "${images[@]}"

# The rotation study's figure from a synthetic CSV in `ascent rotation-study`'s form, one
# azimuth's 3-D flight failed (empty flown cells).
{
  printf 'azimuth_deg,planar_inertial_speed_km_s,flown_inertial_speed_km_s,delta_inertial_speed_km_s,'
  printf 'planar_inertial_flight_path_angle_deg,flown_inertial_flight_path_angle_deg,delta_inertial_flight_path_angle_deg,'
  printf 'planar_perigee_altitude_km,flown_perigee_altitude_km,delta_perigee_altitude_km,'
  printf 'planar_apogee_altitude_km,flown_apogee_altitude_km,delta_apogee_altitude_km,'
  printf 'planar_inclination_deg,flown_inclination_deg,delta_inclination_deg,flown_status\n'
  printf '0,8.4,8.41,0.01,0,0.1,0.1,80,85,5,300,320,20,90,89,-1,ok\n'
  printf '90,8.8,8.85,0.05,0,0.2,0.2,90,95,5,700,760,60,28.5,28.5,0,ok\n'
  printf '270,8.0,,,0,,,-500,,,100,,,151.5,,,"ground impact, t = 100 s"\n'
} > "$work/rotation-study.csv"
"$py" "$src/scripts/figures/rotation_study.py" "$work/rotation-study.csv" \
  --out "$work/plots/rotation-study" > "$work/plots/rotation-study.txt"
grep -q '^rotation_study: 3 azimuths, largest |delta v| 50.0 m/s at 90 deg$' "$work/plots/rotation-study.txt"
"$py" "$src/tests/plots/check_images.py" "$work/plots/rotation-study.png" "$work/plots/rotation-study.svg"

"$py" "$src/scripts/figures/fig7.py" \
  "$work/nominal" "$work/lofted" "$work/long-coast/summary.json" \
  --out "$work/plots/fig7" > "$work/plots/fig7.txt"
"$py" "$src/tests/plots/check_images.py" "$work/plots/fig7.png" "$work/plots/fig7.svg"
if ! grep -qE '^fig7: speed at 185\.2 km = [0-9.]+ km/s \(linear\), [0-9.]+ km/s \(quadratic\)$' \
  "$work/plots/fig7.txt"; then
  echo "FAIL: fig7.py printed no result line in the contract's form:" >&2
  cat "$work/plots/fig7.txt" >&2
  exit 1
fi

# Refusals: a CSV with a wrong header, a mission without --ascent, a failed run's summary.
mkdir -p "$work/bad"
printf 'time,speed\n0,0\n' > "$work/bad/trajectory.csv"
if "$py" "$src/scripts/plot/plot_trajectory.py" "$work/bad" --out "$work/bad/x" \
  2> "$work/bad/err"; then
  echo "FAIL: plot_trajectory.py accepted a CSV with a wrong header" >&2
  exit 1
fi
grep -q 'expected it to start with' "$work/bad/err"
if "$py" "$src/scripts/figures/fig7.py" "$src/missions/rally6/problem-1.yaml" "$work/nominal" \
  --out "$work/bad/f" 2> "$work/bad/err7"; then
  echo "FAIL: fig7.py took a mission without --ascent" >&2
  exit 1
fi
grep -q 'needs --ascent' "$work/bad/err7"
printf '{"mission": "m", "status": "failed", "reason": "did not converge"}\n' \
  > "$work/bad/summary.json"
if "$py" "$src/scripts/figures/fig7.py" "$work/bad" "$work/nominal" --out "$work/bad/f" \
  2> "$work/bad/err7"; then
  echo "FAIL: fig7.py took a failed run" >&2
  exit 1
fi
grep -q 'needs converged runs' "$work/bad/err7"
echo "PASS: plots in $work/plots"
