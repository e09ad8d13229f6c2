#!/usr/bin/env bash
# The sweep's output is byte-identical for any --jobs, and its shards concatenated (first header
# kept) equal the unsharded output byte for byte; --out writes the same bytes as stdout.
# Reference: interface.md ("Sweeps"). The sweep mixes a list, a distribution with samples and
# cases that fail (a 30 s burn1 cannot hold its 10 s + 25 s tilt window), so every kind of row
# is compared. Comparisons are exact (cmp).
# shellcheck source=../cli/lib.sh
source "$(dirname "$0")/../cli/lib.sh"
MERGE="$SOURCE_DIR/scripts/sweep/merge-shards.sh"

args=(sweep "$PROBLEM1" --vary "burn1.duration=30,119,120.5" --vary "burn1.tilt.start=normal(10 s, 0.5 s)"
  --samples 4 --seed 11)

run jobs1 "$ASCENT" "${args[@]}" --jobs 1
expect_status jobs1 1  # the 30 s cases fail
[[ $(wc -l <"$SCRATCH/jobs1.out") == 13 ]] || fail "expected a header and 12 rows: $(out jobs1)"
for jobs in 2 3; do
  run "jobs$jobs" "$ASCENT" "${args[@]}" --jobs "$jobs"
  expect_status "jobs$jobs" 1
  cmp -s "$SCRATCH/jobs1.out" "$SCRATCH/jobs$jobs.out" || fail "--jobs $jobs differs from --jobs 1"
done

# 13 shards for 12 cases: one shard is empty (a header only).
for shards in 1 2 5 13; do
  files=()
  for ((k = 1; k <= shards; k++)); do
    run "shard$k-$shards" "$ASCENT" "${args[@]}" --jobs 2 --shard "$k/$shards"
    files+=("$SCRATCH/shard$k-$shards.out")
  done
  "$MERGE" "${files[@]}" >"$SCRATCH/merged-$shards.csv" || fail "merging $shards shards failed"
  cmp -s "$SCRATCH/jobs1.out" "$SCRATCH/merged-$shards.csv" || fail "$shards shards do not merge to the unsharded output"
done
# Plain concatenation with the later headers dropped, as the contract says, gives the same.
{ cat "$SCRATCH/shard1-2.out"; tail -n +2 "$SCRATCH/shard2-2.out"; } | cmp -s - "$SCRATCH/jobs1.out" ||
  fail "shard 1/2 + shard 2/2 without its header is not the unsharded output"

run file "$ASCENT" "${args[@]}" --out "$SCRATCH/sweep.csv"
expect_status file 1
expect_out_empty file
cmp -s "$SCRATCH/jobs1.out" "$SCRATCH/sweep.csv" || fail "--out wrote other bytes than stdout"
[[ ! -e $SCRATCH/sweep.csv.partial ]] || fail "the .partial file was left behind"

finish
