#!/usr/bin/env bash
# The injection figures on real outputs: solve the two-goal Fig. 7 mission for every launch
# azimuth from 0 to 360 deg in 1 deg steps, draw Fig. 8 and Fig. 9 from its injection-table.csv,
# draw Fig. 3 from `ascent apogee` (through a file and by letting fig3.py run the binary), and
# check every image and the printed bands and mark.
#
#   run_injection_plots.sh ASCENT_BINARY SOURCE_DIR WORK_DIR
#
# Reference values: the reference page computes the band edges for the report's own example
# (v' = 7.833 km/s, y1 = 64 km): perigee below 100 nmi for 187.06 < a0 < 352.95 deg, suborbital
# for 194.91 < a0 < 345.10. This mission's v' is 2.2 m/s lower and its y1 71.5 km, which widens
# the first band to 186.75-353.26 deg (bisected on 0.01 deg rows); the 1 deg rows inside are then
# 187-353 and 195-345, asserted to 1 deg (one row). Fig. 3's mark at 8.246 km/s: vis-viva gives
# 1063.11 nmi (`ascent apogee --speed 8.246km/s`; the reference page's 1063 nmi), and linear
# interpolation between rows 5 m/s apart is good to 0.1 nmi there, so 0.5 nmi.
# Exit 0 pass, 1 fail, 77 skip (Debian's python3-matplotlib is not installed).
set -euo pipefail

if [ "$#" -ne 3 ]; then
  echo "usage: $0 ASCENT_BINARY SOURCE_DIR WORK_DIR" >&2
  exit 2
fi
ascent=$1
src=$2
work=$3
py=/usr/bin/python3

if ! "$py" -c 'import matplotlib' 2>/dev/null; then
  echo "SKIP: $py has no matplotlib (apt-get install python3-matplotlib)"
  exit 77
fi

rm -rf "$work"
mkdir -p "$work"
"$ascent" solve "$src/missions/rally6/fig7-two-goals.yaml" --out "$work/run" \
  --set 'launch_site.azimuth={from: 0 deg, to: 360 deg, step: 1 deg}' > "$work/run.txt" 2> "$work/run.log"
rows=$(($(wc -l < "$work/run/injection-table.csv") - 1))
[[ $rows == 361 ]] || { echo "FAIL: injection-table.csv has $rows rows, expected 361" >&2; exit 1; }

"$py" "$src/scripts/figures/fig8_fig9.py" "$work/run" --out "$work/plots/injection" > "$work/fig8.txt"
cat "$work/fig8.txt"
"$ascent" apogee --perigee-altitude 185.2km --speed 7.8km/s:8.6km/s:0.005km/s > "$work/apogee.csv"
"$py" "$src/scripts/figures/fig3.py" "$work/apogee.csv" --mark 8.246 --out "$work/plots/fig3" > "$work/fig3.txt"
"$py" "$src/scripts/figures/fig3.py" --ascent "$ascent" --mark 8.246 --out "$work/plots/fig3-solved" \
  > "$work/fig3-solved.txt"
cat "$work/fig3.txt"
"$py" "$src/tests/plots/check_images.py" \
  "$work/plots/injection-fig8.png" "$work/plots/injection-fig8.svg" \
  "$work/plots/injection-fig9.png" "$work/plots/injection-fig9.svg" \
  "$work/plots/fig3.png" "$work/plots/fig3.svg" "$work/plots/fig3-solved.png" "$work/plots/fig3-solved.svg"

band() {  # WHAT LO HI: the printed band lies within 1 deg of LO..HI
  local line
  line=$(grep -E "^fig8: $1 for launch azimuths [0-9.]+ to [0-9.]+ deg$" "$work/fig8.txt") || {
    echo "FAIL: fig8_fig9.py printed no '$1' band" >&2
    exit 1
  }
  "$py" -c 'import sys, re; lo, hi = map(float, re.findall(r"([0-9.]+) to ([0-9.]+)", sys.argv[1])[0]);
sys.exit(abs(lo - float(sys.argv[2])) > 1 or abs(hi - float(sys.argv[3])) > 1)' "$line" "$2" "$3" || {
    echo "FAIL: $line; expected about $2 to $3 deg" >&2
    exit 1
  }
}
band "perigee below 185.2 km" 187 353
band "suborbital" 195 345
mark=$(sed -nE 's/^fig3: apogee at 8\.246 km\/s = ([0-9.]+) nmi.*/\1/p' "$work/fig3.txt")
"$py" -c 'import sys; sys.exit(abs(float(sys.argv[1]) - 1063.11) > 0.5)' "${mark:-0}" || {
  echo "FAIL: Fig. 3 mark ${mark:-none} nmi at 8.246 km/s, expected 1063.11" >&2
  exit 1
}
cmp -s "$work/fig3.txt" <(sed 's/fig3-solved/fig3/' "$work/fig3-solved.txt") || {
  echo "FAIL: fig3.py from the CSV and by running ascent disagree" >&2
  exit 1
}
echo "PASS: injection plots in $work/plots"
