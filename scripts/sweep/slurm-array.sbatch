#!/usr/bin/env bash
# One shard of an `ascent sweep` per task of a Slurm job array: task K of an array 1-N runs
# `ascent sweep ... --shard K/N` with the task's CPUs and writes OUTDIR/shard-K.csv (through
# shard-K.csv.partial, so a file without .partial is complete). Submit, then merge when all are done:
#
#   jid=$(sbatch --parsable --array=1-16 scripts/sweep/slurm-array.sbatch OUTDIR MISSION.yaml --vary PATH=SPEC...)
#   sbatch --dependency=afterok:"$jid" --wrap "scripts/sweep/slurm-merge.sh OUTDIR 16 sweep.csv"
#
# The array must be 1-N (no step, any %limit); N shards is N tasks. A shard whose cases fail still
# succeeds as a Slurm task (the failures are rows); its exit status, 1, is kept in shard-K.status
# for the merge. Set ASCENT to the binary if it is not on the nodes' PATH.
#SBATCH --job-name=ascent-sweep
#SBATCH --cpus-per-task=4
#SBATCH --output=ascent-sweep-%A_%a.log
set -euo pipefail

[[ $# -ge 2 ]] || { echo "usage: sbatch --array=1-N $0 OUTDIR MISSION.yaml --vary PATH=SPEC..." >&2; exit 2; }
: "${SLURM_ARRAY_TASK_ID:?not a task of a job array: submit with sbatch --array=1-N}"
count=${SLURM_ARRAY_TASK_COUNT:?Slurm did not say how many tasks the array has}
if [[ ${SLURM_ARRAY_TASK_MIN:-1} != 1 || ${SLURM_ARRAY_TASK_MAX:-$count} != "$count" ]]; then
  echo "slurm-array: the array must be 1-N (got ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?}, $count tasks)" >&2
  exit 2
fi
outdir=$1
shift
mkdir -p "$outdir"
shard=$SLURM_ARRAY_TASK_ID

status=0
"${ASCENT:-ascent}" sweep "$@" --shard "$shard/$count" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$outdir/shard-$shard.csv" || status=$?
echo "$status" >"$outdir/shard-$shard.status"
# Failed cases are results, not a failed task: only other statuses fail the task (and afterok).
[[ $status == 1 ]] && exit 0
exit "$status"
