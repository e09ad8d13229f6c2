#!/usr/bin/python3
"""Reproduce Fig. 8 and Fig. 9 of the RALLY 6 report from an `injection-table.csv`.

Fig. 8: the injection azimuth a (as an inertial observer sees it) and the orbit inclination i
against the launch azimuth a0. Fig. 9: the inertial injection speed v against the inclination i.
The report draws both for its example rocket launched from Cape Kennedy (L0 = 28.5 deg) with
v' = 7.833 km/s, applying Eq. (25)-(26) after the flight.

Input: the `injection-table.csv` that `ascent solve` writes into its output folder when the
mission has a launch_site (one row per launch azimuth; columns launch_azimuth_deg,
inertial_speed_km_s, inertial_azimuth_deg, inclination_deg, perigee_altitude_km, orbit, ...), or
the output folder holding one. Give the launch azimuths as a range to draw the whole curve:

  ascent solve missions/rally6/fig7-two-goals.yaml --out out/fig8 \\
      --set 'launch_site.azimuth={from: 0 deg, to: 360 deg, step: 1 deg}'
  scripts/figures/fig8_fig9.py out/fig8 --out out/fig8-images/fig

Launch azimuths whose orbit is suborbital (perigee below the surface) are shaded dark; those
whose perigee lies below --perigee-altitude (default 185.2 km = 100 nmi: the injection point has
become the apogee) light. Stdout: one line per band found, e.g.
  fig8: perigee below 185.2 km for launch azimuths 188 to 352 deg
  fig8: suborbital for launch azimuths 195 to 345 deg
then one line per file written. Writes PREFIX-fig8.png/.svg and PREFIX-fig9.png/.svg (--out
PREFIX, default "injection"; --format to choose).

Needs Debian's python3-matplotlib (hence /usr/bin/python3); uses the Agg backend, no display.
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
from matplotlib.ticker import MultipleLocator  # noqa: E402

sys.dont_write_bytecode = True  # importing the helper beside this script leaves no __pycache__
from figure_style import parse_formats, save, style_axes  # noqa: E402  (scripts/figures/figure_style.py)

COLUMNS = ("launch_azimuth_deg", "inertial_speed_km_s", "inertial_azimuth_deg", "inclination_deg",
           "perigee_altitude_km", "orbit")


def fail(message):
    sys.exit(f"fig8_fig9: {message}")


def number(text):
    return float(text) if text != "" else math.nan


def read_table(path):
    """The table's rows as dicts of floats (orbit as text), in file order."""
    if os.path.isdir(path):
        path = os.path.join(path, "injection-table.csv")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            missing = [c for c in COLUMNS if c not in (reader.fieldnames or [])]
            if missing:
                fail(f"{path}: no column {', '.join(missing)} (is it ascent's injection-table.csv?)")
            rows = []
            for line, row in enumerate(reader, start=2):
                try:
                    rows.append({k: (row[k] if k == "orbit" else number(row[k])) for k in COLUMNS})
                except ValueError as e:
                    fail(f"{path}:{line}: {e}")
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if len(rows) < 2:
        fail(f"{path}: {len(rows)} row(s); give launch_site.azimuth a list or a range to draw a curve")
    return rows


def bands(rows, test):
    """The runs of consecutive rows (in launch-azimuth order) for which test(row) holds."""
    out, start, last = [], None, None
    for row in rows:
        if test(row):
            start = row if start is None else start
            last = row
        elif start is not None:
            out.append((start["launch_azimuth_deg"], last["launch_azimuth_deg"]))
            start = None
    if start is not None:
        out.append((start["launch_azimuth_deg"], last["launch_azimuth_deg"]))
    return out


def shade(ax, low_perigee, suborbital, perigee_km):
    for k, (lo, hi) in enumerate(low_perigee):
        ax.axvspan(lo, hi, color="#fde2c4", zorder=0,
                   label=f"perigee below {perigee_km:g} km" if k == 0 else None)
    for k, (lo, hi) in enumerate(suborbital):
        ax.axvspan(lo, hi, color="#f4a582", zorder=0, label="suborbital" if k == 0 else None)


