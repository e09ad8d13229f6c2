#!/usr/bin/env bash
# Draws the README's figures from real runs: solves Problem 1, Problem 2 and Run 3 (the report's
# Runs 1-3) with the given binary and writes small PNGs (100 dpi, each under 300 kB) for GitHub:
#
#   problem-1.png   the six trajectory panels of Problem 1 (scripts/plot/plot_trajectory.py)
#   runs-1-3.png    the three runs overlaid
#   fig7.png        Fig. 7 of the report: injection altitude against speed (scripts/figures/fig7.py)
#   fig3.png        Fig. 3: apogee altitude against perigee injection speed (scripts/figures/fig3.py)
#   injection-fig8.png, injection-fig9.png
#                   Fig. 8 and 9: azimuth, inclination and speed against the launch azimuth, from
#                   the two-goal Fig. 7 mission solved for every azimuth (scripts/figures/fig8_fig9.py)
#
#   scripts/docs/make_images.sh ASCENT_BINARY [OUT_DIR]     (OUT_DIR default: scripts/docs/images)
#
# Needs Debian's python3-matplotlib (/usr/bin/python3). Prints the images written.
set -euo pipefail

if [ "$#" -lt 1 ] || [ "$#" -gt 2 ]; then
  echo "usage: $0 ASCENT_BINARY [OUT_DIR]" >&2
  exit 2
fi
src=$(cd "$(dirname "$0")/../.." && pwd)
ascent=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
out=${2:-$src/scripts/docs/images}
py=/usr/bin/python3
dpi=100
max_bytes=300000

work=$(mktemp -d "${TMPDIR:-/tmp}/ascent-images.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

for mission in problem-1 problem-2 run-3; do
  "$ascent" solve "$src/missions/rally6/$mission.yaml" --out "$work/$mission" --format json \
    > "$work/$mission.json" 2> "$work/$mission.log" || {
    echo "make_images: ascent solve $mission failed:" >&2
    tail -5 "$work/$mission.log" >&2
    exit 1
  }
done

"$py" "$src/scripts/plot/plot_trajectory.py" "$work/problem-1" --label "Problem 1 (Run 1)" \
  --out "$out/problem-1" --format png --dpi "$dpi" > /dev/null
"$py" "$src/scripts/plot/plot_trajectory.py" "$work/problem-1" "$work/problem-2" "$work/run-3" \
  --label "Run 1 (Problem 1)" --label "Run 2 (Problem 2)" --label "Run 3" \
  --title "RALLY 6, Appendix D: Runs 1-3" --out "$out/runs-1-3" --format png --dpi "$dpi" > /dev/null
"$py" "$src/scripts/figures/fig7.py" "$work/problem-1" "$work/problem-2" "$work/run-3" \
  --out "$out/fig7" --format png --dpi "$dpi" > "$work/fig7.txt"

"$py" "$src/scripts/figures/fig3.py" --ascent "$ascent" --mark 8.246 \
  --out "$out/fig3" --format png --dpi "$dpi" > /dev/null
"$ascent" solve "$src/missions/rally6/fig7-two-goals.yaml" --out "$work/fig7-two-goals" \
  --set 'launch_site.azimuth={from: 0 deg, to: 360 deg, step: 1 deg}' > /dev/null 2> "$work/fig7-two-goals.log" || {
  echo "make_images: ascent solve fig7-two-goals failed:" >&2
  tail -5 "$work/fig7-two-goals.log" >&2
  exit 1
}
"$py" "$src/scripts/figures/fig8_fig9.py" "$work/fig7-two-goals" --out "$out/injection" \
  --format png --dpi "$dpi" > /dev/null

# The README's Monte Carlo (section "Guided ascent and Monte Carlo"): 1705 dispersed cases of the
# guided 51.6 deg mission, perigee error against apogee error.
"$ascent" sweep "$src/missions/guided/iss-inclination-wind.yaml" \
  --vary "vehicle.first.thrust_scale=disperse(3%)" --vary "vehicle.second.thrust_scale=disperse(3%)" \
  --vary "vehicle.first.isp_scale=disperse(1%)" --vary "vehicle.second.isp_scale=disperse(1%)" \
  --vary "vehicle.payload=disperse(1%)" --vary "burn1.tilt.amplitude=disperse(5%)" \
  --vary "environment.density_scale=normal(1,0.05)" --samples 1705 --seed 21 --jobs 2 \
  --out "$work/montecarlo.csv" > /dev/null 2> "$work/montecarlo.log" || {
  echo "make_images: the Monte Carlo sweep failed:" >&2
  tail -5 "$work/montecarlo.log" >&2
  exit 1
}
"$py" "$src/scripts/plot/plot_sweep.py" "$work/montecarlo.csv" --x perigee_error_km --y apogee_error_km \
  --out "$out/montecarlo" --format png --dpi "$dpi" > /dev/null

status=0
for image in problem-1 runs-1-3 fig7 fig3 injection-fig8 injection-fig9 montecarlo; do
  size=$(stat -c %s "$out/$image.png")
  echo "$out/$image.png ($size bytes)"
  if [ "$size" -ge "$max_bytes" ]; then
    echo "make_images: $out/$image.png is $size bytes, over the $max_bytes the README allows" >&2
    status=1
  fi
done
exit "$status"
