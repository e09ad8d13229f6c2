#!/usr/bin/env bash
# Usage, help, version and parse errors. Reference: interface.md ("Commands", exit status 2 for
# usage errors) and the brief (errors on stderr as "ascent: <message>", --help exit 0); the
# version is the CMake project version passed in by tests/cli/cli.cmake.
source "$(dirname "$0")/lib.sh"

run help "$ASCENT" --help
expect_status help 0
for command in solve check validate schema; do expect_out_contains help "$command"; done

for command in solve check validate schema; do
  run "help_$command" "$ASCENT" "$command" --help
  expect_status "help_$command" 0
  expect_out_contains "help_$command" "ascent $command"
done
expect_out_contains help_solve "--set"
expect_out_contains help_solve "--format"

run version "$ASCENT" --version
expect_status version 0
[[ $(out version) == "ascent $VERSION" ]] || fail "--version printed '$(out version)', expected 'ascent $VERSION'"

run unknown_option "$ASCENT" --frobnicate
expect_status unknown_option 2
expect_out_empty unknown_option
expect_err_is_one_error_line unknown_option
expect_err_contains unknown_option "--frobnicate"

run unknown_command "$ASCENT" frobnicate
expect_status unknown_command 2
expect_err_contains unknown_command "unknown command 'frobnicate'"

run no_command "$ASCENT"
expect_status no_command 2
expect_err_is_one_error_line no_command
# Bare `ascent` names every command `ascent --help` lists (issue 24, item 6: it named 6 of 9).
mapfile -t listed < <(sed -n '/^Subcommands:/,/^$/s/^  \([a-z][a-z-]*\) .*/\1/p' "$SCRATCH/help.out")
((${#listed[@]} >= 11)) || fail "--help lists only ${#listed[@]} commands: ${listed[*]}"
expect_err_contains no_command "no command given: one of $(IFS=,; echo "${listed[*]}" | sed 's/,/, /g') (see 'ascent --help')"

# --help ends with examples and the exit statuses; every example runs (exit 0), in order, from a
# folder holding missions/, as a newcomer would type them.
expect_out_contains help "Examples:"
for status in "0    success" "1    the mission ran but failed" "2    invalid input" "130  interrupted"; do
  expect_out_contains help "$status"
done
mkdir "$SCRATCH/examples" && ln -s "$SOURCE_DIR/missions" "$SCRATCH/examples/missions"
mapfile -t examples < <(sed -n '/^Examples:/,/^$/s/^  ascent \(.*\)/\1/p' "$SCRATCH/help.out" | grep -v '^COMMAND --help$')
((${#examples[@]} >= 6)) || fail "--help has only ${#examples[@]} examples"
for example in "${examples[@]}"; do
  (cd "$SCRATCH/examples" && eval "\"\$ASCENT\" $example" >/dev/null 2>"$SCRATCH/example.err") ||
    fail "the --help example 'ascent $example' failed: $(head -c 400 "$SCRATCH/example.err")"
done

run solve_unknown_option "$ASCENT" solve "$PROBLEM1" --frobnicate
expect_status solve_unknown_option 2
expect_err_is_one_error_line solve_unknown_option
expect_err_contains solve_unknown_option "ascent solve --help"

run solve_no_mission "$ASCENT" solve
expect_status solve_no_mission 2
expect_err_is_one_error_line solve_no_mission

run bad_format "$ASCENT" solve "$PROBLEM1" --format xml --out "$SCRATCH/never"
expect_status bad_format 2
expect_err_contains bad_format "xml"
[[ ! -e $SCRATCH/never ]] || fail "a usage error wrote $SCRATCH/never"

run set_without_value "$ASCENT" solve "$PROBLEM1" --set
expect_status set_without_value 2

run unreadable "$ASCENT" solve "$SCRATCH/no-such-mission.yaml" --out "$SCRATCH/never"
expect_status unreadable 2
expect_err_is_one_error_line unreadable
expect_err_contains unreadable "no-such-mission.yaml"
[[ ! -e $SCRATCH/never ]] || fail "an unreadable mission wrote $SCRATCH/never"

# schema: the document the loader generates, printed as valid JSON (its content is tested by
# tests/cli/schema.cmake).
run schema "$ASCENT" schema
expect_status schema 0
"$PYTHON" -c 'import json,sys; json.load(sys.stdin)' <"$SCRATCH/schema.out" || fail "ascent schema is not valid JSON"

finish