def draw_fig8(rows, low_perigee, suborbital, perigee_km, title):
    fig, ax = plt.subplots(figsize=(8.5, 6.2))
    a0 = [r["launch_azimuth_deg"] for r in rows]
    shade(ax, low_perigee, suborbital, perigee_km)
    # The azimuth wraps from 360 to 0 deg: no line across the jump.
    azimuth = [r["inertial_azimuth_deg"] for r in rows]
    azimuth = [math.nan if k and abs(a - azimuth[k - 1]) > 180 else a for k, a in enumerate(azimuth)]
    ax.plot(a0, azimuth, color="#1f77b4", linewidth=1.6,
            label="injection azimuth a (inertial)", zorder=3)
    ax.plot(a0, [r["inclination_deg"] for r in rows], color="#d62728", linewidth=1.6,
            label="orbit inclination i", zorder=3)
    ax.plot(a0, a0, color="#999999", linewidth=0.8, linestyle=(0, (4, 3)), label="a = a0", zorder=2)
    ax.set_xlabel("Launch azimuth a0 (deg, from north through east)", fontsize=10)
    ax.set_ylabel("Angle (deg)", fontsize=10)
    if max(a0) - min(a0) >= 90:
        ax.xaxis.set_major_locator(MultipleLocator(45))
        ax.yaxis.set_major_locator(MultipleLocator(45))
    style_axes(ax)
    ax.legend(fontsize=8, loc="upper left", framealpha=0.95)
    fig.suptitle(f"{title}, Fig. 8", fontsize=12, fontweight="bold")
    ax.set_title("Injection azimuth and orbit inclination against launch azimuth (Eq. 25-26)",
                 fontsize=9, color="#333333")
    fig.tight_layout()
    return fig


def draw_fig9(rows, perigee_km, title):
    fig, ax = plt.subplots(figsize=(8.5, 6.2))
    # The curve is double-valued in i (a0 and 180 - a0 give the same inclination); drawn in
    # launch-azimuth order it traces both branches, coloured by whether the orbit holds.
    colours = {"closed": "#2ca02c", "suborbital": "#d62728", "escape": "#9467bd"}
    for kind, colour in colours.items():
        pts = [(r["inclination_deg"], r["inertial_speed_km_s"]) for r in rows if r["orbit"] == kind]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], linestyle="none", marker="o",
                    markersize=3, color=colour, label=f"{kind} orbit", zorder=3)
    ax.plot([r["inclination_deg"] for r in rows], [r["inertial_speed_km_s"] for r in rows],
            color="#888888", linewidth=0.8, zorder=2)
    low = [(r["inclination_deg"], r["inertial_speed_km_s"]) for r in rows
           if r["orbit"] == "closed" and r["perigee_altitude_km"] < perigee_km - 1e-6]
    if low:
        ax.plot([p[0] for p in low], [p[1] for p in low], linestyle="none", marker="o", markersize=6,
                markerfacecolor="none", markeredgecolor="#ff7f0e", zorder=4,
                label=f"perigee below {perigee_km:g} km")
    ax.set_xlabel("Orbit inclination i (deg)", fontsize=10)
    ax.set_ylabel("Inertial injection speed v (km/s)", fontsize=10)
    style_axes(ax)
    ax.legend(fontsize=8, loc="best", framealpha=0.95)
    fig.suptitle(f"{title}, Fig. 9", fontsize=12, fontweight="bold")
    ax.set_title("Inertial injection speed against orbit inclination (Eq. 25-26)", fontsize=9,
                 color="#333333")
    fig.tight_layout()
    return fig


def main(argv=None):
    parser = argparse.ArgumentParser(prog="fig8_fig9.py", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("table", metavar="INJECTION_TABLE",
                        help="injection-table.csv, or the output folder holding one")
    parser.add_argument("--out", default="injection", metavar="PREFIX",
                        help="output path prefix; writes PREFIX-fig8.* and PREFIX-fig9.*")
    parser.add_argument("--perigee-altitude", type=float, default=185.2, metavar="KM",
                        help="shade launch azimuths whose perigee lies below this; default 185.2")
    parser.add_argument("--format", default="png,svg", help="comma-separated formats; default png,svg")
    parser.add_argument("--title", default="RALLY 6 (reproduced by ascent)", help="figure title prefix")
    parser.add_argument("--dpi", type=int, default=150, help="raster resolution; default 150")
    args = parser.parse_args(argv)
    formats = parse_formats(parser, args.format)

    rows = sorted(read_table(args.table), key=lambda r: r["launch_azimuth_deg"])
    # Within a micrometre: the perigee of the rows that keep the injection point is the injection
    # altitude itself, to rounding.
    low = bands(rows, lambda r: r["orbit"] != "escape"
                and r["perigee_altitude_km"] < args.perigee_altitude - 1e-6)
    sub = bands(rows, lambda r: r["orbit"] == "suborbital")
    for lo, hi in low:
        print(f"fig8: perigee below {args.perigee_altitude:g} km for launch azimuths {lo:g} to {hi:g} deg")
    for lo, hi in sub:
        print(f"fig8: suborbital for launch azimuths {lo:g} to {hi:g} deg")

    out_dir = os.path.dirname(args.out)
    if out_dir:
        os.makedirs(out_dir, exist_ok=True)
    written = save(draw_fig8(rows, low, sub, args.perigee_altitude, args.title), f"{args.out}-fig8",
                   formats, args.dpi)
    written += save(draw_fig9(rows, args.perigee_altitude, args.title), f"{args.out}-fig9", formats,
                    args.dpi)
    for path in written:
        print(f"fig8_fig9: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
