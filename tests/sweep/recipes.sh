#!/usr/bin/env bash
# The multi-machine recipes, run for real on this machine:
#  * scripts/sweep/parallel-shards.sh with GNU parallel, `-S 2/:` (this machine, two shards at a
#    time) standing in for ssh hosts, merged output == the unsharded
#    sweep byte for byte, also with a shard that is empty and with failing cases (exit 1);
#  * scripts/sweep/slurm-array.sbatch submitted to a stand-in sbatch (tests/sweep/fake-slurm) that
#    runs the array's tasks here with SLURM_ARRAY_TASK_ID etc. set, then slurm-merge.sh: == too;
#    a missing shard makes the merge refuse (exit 2) and write nothing.
# Reference: interface.md ("Sweeps": shards concatenated in order, keeping the first header, equal
# the unsharded output byte for byte). Comparisons are exact (cmp).
# shellcheck source=../cli/lib.sh
source "$(dirname "$0")/../cli/lib.sh"
RECIPES="$SOURCE_DIR/scripts/sweep"

sweep_args=("$PROBLEM1" --vary "burn1.duration=30,118,119.5" --vary "burn1.tilt.start=uniform(8 s, 12 s)"
  --samples 2 --seed 5)
run whole "$ASCENT" sweep "${sweep_args[@]}" --jobs 2
expect_status whole 1  # the 30 s cases fail

if command -v parallel >/dev/null; then
  for shards in 3 9; do  # 6 cases: 9 shards leave three empty
    run "parallel$shards" "$RECIPES/parallel-shards.sh" -n "$shards" -S 2/: -a "$ASCENT" \
      -o "$SCRATCH/parallel$shards.csv" -- "${sweep_args[@]}" --jobs 1
    expect_status "parallel$shards" 1
    cmp -s "$SCRATCH/whole.out" "$SCRATCH/parallel$shards.csv" ||
      fail "GNU parallel with $shards shards: the merged output differs from the unsharded one"
    grep -q "^shard [0-9]/$shards: ascent: [0-9] of [0-9] cases failed" "$SCRATCH/parallel$shards.err" ||
      fail "the shards' messages were not passed on: $(err "parallel$shards")"
  done
  run parallel_bad "$RECIPES/parallel-shards.sh" -n 2 -a "$ASCENT" -o "$SCRATCH/bad.csv" -- "$PROBLEM1" \
    --vary "burn1.tilt.amplitude=-0.01"
  expect_status parallel_bad 2
  [[ ! -e $SCRATCH/bad.csv && ! -e $SCRATCH/bad.csv.partial ]] || fail "a rejected sweep left an output"
else
  fail "GNU parallel is not installed (Debian: parallel; scripts/setup.sh installs it)"
fi

# Slurm: the array of 4 tasks, then the merge.
(
  cd "$SCRATCH" || exit 1
  PATH="$SOURCE_DIR/tests/sweep/fake-slurm:$PATH" ASCENT="$ASCENT" \
    sbatch --parsable --array=1-4 "$RECIPES/slurm-array.sbatch" "$SCRATCH/slurm" "${sweep_args[@]}" >jobid
) || fail "the array job failed: $(cat "$SCRATCH"/ascent-sweep-*.log)"
[[ $(cat "$SCRATCH/slurm/shard-1.status") == 1 ]] || fail "shard 1 did not record its failed cases' status 1"
run merge "$RECIPES/slurm-merge.sh" "$SCRATCH/slurm" 4 "$SCRATCH/slurm.csv"
expect_status merge 1
cmp -s "$SCRATCH/whole.out" "$SCRATCH/slurm.csv" || fail "the Slurm array's merged output differs from the unsharded one"
ls "$SCRATCH"/ascent-sweep-*_4.log >/dev/null 2>&1 || fail "no log of task 4 (the #SBATCH --output pattern)"

rm "$SCRATCH/slurm/shard-3.csv"
run merge_missing "$RECIPES/slurm-merge.sh" "$SCRATCH/slurm" 4 "$SCRATCH/incomplete.csv"
expect_status merge_missing 2
expect_err_contains merge_missing "shards not complete in $SCRATCH/slurm: 3 (of 4)"
[[ ! -e $SCRATCH/incomplete.csv ]] || fail "an incomplete merge was written"

finish
