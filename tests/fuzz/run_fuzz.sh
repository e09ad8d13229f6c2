#!/usr/bin/env bash
# The fuzz ctests (label fuzz), in a private work folder under the build tree.
#   run_fuzz.sh FUZZER SOURCE_DIR WORK_DIR regression
#       every seed (missions, fixtures, tests/fuzz/corpus findings) run once: a regression suite.
#   run_fuzz.sh FUZZER SOURCE_DIR WORK_DIR pass RUNS SEED
#       a fixed, repeatable pass: RUNS executions from the seed corpus with libFuzzer seed SEED.
#       Same binary, corpus and seed, same inputs tried, so a submission never fails by chance.
# A crash leaves its input in WORK_DIR/artifacts/; the log says how to keep it as a finding.
set -euo pipefail
fuzzer=${1:?usage: $0 FUZZER SOURCE_DIR WORK_DIR regression|pass [RUNS SEED]}
source_dir=${2:?}
work=${3:?}
mode=${4:?}

corpus="$work/corpus"
bash "$source_dir/tests/fuzz/make_corpus.sh" "$source_dir" "$corpus"
rm -rf "$work/artifacts"
mkdir -p "$work/artifacts"
# Leaks are findings too; an abort (not exit 1) keeps a core-less, clear report.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# libFuzzer's limits: 2 GiB and a hang detector. Each input's work is bounded by count, not time
# (mission_fuzzer.cpp: 24 RK4 steps and 2000 dopri5 steps a stage, 24 trials, 30 optimiser
# flights; the loader is linear in the 16 KiB text), so an input that finishes does so in well
# under a second even under ASan; the 600 s timeout is only for an input that never finishes (a
# loop no count bounds), far beyond what any load factor makes of the bounded work. It was 30 s,
# which a slow input on a loaded machine once reached by chance (fuzz.pass, exit 8).
limits=(-timeout=600 -rss_limit_mb=2048 -max_len=16384 "-artifact_prefix=$work/artifacts/")

status=0
case $mode in
  regression)
    mapfile -t seeds < <(find "$corpus" -type f | sort)
    echo "running ${#seeds[@]} seeds once each"
    "$fuzzer" "${limits[@]}" "${seeds[@]}" >"$work/log" 2>&1 || status=$?
    ;;
  pass)
    runs=${5:?RUNS}
    seed=${6:?SEED}
    "$fuzzer" "${limits[@]}" -runs="$runs" -seed="$seed" -print_final_stats=1 "$corpus" >"$work/log" 2>&1 || status=$?
    grep -E '^(#[0-9]+ +DONE|stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb))' "$work/log" || true
    ;;
  *)
    echo "unknown mode $mode" >&2
    exit 2
    ;;
esac

if ((status != 0)); then
  tail -n 80 "$work/log"
  echo "FUZZ FINDING (exit $status). The input is in $work/artifacts/:" >&2
  ls -l "$work/artifacts" >&2
  echo "Keep it: copy it to tests/fuzz/corpus/<what-it-found>, fix the bug, add a unit test of that name." >&2
  exit 1
fi
tail -n 3 "$work/log"
