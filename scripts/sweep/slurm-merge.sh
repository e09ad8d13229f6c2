#!/usr/bin/env bash
# The merge step of scripts/sweep/slurm-array.sbatch: checks that every one of the N shards in
# OUTDIR completed, and merges them into OUT.csv (through OUT.csv.partial), equal byte for byte
# to the unsharded sweep.
#   scripts/sweep/slurm-merge.sh OUTDIR N OUT.csv
# Exit status: 0 every case ok, 1 some case failed (see the rows' status and reason), 2 a shard
# is missing or incomplete (nothing is written then), else the first failing shard's status.
set -euo pipefail

[[ $# -eq 3 && $2 =~ ^[1-9][0-9]*$ ]] || { echo "usage: $0 OUTDIR N OUT.csv" >&2; exit 2; }
outdir=$1
count=$2
out=$3

files=()
missing=()
worst=0
for ((k = 1; k <= count; k++)); do
  file=$outdir/shard-$k.csv
  files+=("$file")
  if [[ ! -f $file || ! -f $outdir/shard-$k.status ]]; then
    missing+=("$k")
    continue
  fi
  status=$(<"$outdir/shard-$k.status")
  case $status in
    0) ;;
    1) [[ $worst == 0 ]] && worst=1 ;;
    *) [[ $worst == 0 || $worst == 1 ]] && worst=$status ;;
  esac
done
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "slurm-merge: shards not complete in $outdir: ${missing[*]} (of $count)" >&2
  exit 2
fi
if [[ $worst != 0 && $worst != 1 ]]; then
  echo "slurm-merge: a shard exited with status $worst (see its log); nothing merged" >&2
  exit "$worst"
fi
"$(dirname "$0")/merge-shards.sh" "${files[@]}" >"$out.partial"
mv -f "$out.partial" "$out"
exit "$worst"
