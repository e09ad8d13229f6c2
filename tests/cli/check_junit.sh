#!/usr/bin/env bash
# `ascent check --junit FILE.xml --jobs N` (issue 24, item 5): JUnit XML that an XML parser
# (Python's xml.etree) reads, one testcase per mission file in the order checked; every missed
# value in a failure's text, not only the worst; INVALID as <error>, SKIP as <skipped>; and the
# same bytes, XML and stdout, for --jobs 1 and --jobs 2. Reference: the shipped missions (every
# one passes, README "The regression suite") and copies of Problem 1 with two expected values
# moved far outside their tolerances (final speed 9.424 instead of 8.424 km/s, burn1's altitude
# 52.61 instead of 42.61 km).
source "$(dirname "$0")/lib.sh"

cd "$SOURCE_DIR" || exit 1
for jobs in 1 2; do
  run "missions_$jobs" "$ASCENT" check missions --junit "$SCRATCH/missions-$jobs.xml" --jobs "$jobs"
  expect_status "missions_$jobs" 0
done
cmp -s "$SCRATCH/missions-1.xml" "$SCRATCH/missions-2.xml" || fail "--jobs 1 and 2 wrote different XML"
cmp -s "$SCRATCH/missions_1.out" "$SCRATCH/missions_2.out" || fail "--jobs 1 and 2 printed different lines"
mapfile -t missions < <(find missions -name '*.yaml' | LC_ALL=C sort)
"$PYTHON" - "$SCRATCH/missions-1.xml" "${missions[@]}" <<'PY' || fail "the XML of check missions: $(head -c 600 "$SCRATCH/missions-1.xml")"
import sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.tag == "testsuites", root.tag
suites = root.findall("testsuite")
assert len(suites) == 1, suites
cases = suites[0].findall("testcase")
names = [c.get("name") for c in cases]
assert names == sys.argv[2:], (names, sys.argv[2:])
assert suites[0].get("tests") == str(len(cases)) and suites[0].get("failures") == "0", suites[0].attrib
assert all(c.find("failure") is None and c.find("error") is None for c in cases)
assert cases[0].get("classname") == "missions/benchmarks", cases[0].attrib
print(f"{len(cases)} testcases, one per mission", file=sys.stderr)
PY
[[ ${#missions[@]} -ge 20 ]] || fail "found only ${#missions[@]} missions"
[[ ! -e "$SCRATCH/missions-1.xml.partial" ]] || fail "--junit left a .partial file"

# A suite: a mission that misses two values, an invalid one, one without expect, one that passes.
mkdir -p "$SCRATCH/suite" && cd "$SCRATCH/suite" || exit 1
sed -e 's/speed: {value: 8.424 km\/s/speed: {value: 9.424 km\/s/' \
    -e 's/altitude: {value: 42.61 km/altitude: {value: 52.61 km/' "$PROBLEM1" >b-two-misses.yaml
[[ $(grep -c '9.424 km/s\|52.61 km' b-two-misses.yaml) == 2 ]] || fail "could not make b-two-misses.yaml"
cp "$PROBLEM1" a-good.yaml
sed 's/^    intervals: 40$/    intervals: forty/' "$PROBLEM1" >c-invalid.yaml
sed '/^expect:/,$d' "$PROBLEM1" >d-no-expect.yaml
for jobs in 1 2; do
  run "suite_$jobs" "$ASCENT" check . --junit "report-$jobs.xml" --jobs "$jobs"
  expect_status "suite_$jobs" 2
done
cmp -s report-1.xml report-2.xml || fail "the suite's XML differs between --jobs 1 and 2"
cmp -s "$SCRATCH/suite_1.out" "$SCRATCH/suite_2.out" || fail "the suite's lines differ between --jobs 1 and 2"
"$PYTHON" - report-1.xml "$SCRATCH/suite_1.out" <<'PY' || fail "the suite's XML: $(cat report-1.xml)"
import sys
import xml.etree.ElementTree as ET
suite = ET.parse(sys.argv[1]).getroot().find("testsuite")
assert (suite.get("tests"), suite.get("failures"), suite.get("errors"), suite.get("skipped")) == ("4", "1", "1", "1"), suite.attrib
cases = {c.get("name"): c for c in suite.findall("testcase")}
assert list(cases) == ["./a-good.yaml", "./b-two-misses.yaml", "./c-invalid.yaml", "./d-no-expect.yaml"], list(cases)
failure = cases["./b-two-misses.yaml"].find("failure")
lines = failure.text.strip().split("\n")
assert len(lines) == 2, lines
# In the order check compares them (targets, final, then the stages).
assert lines[0].startswith("final.speed: got 8.42"), lines
assert lines[1].startswith("stages.burn1.altitude: got 42.6"), lines
# The message is the check line's: the worst miss, 10 km off in 0.0093 km (1075 tolerances)
# beating 1 km/s in 0.0014 km/s (714).
stdout = open(sys.argv[2]).read()
assert f"FAIL ./b-two-misses.yaml: {failure.get('message')}\n" in stdout, (failure.get("message"), stdout)
assert failure.get("message") == lines[1], failure.get("message")
error = cases["./c-invalid.yaml"].find("error")
assert "c-invalid.yaml:" in error.get("message") and "intervals" in error.get("message"), error.attrib
assert cases["./d-no-expect.yaml"].find("skipped").get("message") == "no expect block"
assert cases["./a-good.yaml"].find("failure") is None
PY

# An unwritable report is exit 2 before any mission is solved.
run unwritable "$ASCENT" check "$PROBLEM1" --junit no-such-folder/report.xml
expect_status unwritable 2
expect_out_empty unwritable
expect_err_contains unwritable "cannot write no-such-folder/report.xml"

finish
