#!/usr/bin/env bash
# Fails when a ctest log reports a skipped test that tests/expected-skips.txt does not name.
# ctest counts a skip as passed, so without this a test that silently stopped running (a missing
# package, a locale, a tool) would keep CI green.
#   check_skips.sh CTEST_LOG [EXPECTED_SKIPS]
set -euo pipefail
log=$1
expected=${2:-$(dirname "$0")/../../tests/expected-skips.txt}
# ctest lists them under "The following tests did not run:" as "  12 - name (Skipped)".
skipped=$(sed -n 's/^[[:space:]]*[0-9]\{1,\} - \(.*\) (Skipped)$/\1/p' "$log" | sort -u)
allowed=$(grep -v '^[[:space:]]*\(#\|$\)' "$expected" 2>/dev/null | sort -u || true)
unexpected=$(comm -23 <(printf '%s\n' "$skipped" | sed '/^$/d') <(printf '%s\n' "$allowed" | sed '/^$/d'))
if [ -n "$unexpected" ]; then
  echo "ci: these tests were skipped, and tests/expected-skips.txt does not expect it:" >&2
  printf '  %s\n' $unexpected >&2
  exit 1
fi
count=$(printf '%s\n' "$skipped" | sed '/^$/d' | wc -l)
echo "ci: $count skipped test(s), all expected"
