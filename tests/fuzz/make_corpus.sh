#!/usr/bin/env bash
# Builds the fuzzer's seed corpus in OUT_DIR (emptied first): every mission under missions/, the
# good and bad fixtures, the findings kept in tests/fuzz/corpus/, and a few `--set` and `--vary`
# seeds (a mission, then NUL-separated arguments: see mission_fuzzer.cpp) so that mutation starts
# from overrides and sweeps that load. Generated at test time, so a new mission or fixture is a seed at once.
# Usage: make_corpus.sh SOURCE_DIR OUT_DIR
set -euo pipefail
source_dir=${1:?usage: $0 SOURCE_DIR OUT_DIR}
out=${2:?usage: $0 SOURCE_DIR OUT_DIR}

rm -rf "$out"
mkdir -p "$out"
# Names keep their origin (missions/rally6/problem-1.yaml -> missions_rally6_problem-1.yaml), so a
# crash report on a seed says which file it was.
copy() {  # FILE
  local relative=${1#"$source_dir"/}
  cp "$1" "$out/${relative//\//_}"
}
while IFS= read -r -d '' file; do copy "$file"; done < <(
  find "$source_dir/missions" "$source_dir/tests/fixtures/good" "$source_dir/tests/fixtures/bad" \
    "$source_dir/tests/fixtures/newton" \
    -name '*.yaml' -type f -print0)
while IFS= read -r -d '' file; do copy "$file"; done < <(
  find "$source_dir/tests/fuzz/corpus" -type f ! -name '*.md' -print0)

mission="$source_dir/tests/fixtures/good/minimal.yaml"
write_set_seed() {  # NAME ARGUMENT...
  local name=$1
  shift
  { cat "$mission"; printf '\0%s' "$@"; } >"$out/set_$name"
}
write_set_seed duration 'burn1.duration=130 s'
write_set_seed iterations 'targets.1.max_iterations=1'
write_set_seed tilt_block 'coast1.tilt={amplitude: -0.001 rad/s, start: 1 s, duration: 2 s}'
write_set_seed environment 'environment.atmosphere=vacuum' 'environment.aerodynamics=none'
write_set_seed guesses 'targets.1.guesses=[-0.002, -0.004]'
write_set_seed unknown_path 'burn1.durration=1'
write_set_seed sweep_range '--vary burn1.duration=118s:122s:1s'
write_set_seed sweep_grid '--vary burn1.tilt.amplitude=-0.001,-0.002' '--vary coast1.duration=9 s,10 s'
write_set_seed sweep_samples '--vary burn1.initial_mass=disperse(1%)' '--vary burn1.diameter=uniform(2.9,3.1)' \
  '--samples 3' '--seed 7'
