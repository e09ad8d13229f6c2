#!/usr/bin/python3
"""Plot one or two columns of an `ascent sweep` CSV: a histogram of one, a scatter of two.

Reads the CSV that `ascent sweep --out FILE.csv` writes (or - for standard input) and draws,
over the rows whose status is ok:

  --x COLUMN              a histogram of that column;
  --x COLUMN --y COLUMN   a scatter of the two (e.g. a Monte Carlo's perigee against its apogee).

The title names the file and counts the rows: how many were drawn, how many failed (a failed row
has no values to draw), and how many ok rows leave a drawn column empty. The histogram marks the
mean and the 0.135 % and 99.865 % points (numpy's linear percentiles, as `ascent stats` computes
them). Writes PREFIX.png and PREFIX.svg (--format to choose). Stdout: the title's counts, then
the paths written, one a line:
  plot_sweep: 1700 cases drawn, 5 failed

Examples:
  build/ascent sweep missions/rally6/problem-1.yaml --vary 'burn1.tilt.start=normal(10,0.3)' \\
      --samples 200 --seed 1 --out out/tilt-start.csv
  scripts/plot/plot_sweep.py out/tilt-start.csv --x final_altitude_km --out out/plots/altitude
  scripts/plot/plot_sweep.py out/tilt-start.csv --x burn1.tilt.start --y final_altitude_km \\
      --out out/plots/altitude-against-start

Needs Debian's python3-matplotlib (hence /usr/bin/python3); uses the Agg backend, no display.
Exit 2 for a file or a column it cannot use, with the reason on stderr.
"""

import argparse
import csv
import io
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402  (python3-numpy, which matplotlib needs)

sys.dont_write_bytecode = True  # importing the shared style leaves no __pycache__
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "figures"))
from figure_style import parse_formats, save, style_axes  # noqa: E402  (scripts/figures/figure_style.py)

COLOURS = ["#1f77b4", "#d62728", "#2ca02c"]  # the colour cycle of plot_trajectory.py


def fail(message):
    print(f"plot_sweep: {message}", file=sys.stderr)
    sys.exit(2)


def read_sweep(text, name, columns):
    """(ok rows' values per column, with None for an empty field; failed count; row count)."""
    reader = csv.DictReader(io.StringIO(text))
    header = reader.fieldnames or []
    if "status" not in header:
        fail(f"{name}: no 'status' column: expected the CSV of `ascent sweep`")
    for c in columns:
        if c not in header:
            fail(f"{name}: no column '{c}'; the columns are {', '.join(header)}")
    values = {c: [] for c in columns}
    failed = rows = 0
    for lineno, row in enumerate(reader, start=2):
        rows += 1
        if row["status"] != "ok":
            failed += 1
            continue
        for c in columns:
            field = row[c]
            try:
                x = float(field) if field != "" else None
            except ValueError:
                fail(f"{name}:{reader.line_num}: column '{c}' holds '{field}', expected a number")
            if x is not None and not math.isfinite(x):
                x = None
            values[c].append(x)
    return values, failed, rows


def title_of(name, drawn, failed, empty):
    title = f"{os.path.basename(name)}: {drawn} case{'s' if drawn != 1 else ''} drawn, {failed} failed"
    if empty:
        title += f", {empty} ok without a value"
    return title


def histogram(ax, xs, column):
    data = np.array(xs)
    ax.hist(data, bins=min(50, max(5, int(math.sqrt(len(data))))), color=COLOURS[0], alpha=0.85,
            edgecolor="white", linewidth=0.5)
    ax.axvline(data.mean(), color=COLOURS[1], linewidth=1.2, label=f"mean {data.mean():.7g}")
    for q, style in ((0.00135, "--"), (0.99865, "--")):
        p = np.quantile(data, q)
        ax.axvline(p, color=COLOURS[2], linewidth=1.0, linestyle=style,
                   label=f"p{q * 100:g} {p:.7g}")
    ax.set_xlabel(column, fontsize=9)
    ax.set_ylabel("cases", fontsize=9)
    ax.legend(fontsize=8, loc="best", framealpha=0.9)


def scatter(ax, xs, ys, x_column, y_column):
    ax.scatter(xs, ys, s=8, color=COLOURS[0], alpha=0.7, linewidths=0)
    ax.set_xlabel(x_column, fontsize=9)
    ax.set_ylabel(y_column, fontsize=9)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="plot_sweep.py", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input", metavar="FILE.csv", help="an `ascent sweep` CSV, or - for standard input")
    parser.add_argument("--x", required=True, metavar="COLUMN", help="the column to histogram, or the scatter's x")
    parser.add_argument("--y", metavar="COLUMN", help="the scatter's y (none: a histogram of --x)")
    parser.add_argument("--out", required=True, metavar="PREFIX", help="writes PREFIX.png, PREFIX.svg")
    parser.add_argument("--format", default="png,svg", help="comma-separated: png, svg, pdf")
    parser.add_argument("--dpi", type=int, default=150, help="raster resolution; default 150")
    args = parser.parse_args(argv)
    formats = parse_formats(parser, args.format)
    if args.input == "-":
        text, name = sys.stdin.read(), "<stdin>"
    else:
        try:
            with open(args.input, encoding="utf-8", newline="") as f:
                text, name = f.read(), args.input
        except OSError as e:
            fail(f"{args.input}: {e.strerror}")
    columns = [args.x] + ([args.y] if args.y else [])
    values, failed, rows = read_sweep(text, name, columns)
    # A case is drawn when every drawn column has a value.
    points = [p for p in zip(*(values[c] for c in columns)) if all(v is not None for v in p)]
    ok = rows - failed
    if not points:
        fail(f"{name}: no ok row has a value in {' and '.join(columns)} ({ok} ok, {failed} failed)")
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    if args.y:
        scatter(ax, [p[0] for p in points], [p[1] for p in points], args.x, args.y)
    else:
        histogram(ax, [p[0] for p in points], args.x)
    style_axes(ax)
    title = title_of(name, len(points), failed, ok - len(points))
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    parent = os.path.dirname(args.out)
    if parent:
        os.makedirs(parent, exist_ok=True)
    print(f"plot_sweep: {title.split(': ', 1)[1]}")
    for path in save(fig, args.out, formats, args.dpi):
        print(path)


if __name__ == "__main__":
    main()
