#!/usr/bin/python3
"""How far off is Eq. (25)-(26)? Plot `ascent rotation-study`'s differences against azimuth.

Reads the CSV that `ascent rotation-study` prints (a file, or - for standard input; with
--ascent PATH-TO-BINARY and no file the script runs `ascent rotation-study` itself, on its
default mission, missions/rally6/problem-1.yaml, or on --mission) and draws two panels against
the launch azimuth, flown (3-D over the rotating Earth) minus planar (the post-hoc Eq. (25)-(26)
correction):

  top     the inertial speed difference (m/s);
  bottom  the perigee and apogee altitude differences (km).

Azimuths whose 3-D flight failed (empty flown cells, e.g. a ground impact flying west) are
marked with a cross on the zero line and named in the legend.

Stdout, one line: the written paths' count and the largest |delta v|:
  rotation_study: 12 azimuths, largest |delta v| 123.4 m/s at 90 deg

Writes PREFIX.png and PREFIX.svg (--out PREFIX, default rotation-study; --format to choose).

Examples:
  build/ascent rotation-study > out/rotation-study.csv
  scripts/figures/rotation_study.py out/rotation-study.csv --out out/rotation-study
  scripts/figures/rotation_study.py --ascent build/ascent --out out/rotation-study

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

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NEEDED = ["azimuth_deg", "delta_inertial_speed_km_s", "delta_perigee_altitude_km",
          "delta_apogee_altitude_km", "flown_status"]
# The colour cycle of scripts/plot/plot_trajectory.py and fig7.py.
COLOURS = ["#1f77b4", "#d62728", "#2ca02c"]


def fail(message):
    sys.exit(f"rotation_study: {message}")


def number(text):
    return float(text) if text.strip() else math.nan


def read_rows(text, name):
    reader = csv.DictReader(io.StringIO(text))
    missing = [c for c in NEEDED if c not in (reader.fieldnames or [])]
    if missing:
        fail(f"{name}: no column {', '.join(missing)} (is it `ascent rotation-study`'s CSV?)")
    rows = []
    for lineno, row in enumerate(reader, start=2):
        try:
            rows.append({k: (row[k] if k == "flown_status" else number(row[k])) for k in NEEDED})
        except ValueError as e:
            fail(f"{name}:{lineno}: {e}")
    if not rows:
        fail(f"{name}: no rows")
    return rows


def run_ascent(ascent, mission):
    cmd = [ascent, "rotation-study"] + ([mission] if mission else [])
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          check=False, cwd=REPO)
    if proc.returncode != 0:
        tail = "\n".join(proc.stderr.strip().splitlines()[-15:])
        fail(f"`{' '.join(cmd)}` exited with status {proc.returncode}:\n{tail}")
    return proc.stdout


def plot(rows, prefix, formats, dpi, title):
    az = [r["azimuth_deg"] for r in rows]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8.5, 7.5), sharex=True)
    dv = [r["delta_inertial_speed_km_s"] * 1000.0 for r in rows]
    top.plot(az, dv, color=COLOURS[0], marker="o", markersize=4, linewidth=1.4,
             label="inertial speed")
    top.axhline(0.0, color="#555555", linewidth=0.8)
    top.set_ylabel("flown \u2212 Eq. (25)\u2013(26): inertial speed (m/s)", fontsize=9)
    bottom.plot(az, [r["delta_perigee_altitude_km"] for r in rows], color=COLOURS[1], marker="o",
                markersize=4, linewidth=1.4, label="perigee altitude")
    bottom.plot(az, [r["delta_apogee_altitude_km"] for r in rows], color=COLOURS[2], marker="s",
                markersize=4, linewidth=1.4, label="apogee altitude")
    bottom.axhline(0.0, color="#555555", linewidth=0.8)
    bottom.set_ylabel("flown \u2212 Eq. (25)\u2013(26): altitude (km)", fontsize=9)
    bottom.set_xlabel("launch azimuth (deg from north through east)", fontsize=9)
    failed = [r["azimuth_deg"] for r in rows if r["flown_status"] != "ok"]
    for ax in (top, bottom):
        style_axes(ax)
        if failed:
            ax.plot(failed, [0.0] * len(failed), linestyle="none", marker="x", markersize=8,
                    color="black", label="3-D flight failed")
        ax.legend(fontsize=8, loc="best", framealpha=0.9)
    bottom.set_xticks(range(0, 361, 30))
    bottom.set_xlim(min(az + [0.0]) - 5, max(az + [330.0]) + 5)
    fig.suptitle(title, fontsize=11, fontweight="bold")
    fig.tight_layout()
    return save(fig, prefix, formats, dpi)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="rotation_study.py", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input", nargs="?", metavar="CSV",
                        help="`ascent rotation-study`'s CSV, or - for standard input")
    parser.add_argument("--ascent", metavar="PATH-TO-BINARY",
                        help="run `ascent rotation-study` when no CSV is given")
    parser.add_argument("--mission", help="the mission for --ascent (default: its own)")
    parser.add_argument("--out", default="rotation-study", metavar="PREFIX",
                        help="output prefix; default rotation-study")
    parser.add_argument("--format", default="png,svg", help="comma-separated: png, svg, pdf")
    parser.add_argument("--title", default="How far off is Eq. (25)\u2013(26)? (ascent rotation-study)")
    parser.add_argument("--dpi", type=int, default=150, help="raster resolution; default 150")
    args = parser.parse_args(argv)
    formats = parse_formats(parser, args.format)
    if args.input == "-":
        text, name = sys.stdin.read(), "<stdin>"
    elif args.input:
        try:
            with open(args.input, encoding="utf-8") as f:
                text, name = f.read(), args.input
        except OSError as e:
            fail(f"{args.input}: {e.strerror}")
    elif args.ascent:
        text, name = run_ascent(args.ascent, args.mission), "ascent rotation-study"
    else:
        parser.error("give the CSV, - for standard input, or --ascent PATH-TO-BINARY")
    rows = read_rows(text, name)
    written = plot(rows, args.out, formats, args.dpi, args.title)
    flown = [r for r in rows if not math.isnan(r["delta_inertial_speed_km_s"])]
    if flown:
        worst = max(flown, key=lambda r: abs(r["delta_inertial_speed_km_s"]))
        print(f"rotation_study: {len(rows)} azimuths, largest |delta v| "
              f"{abs(worst['delta_inertial_speed_km_s']) * 1000:.1f} m/s at {worst['azimuth_deg']:g} deg")
    else:
        print(f"rotation_study: {len(rows)} azimuths, no 3-D flight completed")
    for path in written:
        print(path)


if __name__ == "__main__":
    main()
