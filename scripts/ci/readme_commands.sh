#!/usr/bin/env bash
# Prints the README's two fresh-machine commands, one a line: the first code block's non-blank
# lines. CI runs the second (the test command) as written there, so the README cannot name a test
# command that CI does not run.
#   readme_commands.sh [README]        both lines
#   readme_commands.sh [README] test   the second only
set -euo pipefail
readme=${1:-README.md}
which=${2:-all}
commands=$(awk '/^```/ { if (open) exit; open = 1; next } open && NF' "$readme")
case "$which" in
  all) printf '%s\n' "$commands" ;;
  test) printf '%s\n' "$commands" | sed -n 2p ;;
  *) echo "readme_commands.sh: unknown selection '$which' (all or test)" >&2; exit 2 ;;
esac
