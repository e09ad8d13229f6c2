#!/usr/bin/env bash
# `cmake --install` gives a working ascent outside the source and build folders, as the sweep
# recipes need on every host (issue 11, item 14): the installed tree holds exactly the binary and
# the shipped missions with their schema, the installed binary runs from any folder, and
# `ascent study` finds its default missions in the installed share/ascent even after the prefix
# moves (issue 11, item 15). Reference: README "Installing". Exact checks: no tolerances.
# Arguments: ASCENT (its folder is the build tree to install), SOURCE_DIR, VERSION, CMAKE.
source "$(dirname "$0")/lib.sh"
CMAKE=${4:?usage: $0 ASCENT SOURCE_DIR VERSION CMAKE}
BUILD=$(dirname "$ASCENT")

run install "$CMAKE" --install "$BUILD" --prefix "$SCRATCH/prefix"
expect_status install 0
installed=$(cd "$SCRATCH/prefix" && find . -type f | sort | tr '\n' ' ')
shipped=$(cd "$SOURCE_DIR" && { echo ./bin/ascent; find missions schemas -type f | sed 's#^#./share/ascent/#'; } |
          sort | tr '\n' ' ')
[[ $installed == "$shipped" ]] || fail "installed files: $installed; expected exactly: $shipped"

# From a folder with nothing in it, with only the prefix's bin/ on PATH for ascent.
mkdir "$SCRATCH/elsewhere"
cd "$SCRATCH/elsewhere" || exit 1
export PATH="$SCRATCH/prefix/bin:$PATH"
[[ $(command -v ascent) == "$SCRATCH/prefix/bin/ascent" ]] || fail "ascent on PATH is $(command -v ascent)"

run version ascent --version
expect_status version 0
expect_out_contains version "$VERSION"

run solve ascent solve "$SCRATCH/prefix/share/ascent/missions/rally6/problem-1.yaml" --out p1
expect_status solve 0
[[ $(json_field p1/summary.json 'd["status"]') == ok ]] || fail "solve: summary status is not ok"

run check ascent check "$SCRATCH/prefix/share/ascent/missions/rally6/problem-1.yaml"
expect_status check 0
expect_out_contains check "1 passed, 0 failed"

# Regression: ascent study outside the source folder read missions/ relative to the working
# directory and failed. Installed, it finds Run 1 and Run 2 in share/ascent, and still does
# when the whole prefix has moved.
mv "$SCRATCH/prefix" "$SCRATCH/moved"
export PATH="$SCRATCH/moved/bin:$PATH"
run study "$SCRATCH/moved/bin/ascent" study --repeats 0
expect_status study 0
expect_out_contains study "### rally6-problem-1 (\`$SCRATCH/moved/share/ascent/missions/rally6/problem-1.yaml\`)"
expect_out_contains study "### rally6-problem-2 ("

# Without them anywhere: exit 2 naming where it looked, and what to do.
rm -r "$SCRATCH/moved/share"
run study_nowhere "$SCRATCH/moved/bin/ascent" study --repeats 0
expect_status study_nowhere 2
expect_out_empty study_nowhere
expect_err_is_one_error_line study_nowhere
expect_err_contains study_nowhere "ascent: study: found no missions/rally6/problem-1.yaml and missions/rally6/problem-2.yaml in the working directory $SCRATCH/elsewhere nor in the installed data folder $SCRATCH/moved/share/ascent, expected"

finish
