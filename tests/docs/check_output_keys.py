#!/usr/bin/python3
"""Every key and column ascent writes is documented: check_output_keys.py --root SOURCE_DIR --ascent ASCENT

Reference: the README's Outputs section, which promises to describe every key of summary.json,
every column of trajectory.csv and injection-table.csv (issue 11, item 12: 24 keys had drifted out
of it) and every file of the output folder (mission-resolved.yaml, issue 12, item 2). The outputs are not listed here by hand: the script solves every shipped mission and the
runs in EXTRA_RUNS, which exist to make the writer emit the records a shipped mission does not (a
failure, warnings, a capability against a speed floor), walks every key of every summary.json at
every depth (every item of every list, not only the first), and fails on each one the Outputs
section does not name in backticks. Each extra run names a key it must produce, so a run that
stops exercising its record fails instead of passing vacuously. A yes/no check: no tolerances.

To document a new key, add it to the README's Outputs section; if no run below emits it yet, add a
run to EXTRA_RUNS that does, with that key as its `must_have`.
Exits 1 on any failure, listing them all.
"""

import glob
import json
import os
import re
import subprocess
import sys
import tempfile

from docs_arguments import root_and_ascent

# (why the run is here, mission, extra arguments to `ascent solve`, what it must produce: a
# summary.json key path, or the name of an output file)
EXTRA_RUNS = [
    ("a failed flight: reason, stage and time of the failure, and the ground impact's point",
     "missions/rally6/problem-1-dopri5.yaml",
     ["--set", "burn2.vacuum_thrust=110000 lbf", "--set", "coast2.duration=5000 s"], "impact.range_km"),
    ("a 3-D flight that hits the ground: its impact point on the turning Earth",
     "missions/rotating-earth/cape-canaveral-due-east.yaml",
     ["--set", "integrator.method=dopri5", "--set", "burn2.vacuum_thrust=60000 lbf",
      "--set", "coast2.duration=5000 s"],
     "impact.latitude_deg"),
    ("angle-of-attack warnings",
     "tests/fixtures/good/angle-of-attack-warning.yaml", [], "warnings[].start_time_s"),
    ("a capability against a speed floor (the keys ending _km_s)",
     "missions/vehicle/table6-payload-capability.yaml",
     ["--set", "capability={maximize: vehicle.payload, bracket: [5000 lb, 20000 lb], "
               "min_inertial_speed: 7.79 km/s, tolerance: 1 kg}"],
     "capability.trials[].margin_km_s"),
    ("several launch azimuths: injection-table.csv",
     "missions/rally6/fig7-two-goals.yaml", ["--set", "launch_site.azimuth=[80 deg, 90 deg]"],
     "injection-table.csv"),
]

OUTPUTS_HEADING = "## Outputs"
BACKTICKED = re.compile(r"`([^`]+)`")


def outputs_section(text):
    """The README's Outputs section: from its heading to the next second-level heading."""
    start = text.find("\n" + OUTPUTS_HEADING + "\n")
    if start < 0:
        return None
    end = text.find("\n## ", start + 1)
    return text[start:end if end >= 0 else len(text)]


def documented_names(section):
    """Every name the section writes in backticks, with a trailing [] dropped."""
    names = set()
    for quoted in BACKTICKED.findall(section):
        names.add(quoted[:-2] if quoted.endswith("[]") else quoted)
    return names


def key_paths(value, prefix=""):
    """(path, key) of every key below value, every list item walked; mission_resolved is the
    mission's own keys (the Mission format section documents them), so it is not entered."""
    if isinstance(value, list):
        for item in value:
            yield from key_paths(item, prefix + "[]")
    elif isinstance(value, dict):
        for key, child in value.items():
            path = f"{prefix}.{key}" if prefix else key
            yield path, key
            if path != "mission_resolved":
                yield from key_paths(child, path)


def csv_header(path):
    with open(path, encoding="utf-8") as f:
        return f.readline().strip().split(",")


def solve(ascent, source, mission, extra, out):
    command = [ascent, "solve", mission, "--out", out] + extra
    return subprocess.run(command, cwd=source, capture_output=True, text=True, timeout=600)


def main():
    root, ascent = root_and_ascent(__doc__)
    if ascent is None:
        return 1
    with open(os.path.join(root, "README.md"), encoding="utf-8") as f:
        section = outputs_section(f.read())
    if section is None:
        print(f"FAIL the README has no '{OUTPUTS_HEADING}' section")
        return 1
    names = documented_names(section)

    shipped = sorted(os.path.relpath(p, root)
                     for p in glob.glob(os.path.join(root, "missions", "**", "*.yaml"), recursive=True))
    runs = [("a shipped mission", m, [], None) for m in shipped] + EXTRA_RUNS
    failures = []
    emitted = {}  # name -> the first place it was seen, for the message
    with tempfile.TemporaryDirectory(prefix="ascent-keys-") as work:
        for k, (why, mission, extra, must_have) in enumerate(runs):
            out = os.path.join(work, f"run-{k}")
            done = solve(ascent, root, mission, extra, out)
            shown = " ".join([mission] + extra)
            # 1 is a failed flight or solve, which still writes its summary; 2 would write nothing.
            if done.returncode not in (0, 1):
                failures.append(f"{shown} ({why}): solve exited {done.returncode}: {done.stderr.strip()[-400:]}")
                continue
            with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
                paths = list(key_paths(json.load(f)))
            for path, key in paths:
                emitted.setdefault(key, f"summary.json {path}, from {shown}")
            for name in sorted(os.listdir(out)):  # every file of the folder, mission-resolved.yaml too
                emitted.setdefault(name, f"a file of the output folder, from {shown}")
            for name in ("trajectory.csv", "injection-table.csv"):
                if os.path.exists(os.path.join(out, name)):
                    for column in csv_header(os.path.join(out, name)):
                        emitted.setdefault(column, f"{name} column, from {shown}")
            produced = {path for path, _ in paths} | set(os.listdir(out))
            if must_have and must_have not in produced:
                failures.append(f"{shown} ({why}): it no longer produces {must_have}")

    missing = [f"`{name}` ({where})" for name, where in emitted.items() if name not in names]
    for line in missing:
        failures.append(f"the README's Outputs section does not name {line}")
    for line in failures:
        print(f"FAIL {line}")
    if failures:
        print(f"{len(failures)} output-key check(s) failed")
        return 1
    print(f"ok   {len(emitted)} keys and columns from {len(runs)} runs, each named in the Outputs section")
    return 0


if __name__ == "__main__":
    sys.exit(main())
