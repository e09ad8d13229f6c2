#!/usr/bin/env python3
"""The layers of src/ only look down: every `#include "..."` is checked against RULES below.

  check_layers.py [--src DIR]   check the tree (default: the src/ next to tests/); exit 1 on any
                                violation, each named as FILE:LINE: #include "X": the rule, why
  check_layers.py --self-test   run the checker on fake trees, one violation per rule and a clean
                                one, and exit 1 unless it finds exactly what was planted

Only quoted includes are read (angle brackets are the standard library and third-party code). A
quoted include names a path under src/ ("solve/summary.h"), or one relative to the including file
when such a file exists there. Standard library only: runs under any python3.
"""
import io
import os
import re
import sys
import tempfile

# The rules, one per line: a file whose path under src/ starts with one of `files` (and with
# none of `exempt`) may not include a path starting with one of `forbidden` or, when `only` is
# given, any path that starts with none of `only`. "" matches every file.
RULES = [
    dict(files=[""], exempt=["cli/", "main.cpp"], forbidden=["cli/"],
         why="cli/ is the top: it parses the command line and calls down, so nothing below may need it"),
    dict(files=["loader/"], forbidden=["output/"],
         why="the loader makes settings from input and the outputs sit above it; JSON is base/json_writer.h"),
    dict(files=["flight/", "physics/", "analysis/", "integrate/", "settings/", "units/", "base/"],
         forbidden=["solve/"],
         why="solve/ drives the flights and analyses; what they share with it is in base/, not solve/summary.h"),
    dict(files=["settings/", "units/", "integrate/", "base/"], forbidden=["physics/"],
         why="settings are plain data, units and integrators generic: physics builds on them, not the reverse"),
    dict(files=["guidance/"], only=["base/", "guidance/"],
         why="guidance/ is the law alone (state in, steering out): the flight loop feeds it, it knows no mission"),
    dict(files=["base/"], only=["base/"],
         why="base/ is the floor every layer stands on, so it stands on nothing else"),
    dict(files=["report/"], only=["base/", "report/", "output/text_table.h"],
         why="report/ reads finished runs' files back, so it needs no solver, no physics and no settings"),
]

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SOURCE_SUFFIXES = (".h", ".hpp", ".cpp", ".cc")


def starts_with_any(path, prefixes):
    return any(path.startswith(p) for p in prefixes)


def broken_rule(source, target):
    """The first rule `source` (a path under src/) breaks by including `target`, or None."""
    for rule in RULES:
        if not starts_with_any(source, rule["files"]) or starts_with_any(source, rule.get("exempt", [])):
            continue
        if starts_with_any(target, rule.get("forbidden", [])):
            return rule
        if "only" in rule and not starts_with_any(target, rule["only"]):
            return rule
    return None


def describe(rule):
    if "only" in rule:
        what = f"{' '.join(rule['files'])} may include only {' '.join(rule['only'])}"
    else:
        who = "anything outside " + ", ".join(rule["exempt"]) if rule.get("exempt") else " ".join(rule["files"])
        what = f"{who} may not include {' '.join(rule['forbidden'])}"
    return f"{what} ({rule['why']})"


