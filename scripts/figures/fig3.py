#!/usr/bin/python3
"""Reproduce Fig. 3 of the RALLY 6 report: apogee altitude against perigee injection speed.

The report's Fig. 3 shows how steeply the apogee of an orbit rises with the speed at which its
perigee is passed ("a two percent variation in injection speed can make a difference of 500 nmi
in apogee altitude"); the report reads "about 1075 nmi" off it for 8.246 km/s at 100 nmi.

Input: the CSV that `ascent apogee` prints (perigee_speed_km_s, apogee_altitude_km,
apogee_altitude_nmi), as a file, or - for standard input; or, with --ascent PATH-TO-BINARY and
no file, the script runs `ascent apogee --perigee-altitude ALT --speed SPEC` itself:

  ascent apogee --perigee-altitude 185.2km --speed 7.8km/s:8.6km/s:0.005km/s > fig3.csv
  scripts/figures/fig3.py fig3.csv --mark 8.246 --out out/fig3
  scripts/figures/fig3.py --ascent build/ascent --out out/fig3

Rows with empty apogee fields (below circular or at escape speed) are left out. --mark SPEED
(km/s, repeatable) marks a speed on the curve, interpolated linearly between the rows around it,
and prints one line per mark:
  fig3: apogee at 8.246 km/s = 1062.7 nmi (1968.1 km)
Writes PREFIX.png and PREFIX.svg (--out PREFIX, default fig3; --format to choose).

Needs Debian's python3-matplotlib (hence /usr/bin/python3); uses the Agg backend, no display.
"""

import argparse
import csv
import io
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

sys.dont_write_bytecode = True  # importing the helper beside this script leaves no __pycache__
from figure_style import parse_formats, save, style_axes  # noqa: E402  (scripts/figures/figure_style.py)

COLUMNS = ("perigee_speed_km_s", "apogee_altitude_km", "apogee_altitude_nmi")


def fail(message):
    sys.exit(f"fig3: {message}")


def read_rows(text, name):
    reader = csv.DictReader(io.StringIO(text))
    missing = [c for c in COLUMNS if c not in (reader.fieldnames or [])]
    if missing:
        fail(f"{name}: no column {', '.join(missing)} (is it the output of `ascent apogee`?)")
    rows = []
    for line, row in enumerate(reader, start=2):
        if row["apogee_altitude_km"] == "":
            continue  # no apogee: below circular or at escape
        try:
            rows.append(tuple(float(row[c]) for c in COLUMNS))
        except ValueError as e:
            fail(f"{name}:{line}: {e}")
    if len(rows) < 2:
        fail(f"{name}: {len(rows)} row(s) with an apogee; give speeds between circular and escape")
    return sorted(rows)


def run_ascent(ascent, altitude, spec):
    cmd = [ascent, "apogee", "--perigee-altitude", altitude, "--speed", spec]
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, check=False)
    if proc.returncode != 0:
        fail(f"`{' '.join(cmd)}` exited with status {proc.returncode}: {proc.stderr.strip()}")
    return proc.stdout


def at_speed(rows, speed):
    """(km, nmi) at `speed`, linear between the rows around it; None outside the rows."""
    for (v0, k0, n0), (v1, k1, n1) in zip(rows, rows[1:]):
        if v0 <= speed <= v1:
            f = (speed - v0) / (v1 - v0)
            return k0 + f * (k1 - k0), n0 + f * (n1 - n0)
    return None


def main(argv=None):
    parser = argparse.ArgumentParser(prog="fig3.py", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", nargs="?", metavar="CSV", help="ascent apogee's output; - for stdin")
    parser.add_argument("--ascent", metavar="PATH-TO-BINARY", help="run `ascent apogee` instead")
    parser.add_argument("--perigee-altitude", default="185.2km", help="with --ascent; default 185.2km")
    parser.add_argument("--speed", default="7.8km/s:8.6km/s:0.005km/s",
                        help="with --ascent: the speeds; default 7.8km/s:8.6km/s:0.005km/s")
    parser.add_argument("--mark", type=float, action="append", default=[], metavar="KM_S",
                        help="mark this perigee speed (km/s) on the curve; repeatable")
    parser.add_argument("--out", default="fig3", metavar="PREFIX", help="output path prefix")
    parser.add_argument("--format", default="png,svg", help="comma-separated formats; default png,svg")
    parser.add_argument("--title", default="RALLY 6, Fig. 3 (reproduced by ascent)", help="figure title")
    parser.add_argument("--dpi", type=int, default=150, help="raster resolution; default 150")
    args = parser.parse_args(argv)
    formats = parse_formats(parser, args.format)
    if args.csv and args.ascent:
        parser.error("give a CSV or --ascent, not both")
    if args.csv == "-":
        text, name = sys.stdin.read(), "<stdin>"
    elif args.csv:
        try:
            with open(args.csv, encoding="utf-8") as f:
                text, name = f.read(), args.csv
        except OSError as e:
            fail(f"{args.csv}: {e.strerror}")
    elif args.ascent:
        text, name = run_ascent(args.ascent, args.perigee_altitude, args.speed), "ascent apogee"
    else:
        parser.error("give the CSV of `ascent apogee`, or --ascent PATH-TO-BINARY")
    rows = read_rows(text, name)

    fig, ax = plt.subplots(figsize=(8.5, 6.2))
    ax.plot([r[0] for r in rows], [r[2] for r in rows], color="#1f77b4", linewidth=1.6, zorder=3,
            label="apogee altitude (vis-viva)")
    for speed in args.mark:
        got = at_speed(rows, speed)
        if got is None:
            print(f"fig3: warning: {speed:g} km/s lies outside the table's speeds", file=sys.stderr)
            continue
        km, nmi = got
        print(f"fig3: apogee at {speed:g} km/s = {nmi:.1f} nmi ({km:.1f} km)")
        ax.plot([speed], [nmi], marker="o", markersize=8, markerfacecolor="none",
                markeredgecolor="black", markeredgewidth=1.5, linestyle="none", zorder=5,
                label=f"{speed:g} km/s: {nmi:.0f} nmi")
        ax.axvline(speed, color="#777777", linestyle=":", linewidth=1.0, zorder=1)
    ax.set_xlabel("Perigee injection speed (km/s)", fontsize=10)
    ax.set_ylabel("Apogee altitude (nmi)", fontsize=10)
    style_axes(ax, label_size=None)
    ax.legend(fontsize=8, loc="upper left", framealpha=0.95)
    fig.suptitle(args.title, fontsize=12, fontweight="bold")
    ax.set_title("Apogee altitude against perigee injection speed, horizontal injection",
                 fontsize=9, color="#333333")
    fig.tight_layout()
    out_dir = os.path.dirname(args.out)
    if out_dir:
        os.makedirs(out_dir, exist_ok=True)
    for path in save(fig, args.out, formats, args.dpi):
        print(f"fig3: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
