#!/usr/bin/env bash
# Merges the CSV outputs of `ascent sweep --shard K/N`, given in shard order, into the output of
# the unsharded sweep: the first file's header, then every file's rows (each shard repeats the
# header, which is dropped). Prints to stdout; exit 2 if a file is missing or is not a sweep's CSV.
#   scripts/sweep/merge-shards.sh SHARD1.csv SHARD2.csv ... > sweep.csv
set -euo pipefail

[[ $# -ge 1 ]] || { echo "usage: $0 SHARD1.csv SHARD2.csv ... > merged.csv" >&2; exit 2; }
header=
for file in "$@"; do
  [[ -f $file ]] || { echo "merge-shards: no file $file" >&2; exit 2; }
  IFS= read -r first <"$file" || true
  [[ $first == case,* ]] || { echo "merge-shards: $file does not start with a sweep's header" >&2; exit 2; }
  if [[ -z $header ]]; then
    header=$first
  elif [[ $first != "$header" ]]; then
    echo "merge-shards: $file has another header than $1 (not the same sweep)" >&2
    exit 2
  fi
done
head -n 1 "$1"
for file in "$@"; do tail -n +2 "$file"; done