def includes(src, source):
    """(line number, included path under src/) of every quoted include in src/source."""
    with open(os.path.join(src, source), encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            written = m.group(1)
            beside = os.path.normpath(os.path.join(os.path.dirname(source), written))
            yield number, beside if os.path.isfile(os.path.join(src, beside)) else written


def sources(src):
    for root, _, files in os.walk(src):
        for name in sorted(files):
            if name.endswith(SOURCE_SUFFIXES):
                yield os.path.relpath(os.path.join(root, name), src).replace(os.sep, "/")


def violations(src):
    """Every broken rule under src, as (source, line, included, rule), and the counts checked."""
    found, files, checked = [], 0, 0
    for source in sorted(sources(src)):
        files += 1
        for number, target in includes(src, source):
            checked += 1
            rule = broken_rule(source, target)
            if rule is not None:
                found.append((source, number, target, rule))
    return found, files, checked


def check(src, out=sys.stdout, err=sys.stderr):
    found, files, checked = violations(src)
    if files == 0:
        print(f"check_layers: no sources under {src}", file=err)
        return 1
    for source, number, target, rule in found:
        print(f'src/{source}:{number}: #include "{target}": {describe(rule)}', file=err)
    if found:
        print(f"check_layers: {len(found)} include(s) against the layers", file=err)
        return 1
    print(f"check_layers: {files} files, {checked} includes, all look down", file=out)
    return 0


# ---- self-test: the checker must find what is planted, and only that ------------------------
# Where the expected results come from: the trees below, written by hand. CLEAN_TREE follows
# every rule (including a commented-out include and a same-folder one); each PLANTED file breaks
# exactly the rule its entry names, at the line it names, and nothing else.

CLEAN_TREE = {
    "main.cpp": ['#include "cli/run_cli.h"'],
    "cli/run_cli.h": ['#include "solve/solve.h"', '#include "output/out.h"'],
    "loader/load.cpp": ['#include "base/json_writer.h"', '#include "settings/s.h"', '#include "physics/table.h"',
                        '#include "local.h"', '#include <yaml-cpp/yaml.h>'],
    "loader/local.h": [],
    "solve/solve.h": ['#include "flight/fly.h"', '#include "base/termination.h"'],
    "flight/fly.h": ['#include "physics/state.h"', '#include "integrate/dopri5.h"'],
    "physics/state.h": ['#include "integrate/trait.h"', '#include "settings/s.h"'],
    "settings/s.h": ['#include "units/q.h"', '#include <vector>'],
    "base/termination.h": ['#include "base/other.h"', '#include <string>'],
    "output/out.h": ['// #include "cli/run_cli.h" in a comment is not an include'],
    "report/stats.h": ['#include "base/json_writer.h"', '#include "output/text_table.h"', '#include "report/csv.h"'],
    "report/csv.h": [],
}

# (file, its lines, the line that breaks a rule, the index of that rule in RULES): one per rule.
PLANTED = [
    ("solve/report.cpp", ['#include "solve/solve.h"', '#include "cli/run_cli.h"'], 2, 0),
    ("loader/schema.cpp", ['#include "output/json_writer.h"'], 1, 1),
    ("analysis/injection.h", ["#pragma once", "", '  #  include "solve/summary.h"'], 3, 2),
    ("integrate/dopri5.h", ['#include "physics/state.h"'], 1, 3),
    ("guidance/upfg.cpp", ['#include "guidance/upfg.h"', '#include "physics/eci_state.h"'], 2, 4),
    ("base/json_writer.cpp", ['#include "base/json_writer.h"', '#include "units/quantity.h"'], 2, 5),
    ("report/kml.cpp", ['#include "report/csv.h"', '#include "output/text_table.h"', '#include "solve/summary.h"'], 3, 6),
]


def write_tree(root, tree):
    for path, lines in tree.items():
        os.makedirs(os.path.dirname(os.path.join(root, path)), exist_ok=True)
        with open(os.path.join(root, path), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")


def self_test():
    failures = []
    with tempfile.TemporaryDirectory() as root:
        write_tree(root, CLEAN_TREE)
        found, _, _ = violations(root)
        if found:
            failures.append(f"the clean tree fails: {found}")
        if check(root, io.StringIO(), io.StringIO()) != 0:
            failures.append("check() fails the clean tree")
        for path, lines, _, _ in PLANTED:
            write_tree(root, {path: lines})
        expected = {(path, line, id(RULES[rule])) for path, _, line, rule in PLANTED}
        found, _, _ = violations(root)
        got = {(source, number, id(rule)) for source, number, _, rule in found}
        for miss in sorted(expected - got):
            failures.append(f"missed {miss[0]}:{miss[1]}")
        for extra in sorted(got - expected):
            failures.append(f"wrongly flagged {extra[0]}:{extra[1]}")
        report = io.StringIO()
        if check(root, io.StringIO(), report) != 1:
            failures.append("check() passes a tree with violations")
        for path, lines, line, _ in PLANTED:
            named = f'src/{path}:{line}: #include "{INCLUDE.match(lines[line - 1]).group(1)}": '
            if named not in report.getvalue():
                failures.append(f"the report does not name {named!r}")
    if sorted(rule for _, _, _, rule in PLANTED) != list(range(len(RULES))):
        failures.append("every rule needs exactly one planted violation")
    for failure in failures:
        print(f"check_layers self-test: FAIL: {failure}", file=sys.stderr)
    if not failures:
        print(f"check_layers self-test: {len(PLANTED)} planted violations found, the clean tree passes")
    return 1 if failures else 0


def main(argv):
    if argv == ["--self-test"]:
        return self_test()
    if len(argv) == 2 and argv[0] == "--src":
        return check(argv[1])
    if not argv:
        return check(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "src"))
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
