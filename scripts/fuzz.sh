#!/usr/bin/env bash
# Longer, timed fuzzing of the front end (tests/fuzz/mission_fuzzer.cpp), beyond CI's fixed pass.
#   scripts/fuzz.sh [SECONDS] [JOBS]     default 600 s, 1 job; ASCENT_FUZZ_BUILD=DIR to use DIR
# Builds build-fuzz/ with clang (-DASCENT_FUZZ=ON: libFuzzer + ASan + UBSan), seeds a corpus from
# missions/, the fixtures and tests/fuzz/corpus/ (tests/fuzz/make_corpus.sh), and fuzzes for
# SECONDS with a random seed, keeping what it learns in build-fuzz/fuzz-corpus/ between runs.
# Several JOBS run as separate libFuzzer processes, each logging to build-fuzz/fuzz-N.log.
# A finding is written to build-fuzz/fuzz-artifacts/; to keep it, copy it to
# tests/fuzz/corpus/<what-it-found>, fix the bug, and add a unit test of that name (then every
# CI run replays it: ctest fuzz.corpus).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
jobs=${2:-1}

root=$PWD
build=${ASCENT_FUZZ_BUILD:-$root/build-fuzz}  # an existing -DASCENT_FUZZ=ON build may be named instead
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DASCENT_FUZZ=ON >/dev/null
cmake --build "$build" -j"$(nproc)" --target mission_fuzzer

seeds="$build/fuzz-seeds"
learned="$build/fuzz-corpus"
artifacts="$build/fuzz-artifacts"
bash tests/fuzz/make_corpus.sh "$root" "$seeds"
mkdir -p "$learned" "$artifacts"

# The first corpus folder receives new inputs; the seeds stay as generated. -timeout is a hang
# detector only: each input's work is bounded by count (tests/fuzz/run_fuzz.sh says why 600 s).
parallel=()
if ((jobs > 1)); then parallel=(-jobs="$jobs" -workers="$jobs"); fi
status=0
(cd "$build" && ./tests/fuzz/mission_fuzzer "$learned" "$seeds" -max_total_time="$seconds" -timeout=600 \
  -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 "-artifact_prefix=$artifacts/" "${parallel[@]}") ||
  status=$?
if ((status != 0)); then
  echo "fuzz.sh: finding(s) in $artifacts/:" >&2
  ls -l "$artifacts" >&2
  exit 1
fi
echo "fuzz.sh: no finding in $seconds s; corpus $(find "$learned" -type f | wc -l) inputs in $learned"
