#!/usr/bin/env bash
# yaml-cpp 0.7's traps, end to end: each is exit 2 from `ascent solve`, with the one error line the
# loader gives (compared whole), nothing written, no hang. Reference: interface.md ("Mission
# files": YAML 1.2, one mission per file; "Exit status": 2 invalid input; on exit 2 nothing is
# written) and the messages of tests/fixtures/bad/README.md, read from its table so that they live
# in one place (the unit tests there and in tests/unit/loader/yaml_traps_test.cpp hold the loader
# to them; this holds the program). Each run is bounded by `timeout 120`: an alias bomb or a
# self-reference that were expanded would not finish (the loader takes milliseconds).
source "$(dirname "$0")/lib.sh"

FIXTURES="$SOURCE_DIR/tests/fixtures/bad"
mkdir "$SCRATCH/runs"

# trap NAME FILE MESSAGE: `ascent solve FILE` exits 2 with stderr exactly "ascent: MESSAGE" and
# leaves the output folder's parent empty.
trap_case() {
  local name=$1 file=$2 message=$3
  run "$name" timeout 120 "$ASCENT" solve "$file" --out "$SCRATCH/runs/$name"
  expect_status "$name" 2
  expect_out_empty "$name"
  expect_err_is_one_error_line "$name"
  [[ $(err "$name") == "ascent: $message" ]] ||
    fail "$name: stderr '$(head -c 400 "$SCRATCH/$name.err")', expected 'ascent: $message'"
  expect_entries "$SCRATCH/runs" ""
}

# The message of a fixture, as its README row gives it (after the file's name).
fixture_message() {  # FIXTURE
  local row
  row=$(grep -F "| \`$1\` |" "$FIXTURES/README.md") || { fail "no README row for $1"; return; }
  sed -E 's/.*\| `([^`]*)` \|$/\1/' <<<"$row"
}

fixture_trap() {  # NAME FIXTURE
  local file="$FIXTURES/$2"
  trap_case "$1" "$file" "$file$(fixture_message "$2")"
}

# Nesting deep enough for yaml-cpp's DeepRecursion, whose own message is only "bad file".
fixture_trap deep_nesting deep-nesting.yaml
# Aliases that would expand to 9^6 strings; and a list that contains itself (a recursive walk
# would overflow the stack).
fixture_trap alias_bomb alias-bomb.yaml
fixture_trap self_anchor self-anchor.yaml
# yaml-cpp keeps both values of a key given twice.
fixture_trap duplicate_key duplicate-key.yaml
fixture_trap two_documents two-documents.yaml
fixture_trap empty_file empty.yaml
printf '' >"$SCRATCH/zero-bytes.yaml"
trap_case zero_bytes "$SCRATCH/zero-bytes.yaml" "$SCRATCH/zero-bytes.yaml: found an empty file (no YAML document), expected a mission: a mapping with keys name, description, flight, environment, integrator, launch, vehicle, stages, targets, launch_site, capability, optimize, guidance, expect"
# Sizes past the contract's limits, rejected before anything is allocated.
fixture_trap intervals_too_many intervals-too-many.yaml
fixture_trap max_iterations_too_many max-iterations-too-many.yaml
fixture_trap nan nan.yaml
sed 's/^    diameter: 3 m$/    diameter: -.inf/' "$SOURCE_DIR/tests/fixtures/good/minimal.yaml" >"$SCRATCH/inf.yaml"
inf_line=$(grep -n -- '-.inf' "$SCRATCH/inf.yaml" | head -1 | cut -d: -f1)
trap_case infinity "$SCRATCH/inf.yaml" "$SCRATCH/inf.yaml:$inf_line:15: burn1.diameter: found -.inf (not a finite number), expected a length: a number in m or \"<number> <unit>\" with unit m, km, ft, nmi"
# YAML 1.1 surprises: yes is a string in YAML 1.2.
fixture_trap yes_for_a_number yes-for-a-number.yaml
fixture_trap huge_number huge-number.yaml
fixture_trap huge_quantity huge-quantity.yaml
fixture_trap long_unit long-unit.yaml
fixture_trap invalid_utf8 invalid-utf8.yaml
fixture_trap control_character control-character.yaml
fixture_trap merge_key merge-key.yaml
# A comma where a document starts: yaml-cpp 0.7's LoadAll would loop forever, eating memory (the
# fuzzer's finding tests/fuzz/corpus/stray-comma-hangs-yaml-cpp-loadall).
printf ',\n' >"$SCRATCH/comma.yaml"
trap_case stray_comma "$SCRATCH/comma.yaml" "$SCRATCH/comma.yaml:1:1: found invalid YAML (a ',' outside a flow list or mapping), expected a YAML 1.2 document"
# Not a mission file at all.
trap_case directory "$SOURCE_DIR/tests/fixtures" "$SOURCE_DIR/tests/fixtures: found a directory, expected a mission file (YAML)"
trap_case missing_file "$SCRATCH/no-such.yaml" "$SCRATCH/no-such.yaml: found no such file, expected a mission file (YAML)"

# YAML 1.1's octal 010 is ten here (YAML 1.2 core schema), never eight: not an error, so the run
# succeeds and the resolved mission says 10.
run octal "$ASCENT" solve "$PROBLEM1" --out "$SCRATCH/octal" --set burn1.intervals=010 --format json
expect_status octal 0
[[ $(json_field "$SCRATCH/octal/summary.json" 'd["mission_resolved"]["stages"][0]["intervals"]') == 10 ]] ||
  fail "010 was not read as ten: $(json_field "$SCRATCH/octal/summary.json" 'd["mission_resolved"]["stages"][0]')"

finish
