#!/usr/bin/env bash
# The README's images can be redrawn: scripts/docs/make_images.sh, run on the shipped missions with
# the built binary into a scratch folder, writes every image the README embeds from
# scripts/docs/images/, each a real PNG (tests/plots/check_images.py: signature, at least
# 200x200 pixels, over 5000 bytes) and under the 300 kB make_images.sh itself enforces. The
# committed copies are not compared byte for byte: matplotlib versions draw differently.
#
#   run_make_images.sh ASCENT_BINARY SOURCE_DIR WORK_DIR
#
# Exit 0 pass, 1 fail, 77 skip (Debian's python3-matplotlib is not installed).
set -euo pipefail
usage="usage: $0 ASCENT_BINARY SOURCE_DIR WORK_DIR"
ascent=${1:?$usage} src=${2:?$usage} work=${3:?$usage}
py=/usr/bin/python3
"$py" -c 'import matplotlib' 2>/dev/null || { echo "SKIP: $py has no matplotlib"; exit 77; }

rm -rf "$work"
bash "$src/scripts/docs/make_images.sh" "$ascent" "$work"

# Every image the README embeds from scripts/docs/images/ must be one make_images.sh draws.
embedded=$(grep -oE '\]\(scripts/docs/images/[^)]+\.png\)' "$src/README.md" |
  sed -E 's/^\]\(scripts\/docs\/images\/(.*)\)$/\1/' | sort -u)
if [ -z "$embedded" ]; then
  echo "FAIL: README.md embeds no image from scripts/docs/images/" >&2
  exit 1
fi
images=()
for name in $embedded; do
  images+=("$work/$name")
done
"$py" "$src/tests/plots/check_images.py" "${images[@]}"
echo "PASS: the README's images redrawn in $work"
