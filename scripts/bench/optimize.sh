#!/usr/bin/env bash
# The optimiser's cost, for the README's "Optimal ascent" section: each shipped optimise mission
# solved by `ascent solve` on one core (the program is single-threaded; taskset pins it when
# available), with its wall time, the solver's iterations and flights, the time per flight and
# the objective. A benchmark, not a test: timings on a shared machine vary, so nothing here asserts.
#
#   scripts/bench/optimize.sh [--build DIR] [--repeat N] [MISSION...]
#
#   --build DIR   the CMake build folder with `ascent` (default: build)
#   --repeat N    solve each mission N times and keep the fastest (default 3)
#   MISSION       default: missions/benchmarks/delta-iii.yaml missions/vehicle/table6-optimal-payload.yaml
set -euo pipefail

build=build
repeat=3
missions=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --build) build=$2; shift ;;
    --repeat) repeat=$2; shift ;;
    -*) sed -n '2,/^set -euo/{/^#/s/^# \{0,1\}//p}' "$0" >&2; exit 2 ;;
    *) missions+=("$1") ;;
  esac
  shift
done
[[ ${#missions[@]} -gt 0 ]] || missions=(missions/benchmarks/delta-iii.yaml missions/vehicle/table6-optimal-payload.yaml)
ascent=$build/ascent
[[ -x $ascent ]] || { echo "optimize: $ascent is not built (cmake --build $build --target ascent)" >&2; exit 2; }
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
work=$(mktemp -d "${TMPDIR:-/tmp}/ascent-optimize.XXXXXX")
trap 'rm -rf "$work"' EXIT

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
printf '| %s | %s | %s | %s | %s | %s | %s |\n' mission status objective iterations flights "ms per flight" "wall s (best of $repeat)"
printf '|---|---|---|---:|---:|---:|---:|\n'
for mission in "${missions[@]}"; do
  best=
  for ((k = 0; k < repeat; ++k)); do
    start=$(date +%s%N)
    "${pin[@]}" "$ascent" solve "$mission" --out "$work/out" --format json >"$work/summary.json" 2>"$work/stderr" || true
    wall_ns=$(( $(date +%s%N) - start ))
    if [[ -z $best ]] || (( wall_ns < best )); then best=$wall_ns; fi
  done
  line=$(grep '^optimisation: ' "$work/stderr" | tail -1)   # "optimisation: optimal, 230 iterations, 10357 flights, 0.321 ms per flight"
  /usr/bin/python3 - "$work/summary.json" "$mission" "$best" "$line" <<'PY'
import json, re, sys
summary, mission, wall, line = json.load(open(sys.argv[1])), sys.argv[2], int(sys.argv[3]) * 1e-9, sys.argv[4]
o = summary["optimization"]
per_flight = re.search(r"([0-9.]+) ms per flight", line)
objective = f'{o["objective"]["name"]} {o["objective"]["value"]:.6g} {o["objective"].get("unit", "")}'.strip()
print(f'| {mission} | {o["status"]} | {objective} | {o["iterations"]} | {o["evaluations"]} | '
      f'{per_flight.group(1) if per_flight else "?"} | {wall:.2f} |')
PY
done
