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
- every file or folder the README names in backticks that belongs to the repository (a path
  under one of its top-level folders, or a bare source-file name such as `fig7.py`) exists in
  it, and the README cites no document outside it (FOREIGN_REFERENCES): a reader has only the
  repository (issue 11, item 13);
- every subcommand `ascent --help` lists is named in the README as `ascent NAME`.
(That every output key is documented is tests/docs/check_output_keys.py's job.)
Exits 1 on any failure, listing them all.
"""

import glob
import os
import re
import subprocess
import sys
import tempfile

from docs_arguments import root_and_ascent

FIRST_SCREEN = [
    "bash scripts/setup.sh --target ascent && build/ascent solve missions/rally6/problem-1.yaml",
    "bash scripts/setup.sh && ctest --test-dir build --output-on-failure -j2",
]
TEAM_SECTIONS = ["sweeps", "failures", "injection", "accuracy", "performance"]
GENERATED_SECTIONS = ["mission-format", "output-solve", "output-fig7", "output-check",
                      "output-rotation-study", "output-paths"]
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


# Names a reader writes or a run creates, not files of the repository: the example mission the
# README has you save, and a missing file in an example error message.
NOT_IN_REPOSITORY = {"missions/mine/my-rocket.yaml", "missions/rally6/problem-9.yaml"}
# Documents that exist only outside the repository, which the README must not send a reader to.
FOREIGN_REFERENCES = ["interface.md", "the reference page", "appendix-d.md", "shared/"]
SOURCE_FILE = re.compile(r"^[\w.-]+\.(md|cpp|h|py|sh|cmake|sbatch)$")
BACKTICKS = re.compile(r"`([^`\n]+)`")


def repository_files(root):
    """The repository's files and folders, relative to root (build trees and .git left out)."""
    found = set()
    for folder, subfolders, files in os.walk(root):
        rel = os.path.relpath(folder, root)
        subfolders[:] = [d for d in subfolders if d != ".git" and not d.startswith("build")
                         and not (rel == "." and d == "out")]
        for name in files + subfolders:
            found.add(os.path.normpath(os.path.join(rel, name)))
    return found


def check_file_references(lines, root, report):
    files = repository_files(root)
    tops = {path for path in files if os.sep not in path and os.path.isdir(os.path.join(root, path))}
    basenames = {os.path.basename(path) for path in files}
    count = 0
    for k, line in outside_code(lines):
        for quoted in BACKTICKS.findall(line):
            name = quoted.rstrip("/")
            if " " in name or name in NOT_IN_REPOSITORY:
                continue
            top = name.split("/", 1)[0]
            if "/" in name and top in tops:
                count += 1
                pattern = os.path.join(root, name)
                if not (glob.glob(pattern) if "*" in name else os.path.exists(pattern)):
                    report.fail(f"line {k + 1}: `{quoted}` is not in the repository")
            elif "/" in name and SOURCE_FILE.match(os.path.basename(name)):
                count += 1  # a source file named from src/, as `flight/fly.h`
                if not os.path.exists(os.path.join(root, "src", name)):
                    report.fail(f"line {k + 1}: `{quoted}` is not in the repository (nor under src/)")
            elif "/" not in name and SOURCE_FILE.match(name):
                count += 1
                if name not in basenames:
                    report.fail(f"line {k + 1}: `{quoted}` names no file of the repository")
        for phrase in FOREIGN_REFERENCES:
            if phrase in line.lower():
                report.fail(f"line {k + 1}: cites {phrase!r}, which is not in the repository; "
                            f"state the facts, or name the report by its title")
    report.ok(f"{count} file references resolve inside the repository")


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
    # The block of commands ends at its blank line; the examples after it are not commands.
    block = done.stdout.split("Subcommands:", 1)[-1].split("\n\n", 1)[0]
    listed = re.findall(r"^  ([a-z][a-z-]*) ", block, re.MULTILINE)
    if not listed:
        report.fail(f"`ascent --help` lists no subcommands: {done.stdout}")
    for name in listed:
        if f"`ascent {name}" not in text:
            report.fail(f"the README never shows `ascent {name}`, which `ascent --help` lists")
    report.ok(f"subcommands documented: {', '.join(listed)}")


def main():
    root, ascent = root_and_ascent(__doc__)
    if ascent is None:
        return 1
    with open(os.path.join(root, "README.md"), encoding="utf-8") as f:
        text = f.read()
    lines = text.splitlines()
    report = Report()
    check_first_screen(lines, report)
    check_sections(lines, report)
    check_links(lines, root, report)
    check_file_references(lines, root, report)
    check_example_mission(lines, ascent, report)
    check_commands(text, ascent, report)
    if report.failures:
        print(f"{len(report.failures)} README check(s) failed")
        return 1
    print("README checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
