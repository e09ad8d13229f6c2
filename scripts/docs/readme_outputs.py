#!/usr/bin/python3
"""Keep the outputs the README quotes true: each one is copied from a real run.

    readme_outputs.py ASCENT_BINARY            print the sections on stdout
    readme_outputs.py ASCENT_BINARY --write    replace them in README.md
    readme_outputs.py ASCENT_BINARY --check    exit 1, with a diff, when README.md's copy differs

Run from anywhere; the commands run in the source folder, as the README shows them. Each
section lies between `<!-- section:NAME -->` and `<!-- /section:NAME -->` and is a fenced block:

  output-solve   stdout of `ascent solve missions/rally6/problem-1.yaml` (the worked example)
  output-fig7    stdout of `scripts/figures/fig7.py` on Runs 1-3 (needs python3-matplotlib)
  output-check   stdout of `ascent check missions/`
  output-study   stdout of `ascent study --repeats 0` (the convergence tables, markdown, no times)
  output-rotation-study  stdout of `ascent rotation-study --format markdown` (Problem 1, 0-330 deg)
  output-paths   stdout of `ascent schema --paths` (every number path, from the field table)

A change to the solver's numbers, the text report or the shipped missions shows up here, and
the README is regenerated with --write. `--sections output-fig7` (or any names) renders only
those; a run that includes output-fig7 exits 77 (skipped) when /usr/bin/python3 has no
matplotlib, which fig7.py needs, and the others need nothing but the binary, so the test suite
checks them apart (docs.readme_outputs and docs.readme_outputs_fig7) and only the one skips.
"""

import argparse
import os
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True  # importing the helper beside this script leaves no __pycache__
import readme_section  # noqa: E402  (scripts/docs/readme_section.py)

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PYTHON = "/usr/bin/python3"
REGENERATE = "/usr/bin/python3 scripts/docs/readme_outputs.py build/ascent --write"
FIG7_MISSIONS = ["missions/rally6/problem-1.yaml", "missions/rally6/problem-2.yaml",
                 "missions/rally6/run-3.yaml"]


def run(command, expect_status=0):
    """stdout of a command run in the source folder; exits with its stderr when it fails."""
    done = subprocess.run(command, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, check=False, timeout=600)
    if done.returncode != expect_status:
        sys.exit(f"readme_outputs.py: `{' '.join(command)}` exited with {done.returncode}:\n"
                 f"{done.stderr[-2000:]}")
    return done.stdout


def fenced(text):
    return "```text\n" + text + ("" if text.endswith("\n") else "\n") + "```\n"


def render_solve(ascent, work):
    return fenced(run([ascent, "solve", FIG7_MISSIONS[0], "--out", os.path.join(work, "p1")]))


def render_fig7(ascent, work):
    fig7 = run([PYTHON, "scripts/figures/fig7.py", "--ascent", ascent, *FIG7_MISSIONS,
                "--out", os.path.join(work, "fig7"), "--format", "png"])
    # fig7.py ends with the paths it wrote, which are this run's temporary ones.
    return fenced("".join(line for line in fig7.splitlines(keepends=True)
                          if not line.startswith("fig7: wrote ")))


def render_check(ascent, _work):
    return fenced(run([ascent, "check", "missions/"]))


def render_study(ascent, _work):
    return run([ascent, "study", "--repeats", "0"])


def render_rotation_study(ascent, _work):
    return run([ascent, "rotation-study", "--format", "markdown"])


def render_paths(ascent, _work):
    return run([ascent, "schema", "--paths"])


# name: (renderer, where it comes from)
SECTIONS = {
    "output-solve": (render_solve, f"`ascent solve {FIG7_MISSIONS[0]}`"),
    "output-fig7": (render_fig7, "`scripts/figures/fig7.py`"),
    "output-check": (render_check, "`ascent check missions/`"),
    "output-study": (render_study, "`ascent study --repeats 0`"),
    "output-rotation-study": (render_rotation_study, "`ascent rotation-study --format markdown`"),
    "output-paths": (render_paths, "`ascent schema --paths`"),
}


def sections(ascent, work, names):
    return {name: (SECTIONS[name][0](ascent, work), SECTIONS[name][1]) for name in names}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("ascent", metavar="ASCENT_BINARY")
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--write", action="store_true", help="update the README's sections")
    mode.add_argument("--check", action="store_true", help="fail when a README section differs")
    parser.add_argument("--readme", default=os.path.join(REPO, "README.md"))
    parser.add_argument("--sections", nargs="+", choices=list(SECTIONS), default=list(SECTIONS),
                        metavar="NAME", help=f"only these ({', '.join(SECTIONS)}; default all)")
    args = parser.parse_args(argv)

    if "output-fig7" in args.sections and subprocess.run([PYTHON, "-c", "import matplotlib"], capture_output=True).returncode:
        print(f"SKIP: {PYTHON} has no matplotlib (apt-get install python3-matplotlib)")
        return 77
    with tempfile.TemporaryDirectory(prefix="ascent-readme-") as work:
        rendered = sections(os.path.abspath(args.ascent), work, args.sections)
    if not (args.write or args.check):
        for name, (text, _) in rendered.items():
            sys.stdout.write(f"<!-- section:{name} -->\n{text}<!-- /section:{name} -->\n")
        return 0
    return readme_section.apply(args.readme, rendered, REGENERATE, args.check)


if __name__ == "__main__":
    sys.exit(main())
