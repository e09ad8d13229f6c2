#!/usr/bin/env bash
# scripts/plot/plot_sweep.py on a synthetic sweep CSV in `ascent sweep`'s form (no solver): a
# histogram of one column and a scatter of two, with failed rows (a quoted reason holding a
# comma) and an ok row whose drawn column is empty, so the counts in the title are each tested;
# then the refusals (an unknown column, a CSV that is not a sweep's), exit 2.
#
#   run_sweep_plots.sh SOURCE_DIR WORK_DIR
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
script="$src/scripts/plot/plot_sweep.py"

if ! "$py" -c 'import matplotlib' 2>/dev/null; then
  echo "SKIP: $py has no matplotlib (apt-get install python3-matplotlib)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"

# 200 cases: perigee and apogee errors correlated, every 40th failed, case 7's apogee empty.
"$py" - "$work/sweep.csv" <<'PY'
import math, random, sys
rng = random.Random(20261224)
with open(sys.argv[1], "w", newline="") as f:
    f.write("case,thrust_scale,status,reason,final_perigee_altitude_km,final_apogee_altitude_km\n")
    for case in range(1, 201):
        scale = rng.gauss(1.0, 0.01)
        if case % 40 == 0:
            f.write(f'{case},{scale!r},failed,"ground impact, t = {case} s",,\n')
            continue
        perigee = 200.0 + 50.0 * (scale - 1.0) + rng.gauss(0.0, 0.2)
        apogee = "" if case == 7 else repr(300.0 + 80.0 * (scale - 1.0) + rng.gauss(0.0, 0.3))
        f.write(f"{case},{scale!r},ok,,{perigee!r},{apogee}\n")
PY

failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# A histogram: 195 ok rows, all with a perigee; 5 failed.
"$py" "$script" "$work/sweep.csv" --x final_perigee_altitude_km --out "$work/plots/perigee" >"$work/hist.out"
[[ $(head -1 "$work/hist.out") == "plot_sweep: 195 cases drawn, 5 failed" ]] || fail "histogram: $(head -1 "$work/hist.out")"
mapfile -t images < <(tail -n +2 "$work/hist.out")
[[ ${images[*]} == "$work/plots/perigee.png $work/plots/perigee.svg" ]] || fail "histogram wrote ${images[*]}"
"$py" "$src/tests/plots/check_images.py" "${images[@]}" || fail "histogram images"

# A scatter: case 7 has no apogee, so 194 drawn and one ok row counted apart.
"$py" "$script" "$work/sweep.csv" --x final_perigee_altitude_km --y final_apogee_altitude_km \
  --out "$work/plots/perigee-apogee" >"$work/scatter.out"
[[ $(head -1 "$work/scatter.out") == "plot_sweep: 194 cases drawn, 5 failed, 1 ok without a value" ]] ||
  fail "scatter: $(head -1 "$work/scatter.out")"
mapfile -t images < <(tail -n +2 "$work/scatter.out")
"$py" "$src/tests/plots/check_images.py" "${images[@]}" || fail "scatter images"

# Refusals: exit 2 with the reason.
status=0
"$py" "$script" "$work/sweep.csv" --x final_inclination_deg --out "$work/bad" 2>"$work/bad.err" || status=$?
[[ $status == 2 ]] || fail "an unknown column: exit $status"
grep -q "no column 'final_inclination_deg'" "$work/bad.err" || fail "an unknown column: $(cat "$work/bad.err")"
printf 'time_s,altitude_km\n0,0\n' >"$work/trajectory.csv"
status=0
"$py" "$script" "$work/trajectory.csv" --x altitude_km --out "$work/bad" 2>"$work/bad.err" || status=$?
[[ $status == 2 ]] || fail "a CSV that is not a sweep's: exit $status"
grep -q "no 'status' column" "$work/bad.err" || fail "not a sweep: $(cat "$work/bad.err")"
[[ ! -e "$work/bad.png" ]] || fail "a refused plot left $work/bad.png"

if ((failures > 0)); then
  exit 1
fi
echo "PASS: sweep plots in $work/plots"
