#!/usr/bin/env bash
# Every output a user sees, from one build, into one folder, so that a restructuring can be held
# to "byte-identical": run it on the baseline and on the change, then `diff -r` the two folders.
# It solves every shipped mission and fixture (files, stdout in both formats, stderr, exit code),
# validates and checks them, prints the schema, and runs a few sweeps and a study.
#   scripts/dev/output_snapshot.sh BUILD_DIR OUT_DIR
set -u
build=${1:?usage: output_snapshot.sh BUILD_DIR OUT_DIR}
out=${2:?usage: output_snapshot.sh BUILD_DIR OUT_DIR}
ascent=$(realpath "$build/ascent")
repo=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$out" && mkdir -p "$out" && out=$(realpath "$out")
cd "$repo" || exit 2
export LC_ALL=C

# Runs one command; its stdout, stderr and exit code land under $out/$1.
run() {
  local name=$1; shift
  mkdir -p "$out/$(dirname "$name")"
  "$@" >"$out/$name.stdout" 2>"$out/$name.stderr"
  echo $? >"$out/$name.rc"
}

for f in missions/*/*.yaml tests/fixtures/*/*.yaml; do
  key=${f%.yaml}
  run "solve/$key" "$ascent" solve "$f" --out "$out/files/$key"
  run "json/$key" "$ascent" solve "$f" --format json --out "$out/files-json/$key"
  run "validate/$key" "$ascent" validate "$f"
done
run check/missions "$ascent" check missions
run check/fixtures "$ascent" check tests/fixtures/good tests/fixtures/newton
run schema "$ascent" schema
run sweep/duration "$ascent" sweep missions/rally6/problem-1.yaml --vary burn1.duration=116s:120s:1s --jobs 1 --out "$out/sweep-duration.csv"
run sweep/random "$ascent" sweep missions/rally6/problem-2.yaml --vary "environment.earth_radius=uniform(6370km,6380km)" --samples 5 --seed 7 --jobs 2 --out "$out/sweep-random.csv"
run sweep/vehicle "$ascent" sweep missions/vehicle/table6-problem-1.yaml --vary vehicle.payload=1000kg:3000kg:1000kg --jobs 2 --out "$out/sweep-vehicle.csv"
run atmosphere "$ascent" atmosphere us1976
run apogee "$ascent" apogee
# The study's tables have one column of wall-clock time (the 9th field): blank it.
"$ascent" study >"$out/study.full" 2>&1
awk -F'|' 'BEGIN { OFS = "|" } /^\|/ && NF > 9 { $9 = " " } { print }' "$out/study.full" >"$out/study.stdout"; rm -f "$out/study.full"
# Solve writes no timestamps, but a summary names the folder it wrote: make those relative.
grep -rl "$out" "$out" 2>/dev/null | xargs -r sed -i "s#$out#OUT#g"
# An optimisation's closing line on stderr reports its wall-clock time per flight: blank the figure.
grep -rl "ms per flight" "$out" 2>/dev/null | xargs -r sed -i -E "s#[0-9.e+-]+ ms per flight#N ms per flight#g"
echo "snapshot of $(find "$out" -type f | wc -l) files in $out"
