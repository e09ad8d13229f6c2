#!/usr/bin/env bash
# Lints every shell script under scripts/ and tests/ with shellcheck (Debian: shellcheck), at
# severity warning: errors and warnings fail, style notes do not. A script is a file named *.sh
# or *.sbatch, or any file whose first line is a sh/bash shebang; files without a shebang are
# libraries that scripts source (tests/cli/lib.sh): linted as bash, and also through every script
# that sources them (-x), where their variables are used, so "assigned but unused" (SC2034) is not
# reported for them alone.
#   tests/sweep/shellcheck.sh SOURCE_DIR
set -u -o pipefail

source_dir=${1:?usage: $0 SOURCE_DIR}
command -v shellcheck >/dev/null || { echo "FAIL: shellcheck is not installed (scripts/setup.sh installs it)" >&2; exit 1; }
cd "$source_dir" || exit 1

scripts=()
while IFS= read -r -d '' file; do
  case $file in
    *.sh | *.sbatch) scripts+=("$file") ;;
    *) head -n 1 "$file" | grep -qE '^#!.*\b(ba)?sh\b' && scripts+=("$file") ;;
  esac
done < <(find scripts tests -type f -not -path '*/__pycache__/*' -print0 | sort -z)

failures=0
for file in "${scripts[@]}"; do
  options=(-x -P SCRIPTDIR -S warning)
  head -n 1 "$file" | grep -q '^#!' || options+=(-s bash -e SC2034)
  if ! shellcheck "${options[@]}" "$file"; then
    echo "FAIL: $file" >&2
    failures=$((failures + 1))
  fi
done
echo "${#scripts[@]} scripts linted, $failures with findings"
((failures == 0))
