#!/usr/bin/python3
"""Every command example the docs mark runnable runs: run_readme_commands.py --root SOURCE_DIR --ascent ASCENT_BINARY [FILE.md...]

Reference: issue 25 ("every claim a reader can reproduce"): a reader copies a command block from
the README and expects it to work as written. A ```sh block whose fence is preceded by the line
`<!-- run -->` is such a promise. This script runs every marked block, in the order the files
give them, as `bash -euo pipefail` in one scratch folder laid out like a checkout after setup:
`build/ascent` is the binary under test, and `missions`, `schemas`, `scripts` and `tests` are
the repository's own (symbolic links; nothing is written into them). Blocks share that folder,
so a later block may read what an earlier one wrote, as a reader's would. Each block runs twice
in a row, as a reader repeating a recipe would: a recipe that leaves its plots inside a run's
folder passes once, then the next solve into that folder refuses it (exit 2), as it must. A block
fails on a non-zero exit of any of its commands (a reader's shell would show an error) and the
script lists every failure with the block's file and line. Nothing here is a tolerance: yes/no.

Blocks left unmarked are those a scratch folder cannot run: installing into $HOME, a cluster
(ssh hosts, Slurm), a file the reader is asked to write first, the throughput benchmark.
The files default to README.md and docs/*.md. Exits 1 on any failure.
"""

import glob
import os
import re
import subprocess
import sys
import tempfile

from docs_arguments import root_and_ascent

RUN_MARKER = "<!-- run -->"
FENCE = re.compile(r"^```")
LINKED = ["missions", "schemas", "scripts", "tests"]


def marked_blocks(path):
    """[(line number of the fence, the block's text)] for every ```sh block after RUN_MARKER."""
    lines = open(path, encoding="utf-8").read().splitlines()
    blocks, k = [], 0
    while k < len(lines):
        if lines[k].strip() == RUN_MARKER:
            fence = k + 1
            if fence >= len(lines) or lines[fence].strip() != "```sh":
                raise SystemExit(f"{path}:{k + 1}: {RUN_MARKER} must stand right above a ```sh fence")
            end = fence + 1
            while end < len(lines) and not FENCE.match(lines[end]):
                end += 1
            blocks.append((fence + 1, "\n".join(lines[fence + 1:end]) + "\n"))
            k = end
        k += 1
    return blocks


def scratch_checkout(root, ascent, folder):
    os.makedirs(os.path.join(folder, "build"))
    os.symlink(ascent, os.path.join(folder, "build", "ascent"))
    for name in LINKED:
        os.symlink(os.path.join(os.path.abspath(root), name), os.path.join(folder, name))


def main():
    root, ascent = root_and_ascent(__doc__)
    if ascent is None:
        return 1
    files = [a for a in sys.argv[1:] if a.endswith(".md")]
    if not files:
        files = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    failures, count = [], 0
    with tempfile.TemporaryDirectory(prefix="readme-commands-") as scratch:
        scratch_checkout(root, ascent, scratch)
        for path in files:
            for line, block in marked_blocks(path):
                count += 1
                where = f"{os.path.relpath(path, root)}:{line}"
                for attempt in ("first", "second"):
                    run = subprocess.run(["bash", "-euo", "pipefail", "-c", block], cwd=scratch,
                                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
                    if run.returncode != 0:
                        failures.append(where)
                        print(f"FAIL {where} ({attempt} run): exit {run.returncode}\n{block}"
                              "--- output (last 20 lines):")
                        print("\n".join(run.stdout.splitlines()[-20:]))
                        break
                else:
                    print(f"ok   {where}")
    if count == 0:
        print("FAIL no block is marked runnable: the docs promise nothing this test can hold them to")
        return 1
    print(f"{count - len(failures)} of {count} marked command blocks ran")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
