#!/usr/bin/python3
"""The README does what it says: check_readme.py --root SOURCE_DIR --ascent ASCENT_BINARY

Reference: the README itself and the team's contract for it (issue #7): its first screen gives
exactly the two commands a fresh Debian 12 machine needs; a newcomer following only the README
can solve, plot and write a new mission. Checked, each a yes/no question (no tolerances):

- the first code block is exactly the two setup commands;
- every `<!-- section:NAME -->` has one matching `<!-- /section:NAME -->`, the team's sections
  (sweeps, failures, injection, accuracy, performance) and the generated ones exist, and an
  empty section has no heading of its own above it (it would render as an empty heading);
- every relative link and image resolves to a file, every `#anchor` to a heading or an
  `<a name>`; every embedded image is a PNG under 300 kB (GitHub shows them inline);
- the example mission (the ```yaml block after `<!-- example-mission: FILE -->`) is valid, solves
  with exit 0, and with the `expect` block after `<!-- example-expect: FILE -->` appended, passes
  `ascent check`;
- every subcommand `ascent --help` lists is named in the README as `ascent NAME`;
- every key of the summary.json and every column of the trajectory.csv that Problem 1's solve
  writes is named in the README (in backticks).
Exits 1 on any failure, listing them all.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

FIRST_SCREEN = [
    "bash scripts/setup.sh --target ascent && build/ascent solve missions/rally6/problem-1.yaml",
    "bash scripts/setup.sh && ctest --test-dir build --output-on-failure -j2",
]
TEAM_SECTIONS = ["sweeps", "failures", "injection", "accuracy", "performance"]
GENERATED_SECTIONS = ["mission-format", "output-solve", "output-fig7", "output-check"]
MAX_IMAGE_BYTES = 300_000
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

FENCE = re.compile(r"^```")
MARKER = re.compile(r"^<!-- (/?)section:([a-z0-9-]+) -->$")
LINK = re.compile(r"(!?)\[(?:[^\]\\]|\\.)*\]\(([^)\s]+)\)")
ANCHOR = re.compile(r'<a (?:name|id)="([^"]+)"></a>')
HEADING = re.compile(r"^(#{1,6}) +(.*?) *#*$")


class Report:
    def __init__(self):
        self.failures = []

    def fail(self, message):
        self.failures.append(message)
        print(f"FAIL {message}")

    def ok(self, message):
        print(f"ok   {message}")


def code_blocks(lines):
    """(index of the opening fence, info string, body lines) for each fenced block."""
    blocks, k = [], 0
    while k < len(lines):
        if FENCE.match(lines[k]):
            info, start = lines[k][3:].strip(), k
            k += 1
            body = []
            while k < len(lines) and not FENCE.match(lines[k]):
                body.append(lines[k])
                k += 1
            blocks.append((start, info, body))
        k += 1
    return blocks


def outside_code(lines):
    """The lines that are not inside fenced blocks, with their indices."""
    inside = False
    for k, line in enumerate(lines):
        if FENCE.match(line):
            inside = not inside
            continue
        if not inside:
            yield k, line


def github_slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[`*_]|<[^>]+>", "", heading).strip().lower()
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def check_first_screen(lines, report):
    blocks = code_blocks(lines)
    if not blocks:
        report.fail("the README has no code block")
        return
    start, _, body = blocks[0]
    body = [line for line in body if line.strip()]
    if body != FIRST_SCREEN:
        report.fail(f"the first code block (line {start + 1}) is {body}, expected {FIRST_SCREEN}")
    elif start > 30:
        report.fail(f"the setup commands start on line {start + 1}, below the first screen")
    else:
        report.ok("the first screen gives the two setup commands")


def check_sections(lines, report):
    opened, seen = {}, []
    prose = list(outside_code(lines))
    for k, line in prose:
        match = MARKER.match(line)
        if not match:
            continue
        closing, name = match.group(1) == "/", match.group(2)
        if not closing:
            if name in opened or name in seen:
                report.fail(f"line {k + 1}: section {name} opened twice")
            opened[name] = k
        elif name not in opened:
            report.fail(f"line {k + 1}: section {name} closed but not open")
        else:
            begin = opened.pop(name)
            seen.append(name)
            body = [line for line in lines[begin + 1:k] if line.strip()]
            before = [line for line in lines[:begin] if line.strip()]
            if not body and before and HEADING.match(before[-1]):
                report.fail(f"line {begin + 1}: section {name} is empty but has the heading "
                            f"'{before[-1]}' above it, which renders as an empty section")
    for name, k in opened.items():
        report.fail(f"line {k + 1}: section {name} is never closed")
    for name in TEAM_SECTIONS + GENERATED_SECTIONS:
        if name not in seen:
            report.fail(f"no section {name} (<!-- section:{name} --> ... <!-- /section:{name} -->)")
    if not report.failures:
        report.ok(f"sections well formed: {', '.join(seen)}")


def check_links(lines, root, report):
    anchors = set()
    for _, line in outside_code(lines):
        heading = HEADING.match(line)
        if heading:
            anchors.add(github_slug(heading.group(2)))
        anchors.update(ANCHOR.findall(line))
    count = 0
    for k, line in outside_code(lines):
        for bang, target in LINK.findall(line):
            count += 1
            if re.match(r"^[a-z]+:", target):
                continue  # http:, https:, mailto:
            path, _, fragment = target.partition("#")
            if not path:
                if fragment not in anchors:
                    report.fail(f"line {k + 1}: link #{fragment} matches no heading or anchor")
                continue
            full = os.path.normpath(os.path.join(root, path))
            if not os.path.exists(full):
                report.fail(f"line {k + 1}: link {target}: {path} does not exist")
            elif bang:
                with open(full, "rb") as f:
                    head = f.read(8)
                size = os.path.getsize(full)
                if head != PNG_SIGNATURE:
                    report.fail(f"line {k + 1}: image {path} is not a PNG")
                elif size >= MAX_IMAGE_BYTES:
                    report.fail(f"line {k + 1}: image {path} is {size} bytes, "
                                f"over {MAX_IMAGE_BYTES}")
    report.ok(f"{count} links and images checked")


def marked_block(lines, marker, report):
    """{file: body} of the ```yaml blocks that follow a `<!-- MARKER: FILE -->` line."""
    blocks = {}
    pattern = re.compile(rf"^<!-- {marker}: (\S+) -->$")
    for k, line in enumerate(lines):
        match = pattern.match(line)
        if not match:
            continue
        if k + 1 >= len(lines) or lines[k + 1].strip() != "```yaml":
            report.fail(f"line {k + 1}: {marker} is not followed by a ```yaml block")
            continue
        body = []
        for line2 in lines[k + 2:]:
            if FENCE.match(line2):
                break
            body.append(line2)
        blocks[match.group(1)] = "\n".join(body) + "\n"
    return blocks


