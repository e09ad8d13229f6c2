#!/usr/bin/env bash
# Runs one `ascent sweep` as N shards with GNU parallel, on this machine or over ssh hosts, and
# merges the shards into one CSV equal byte for byte to the unsharded sweep (the first header
# kept, the shards in order).
#
#   scripts/sweep/parallel-shards.sh [-n SHARDS] [-S SSHLOGIN]... [-b FILE]... [-a ASCENT] \
#       -o OUT.csv -- MISSION.yaml --vary PATH=SPEC... [other sweep options]
#
#   -n SHARDS    how many shards (default 8); more shards than hosts balance uneven hosts
#   -S SSHLOGIN  a host as GNU parallel's --sshlogin takes it (user@host, 4/host for four shards
#                at once, ":" for this machine); repeatable; default: this machine
#   -b FILE      a file the hosts need besides the mission (a table atmosphere's CSV);
#                copied once per host with --basefile, like the mission; repeatable
#   -a ASCENT    the ascent binary on the hosts (default: ascent, from PATH)
#   -o OUT.csv   the merged output, written as OUT.csv.partial and renamed when complete
#
# Each host runs one shard at a time (GNU parallel's --jobs 1) and each shard uses every CPU of
# its host (ascent's default --jobs); add --jobs N after the mission to change that. The mission
# and -b files travel to the hosts under the same path (GNU parallel's --basefile), so give
# absolute paths or paths relative to your home directory when using ssh hosts.
# Exit status: 0 every case ok, 1 some case failed (its row says why), 2 bad usage or a shard
# rejected its input, otherwise the first failing shard's status; the output is only written
# when every shard completed.
set -euo pipefail

usage() {
  sed -n '2,/^set -euo/{/^#/s/^# \{0,1\}//p}' "$0" >&2
  exit 2
}

shards=8
logins=()
remote=0
basefiles=()
ascent=ascent
out=
while getopts "n:S:b:a:o:h" option; do
  case $option in
    n) shards=$OPTARG ;;
    S)
      logins+=(--sshlogin "$OPTARG")
      [[ ${OPTARG#*/} == : ]] || remote=1
      ;;
    b) basefiles+=(--basefile "$OPTARG") ;;
    a) ascent=$OPTARG ;;
    o) out=$OPTARG ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[[ ${1:-} == -- ]] && shift
[[ -n $out && $# -ge 1 ]] || usage
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "parallel-shards: -n takes a positive integer, not '$shards'" >&2; exit 2; }
command -v parallel >/dev/null || { echo "parallel-shards: GNU parallel is not installed (Debian: parallel)" >&2; exit 2; }
mission=$1
shift
[[ ${#logins[@]} -gt 0 ]] || logins=(--sshlogin :)
# Files to copy to the hosts: only when there are hosts other than this one.
transfers=()
[[ $remote == 1 ]] && transfers=(--basefile "$mission" "${basefiles[@]}")

mapfile -t numbers < <(seq 1 "$shards")
work=$(mktemp -d "${TMPDIR:-/tmp}/ascent-shards.XXXXXX")
trap 'rm -rf "$work"' EXIT

# -q quotes every word for the remote shell, so SPECs such as "normal(120 s, 1 s)" arrive intact;
# --results keeps each shard's stdout and stderr in local files, whichever host ran it.
status=0
parallel --will-cite -q --jobs 1 "${logins[@]}" "${transfers[@]}" \
  --results "$work/shard-{}" --joblog "$work/joblog" \
  "$ascent" sweep "$mission" "$@" --shard "{}/$shards" ::: "${numbers[@]}" || status=$?

# Each shard's messages, in shard order, named.
for k in "${numbers[@]}"; do
  if [[ -s $work/shard-$k.err ]]; then
    sed "s/^/shard $k\/$shards: /" "$work/shard-$k.err" >&2
  fi
done

# The shards' own exit statuses, from the job log (column 7, Exitval), in shard order.
worst=0
while IFS=$'\t' read -r seq _ _ _ _ _ exitval _; do
  [[ $seq == Seq ]] && continue
  case $exitval in
    0) ;;
    1) [[ $worst == 0 ]] && worst=1 ;;
    *) [[ $worst == 0 || $worst == 1 ]] && worst=$exitval ;;
  esac
done <"$work/joblog"
if [[ $worst != 0 && $worst != 1 ]]; then
  echo "parallel-shards: a shard exited with status $worst; nothing merged" >&2
  exit "$worst"
fi
if [[ $status -ne 0 && $worst == 0 ]]; then
  echo "parallel-shards: GNU parallel failed (status $status); nothing merged" >&2
  exit 2
fi

# The merge: the first shard's header, then every shard's rows in shard order.
files=()
for k in "${numbers[@]}"; do files+=("$work/shard-$k"); done
"$(dirname "$0")/merge-shards.sh" "${files[@]}" >"$out.partial"
mv -f "$out.partial" "$out"
exit "$worst"
