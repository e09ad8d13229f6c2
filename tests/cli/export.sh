#!/usr/bin/env bash
# `ascent export RUN_FOLDER --format kml|czml [--epoch T] [--out FILE]` (interface.md, "Trajectory
# export"; issue 24, item 3). Reference: the run's own trajectory.csv. A 3-D run (Problem 1's
# vehicle from Cape Canaveral due east, missions/rotating-earth/) is exported both ways, and each
# output is parsed (KML with xml.etree, CZML with json) and compared point by point with the CSV:
# every row a point in order, longitude and latitude the same doubles as written, the height
# altitude_km · 1000 (the same double as Python's float(altitude_km) * 1000), one LineString per
# stage of consecutive rows with altitudeMode absolute, a placemark at each stage's end. Then the
# epoch, --out written whole, and exit 2 for a planar run, a failed run and a bad epoch.
source "$(dirname "$0")/lib.sh"

cd "$SCRATCH" || exit 1
run solve "$ASCENT" solve "$SOURCE_DIR/missions/rotating-earth/cape-canaveral-due-east.yaml" --out run
expect_status solve 0

run kml "$ASCENT" export run --format kml
expect_status kml 0
"$PYTHON" - run/trajectory.csv "$SCRATCH/kml.out" <<'PY' || fail "the KML does not match trajectory.csv"
import csv, sys
import xml.etree.ElementTree as ET
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
ns = {"k": "http://www.opengis.net/kml/2.2"}
root = ET.parse(sys.argv[2]).getroot()
assert root.tag == "{http://www.opengis.net/kml/2.2}kml", root.tag
doc = root.find("k:Document", ns)
assert doc.find("k:name", ns).text == "run"
stages = []  # runs of consecutive rows of one stage
for r in rows:
    if not stages or stages[-1][0] != r["stage"]:
        stages.append((r["stage"], []))
    stages[-1][1].append(r)
placemarks = doc.findall("k:Placemark", ns)
lines = [p for p in placemarks if p.find("k:LineString", ns) is not None]
points = [p for p in placemarks if p.find("k:Point", ns) is not None]
assert [p.find("k:name", ns).text for p in lines] == [s for s, _ in stages], "one LineString per stage"
def point(r):
    return (float(r["longitude_deg"]), float(r["latitude_deg"]), float(r["altitude_km"]) * 1000.0)
def parsed(text):
    return [tuple(float(v) for v in t.split(",")) for t in text.split()]
total = 0
for p, (stage, stage_rows) in zip(lines, stages):
    ls = p.find("k:LineString", ns)
    assert ls.find("k:altitudeMode", ns).text == "absolute"
    got = parsed(ls.find("k:coordinates", ns).text)
    assert got == [point(r) for r in stage_rows], f"{stage}: the points differ"
    total += len(got)
assert total == len(rows), (total, len(rows))
for p, (stage, stage_rows) in zip(points, stages):
    assert p.find("k:name", ns).text == f"{stage} end, t = {float(stage_rows[-1]['time_s']):g} s", p.find("k:name", ns).text
    pt = p.find("k:Point", ns)
    assert pt.find("k:altitudeMode", ns).text == "absolute"
    assert parsed(pt.find("k:coordinates", ns).text) == [point(stage_rows[-1])]
assert len(points) == len(stages)
print(f"KML: {len(rows)} points in {len(stages)} LineStrings, {len(points)} stage ends", file=sys.stderr)
PY

run czml "$ASCENT" export run --format czml --epoch 2026-12-31T23:59:00Z
expect_status czml 0
"$PYTHON" - run/trajectory.csv "$SCRATCH/czml.out" <<'PY' || fail "the CZML does not match trajectory.csv"
import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
packets = json.load(open(sys.argv[2]))
assert packets[0]["id"] == "document" and packets[0]["version"] == "1.0", packets[0]
assert len(packets) == 2
entity = packets[1]
position = entity["position"]
assert position["epoch"] == "2026-12-31T23:59:00Z"
assert position["referenceFrame"] == "FIXED"
assert "path" in entity
values = position["cartographicDegrees"]
assert len(values) == 4 * len(rows), (len(values), len(rows))
want = []
for r in rows:
    want += [float(r["time_s"]), float(r["longitude_deg"]), float(r["latitude_deg"]), float(r["altitude_km"]) * 1000.0]
assert values == want, "the points differ"
# The flight ends at 290 s: one minute before the new year plus 4 min 50 s.
end = math.ceil(float(rows[-1]["time_s"]))
assert end == 290, end
assert packets[0]["clock"]["interval"] == "2026-12-31T23:59:00Z/2027-01-01T00:03:50Z", packets[0]["clock"]
assert entity["availability"] == packets[0]["clock"]["interval"]
print(f"CZML: {len(rows)} samples", file=sys.stderr)
PY

# --out: the same bytes as stdout, written whole (no .partial left), replacing an old file.
echo "an old export" >track.kml
run kml_out "$ASCENT" export run --format kml --out track.kml
expect_status kml_out 0
expect_out_empty kml_out
cmp -s track.kml "$SCRATCH/kml.out" || fail "--out track.kml differs from the KML on stdout"
[[ ! -e track.kml.partial ]] || fail "--out left track.kml.partial"
run czml_default "$ASCENT" export run/trajectory.csv --format czml
expect_status czml_default 0
[[ $(json_field "$SCRATCH/czml_default.out" 'd[1]["position"]["epoch"]') == 2027-01-01T00:00:00Z ]] ||
  fail "the default epoch is not 2027-01-01T00:00:00Z"
run out_missing_folder "$ASCENT" export run --format kml --out no-such-folder/track.kml
expect_status out_missing_folder 2
expect_err_is_one_error_line out_missing_folder

# Exit 2: a planar run (no ground track), a failed run, a bad epoch, no --format.
run planar_solve "$ASCENT" solve "$PROBLEM1" --out planar
expect_status planar_solve 0
run planar "$ASCENT" export planar --format kml
expect_status planar 2
expect_err_is_one_error_line planar
expect_err_contains planar "planar/trajectory.csv:1:1: found a planar run's trajectory"
expect_out_empty planar
mkdir failed && echo '{"status": "failed"}' >failed/summary.json
run failed "$ASCENT" export failed --format czml
expect_status failed 2
expect_err_contains failed "a failed run: see its summary.json"
run epoch "$ASCENT" export run --format czml --epoch 2027-02-29T00:00:00Z
expect_status epoch 2
expect_err_contains epoch '--epoch: found "2027-02-29T00:00:00Z" (no such date), expected a UTC time'
run no_format "$ASCENT" export run
expect_status no_format 2
[[ ! -e no-such-folder ]] || fail "a refused --out created its folder"

finish