def run(command, cwd):
    return subprocess.run(command, cwd=cwd, capture_output=True, text=True, timeout=300)


def check_example_mission(lines, ascent, report):
    missions = marked_block(lines, "example-mission", report)
    expects = marked_block(lines, "example-expect", report)
    if not missions:
        report.fail("no example mission (<!-- example-mission: FILE --> before a ```yaml block)")
    with tempfile.TemporaryDirectory(prefix="ascent-readme-") as work:
        folder = os.path.join(work, "missions", "mine")
        os.makedirs(folder)
        for name, text in missions.items():
            path = os.path.join("missions", "mine", name)
            with open(os.path.join(work, path), "w", encoding="utf-8") as f:
                f.write(text)
            done = run([ascent, "validate", path], work)
            if done.returncode != 0:
                report.fail(f"example mission {name}: validate exited {done.returncode}: "
                            f"{done.stderr.strip()}")
                continue
            done = run([ascent, "solve", path, "--out", os.path.join(work, "out")], work)
            if done.returncode != 0:
                report.fail(f"example mission {name}: solve exited {done.returncode}: "
                            f"{done.stderr.strip()[-600:]}")
                continue
            report.ok(f"example mission {name} validates and solves")
            if name not in expects:
                continue
            with open(os.path.join(work, path), "a", encoding="utf-8") as f:
                f.write("\n" + expects[name])
            done = run([ascent, "check", path], work)
            if done.returncode != 0 or not done.stdout.startswith("PASS"):
                report.fail(f"example mission {name} with its expect block: check exited "
                            f"{done.returncode}: {done.stdout.strip()} {done.stderr.strip()}")
            else:
                report.ok(f"example mission {name} passes its expect block: "
                          f"{done.stdout.splitlines()[0]}")
    for name in expects:
        if name not in missions:
            report.fail(f"example-expect {name} has no example-mission of that name")


def check_commands(text, ascent, report):
    done = run([ascent, "--help"], None)
    listed = re.findall(r"^  ([a-z][a-z-]*) ", done.stdout.split("Subcommands:", 1)[-1],
                        re.MULTILINE)
    if not listed:
        report.fail(f"`ascent --help` lists no subcommands: {done.stdout}")
    for name in listed:
        if f"`ascent {name}" not in text:
            report.fail(f"the README never shows `ascent {name}`, which `ascent --help` lists")
    report.ok(f"subcommands documented: {', '.join(listed)}")


def output_keys(value, depth=0):
    """The keys of a summary.json, down to the objects inside its top-level ones."""
    keys = []
    if isinstance(value, list):
        value = value[0] if value and isinstance(value[0], dict) else {}
    if isinstance(value, dict) and depth < 3:
        for key, child in value.items():
            keys.append(key)
            if key != "mission_resolved":
                keys.extend(output_keys(child, depth + 1))
    return keys


def check_outputs(text, source, ascent, report):
    with tempfile.TemporaryDirectory(prefix="ascent-readme-") as work:
        out = os.path.join(work, "p1")
        done = run([ascent, "solve", "missions/rally6/problem-1.yaml", "--out", out], source)
        if done.returncode != 0:
            report.fail(f"solve Problem 1 exited {done.returncode}: {done.stderr[-600:]}")
            return
        with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
            summary = json.load(f)
        with open(os.path.join(out, "trajectory.csv"), encoding="utf-8") as f:
            columns = f.readline().strip().split(",")
    missing = [key for key in dict.fromkeys(output_keys(summary) + columns)
               if not re.search(rf"`{re.escape(key)}(\[\])?`", text)]
    if missing:
        report.fail("outputs of `ascent solve` the README never names: "
                    + ", ".join(missing))
    else:
        report.ok(f"every summary.json key and trajectory.csv column is documented")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", required=True, help="the source folder")
    parser.add_argument("--ascent", required=True, help="the ascent binary")
    args = parser.parse_args()
    ascent = os.path.abspath(args.ascent)
    if not os.access(ascent, os.X_OK):
        print(f"FAIL --ascent {args.ascent}: not an executable file")
        return 1
    with open(os.path.join(args.root, "README.md"), encoding="utf-8") as f:
        text = f.read()
    lines = text.splitlines()
    report = Report()
    check_first_screen(lines, report)
    check_sections(lines, report)
    check_links(lines, args.root, report)
    check_example_mission(lines, ascent, report)
    check_commands(text, ascent, report)
    check_outputs(text, args.root, ascent, report)
    if report.failures:
        print(f"{len(report.failures)} README check(s) failed")
        return 1
    print("README checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
