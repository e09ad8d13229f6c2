#!/usr/bin/python3
"""Reproduce Fig. 7 of the RALLY 6 report: altitude against speed at orbit injection.

The report flies three converged runs of the example rocket (Appendix D: Run 1 = Problem 1,
Run 2 = Problem 2, Run 3), plots their injection altitude against injection speed (x-marks),
and interpolates to 100 nmi = 185.2 km (o-mark), reading v' ~ 7.833 km/s in the stationary-Earth
model. This script does the same from ascent's outputs.

Inputs (positional, in run order; labels default to "Run 1", "Run 2", ...):
  - a `summary.json` written by `ascent solve`, or the output folder holding one; its keys
    `final.speed_km_s` and `final.altitude_km` are the run's injection point;
  - or, with --ascent PATH-TO-BINARY, a mission file (*.yaml): the script runs
    `ascent solve MISSION --out DIR --format json` into a temporary folder (kept with --keep).
  With --ascent and no inputs, the three shipped missions are solved:
    missions/rally6/problem-1.yaml, missions/rally6/problem-2.yaml, missions/rally6/run-3.yaml

Interpolation, at --altitude (default 185.2 km), over the runs sorted by altitude:
  linear     piecewise-linear speed in altitude between the two runs that bracket it
             (extrapolated from the nearest two, with a warning, if none do);
  quadratic  altitude as a quadratic in speed through the three runs nearest that altitude (the
             smooth curve drawn through the x-marks of Fig. 7), solved for the speed; of its two
             roots the one inside (or nearest) the runs' speed span.
  A third estimate, speed as a quadratic in altitude through the same three runs, is printed as
  a note: the spread of the three is the interpolation's own uncertainty.

Stdout, one line per run, then exactly one result line:
  fig7: Run 1 (rally6-problem-1): speed 8.4236 km/s, altitude 89.522 km
  fig7: speed at 185.2 km = X km/s (linear), Y km/s (quadratic)
  fig7: note: speed as a quadratic in altitude gives Z km/s

Writes PREFIX.png and PREFIX.svg (--out PREFIX, default fig7; --format to choose).

Examples:
  scripts/figures/fig7.py --ascent build/ascent --out out/fig7
  scripts/figures/fig7.py out/p1/summary.json out/p2/summary.json out/r3/summary.json
  scripts/figures/fig7.py --ascent build/ascent missions/rally6/problem-1.yaml \\
      missions/rally6/problem-2.yaml missions/rally6/run-3.yaml --keep out/fig7-runs

Needs Debian's python3-matplotlib (hence /usr/bin/python3); uses the Agg backend, no display.
"""

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

sys.dont_write_bytecode = True  # importing the helper beside this script leaves no __pycache__
from figure_style import parse_formats, save, style_axes  # noqa: E402  (scripts/figures/figure_style.py)

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT_MISSIONS = ["missions/rally6/problem-1.yaml", "missions/rally6/problem-2.yaml",
                    "missions/rally6/run-3.yaml"]
NMI_KM = 1.852
# The same colour cycle as scripts/plot/plot_trajectory.py, so Run k has one colour everywhere.
RUN_COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2",
               "#17becf", "#7f7f7f", "#bcbd22"]


def fail(message):
    sys.exit(f"fig7: {message}")


def solve(ascent, mission, out_dir):
    """Run `ascent solve` on one mission; returns the path of its summary.json."""
    cmd = [ascent, "solve", mission, "--out", out_dir, "--format", "json"]
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          check=False)
    if proc.returncode != 0:
        tail = "\n".join(proc.stderr.strip().splitlines()[-15:])
        fail(f"`{' '.join(cmd)}` exited with status {proc.returncode}:\n{tail}")
    return os.path.join(out_dir, "summary.json")


def read_point(path):
    """(mission name, speed km/s, altitude km) from a summary.json."""
    if os.path.isdir(path):
        path = os.path.join(path, "summary.json")
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    except ValueError as e:
        fail(f"{path}: not JSON: {e}")
    if data.get("status", "ok") != "ok":
        fail(f"{path}: status is '{data.get('status')}' ({data.get('reason', 'no reason')}); "
             "Fig. 7 needs converged runs")
    final = data.get("final")
    if not isinstance(final, dict):
        fail(f"{path}: no `final` object")
    values = []
    for key in ("speed_km_s", "altitude_km"):
        value = final.get(key)
        if not isinstance(value, (int, float)) or not math.isfinite(value):
            fail(f"{path}: final.{key} is {value!r}, expected a finite number")
        values.append(float(value))
    return data.get("mission") or os.path.basename(os.path.dirname(os.path.abspath(path))), \
        values[0], values[1]


def lagrange(xs, ys, x):
    """The polynomial through the points (xs, ys), evaluated at x."""
    total = 0.0
    for i, (xi, yi) in enumerate(zip(xs, ys)):
        term = yi
        for j, xj in enumerate(xs):
            if j != i:
                term *= (x - xj) / (xi - xj)
        total += term
    return total


def quadratic_coefficients(xs, ys):
    """a, b, c of y = a x^2 + b x + c through three points (divided differences)."""
    (x0, x1, x2), (y0, y1, y2) = xs, ys
    d01 = (y1 - y0) / (x1 - x0)
    d12 = (y2 - y1) / (x2 - x1)
    a = (d12 - d01) / (x2 - x0)
    b = d01 - a * (x0 + x1)
    c = y0 - a * x0 * x0 - b * x0
    return a, b, c


def interpolate_linear(points, altitude):
    """Speed at `altitude`, piecewise-linear in altitude; and whether it extrapolated."""
    pts = sorted(points, key=lambda p: p[1])  # (speed, altitude) by altitude
    for (v0, y0), (v1, y1) in zip(pts, pts[1:]):
        if y0 <= altitude <= y1 and y1 > y0:
            return v0 + (altitude - y0) / (y1 - y0) * (v1 - v0), False
    (v0, y0), (v1, y1) = pts[:2] if altitude < pts[0][1] else pts[-2:]
    return v0 + (altitude - y0) / (y1 - y0) * (v1 - v0), True


def nearest_three(points, altitude):
    return sorted(sorted(points, key=lambda p: abs(p[1] - altitude))[:3])


def interpolate_quadratic(points, altitude):
    """Speed where the quadratic altitude(speed) through the three nearest runs meets `altitude`.

    Returns (speed or None, (a, b, c)) for altitude = a v^2 + b v + c.
    """
    three = nearest_three(points, altitude)
    coeffs = quadratic_coefficients([p[0] for p in three], [p[1] for p in three])
    a, b, c = coeffs
    c -= altitude
    if abs(a) < 1e-300:
        roots = [-c / b] if b != 0.0 else []
    else:
        disc = b * b - 4.0 * a * c
        if disc < 0.0:
            return None, coeffs
        sq = math.sqrt(disc)
        q = -0.5 * (b + math.copysign(sq, b))  # the numerically stable pair
        roots = [q / a] + ([c / q] if q != 0.0 else [])
    lo, hi = min(p[0] for p in three), max(p[0] for p in three)
    return min(roots, key=lambda v: 0.0 if lo <= v <= hi else min(abs(v - lo), abs(v - hi))), \
        coeffs


def draw(runs, altitude, v_lin, v_quad, coeffs, prefix, formats, dpi, title):
    fig, ax = plt.subplots(figsize=(8.5, 6.2))
    speeds = [r["speed"] for r in runs]
    alts = [r["altitude"] for r in runs]
    span = max(speeds) - min(speeds) or 0.1
    v_lo, v_hi = min(speeds) - 0.12 * span, max(speeds) + 0.12 * span
    if v_quad is not None:
        v_lo, v_hi = min(v_lo, v_quad - 0.05 * span), max(v_hi, v_quad + 0.05 * span)

    if coeffs is not None and len(runs) >= 3:
        a, b, c = coeffs
        n = 200
        vs = [v_lo + (v_hi - v_lo) * k / n for k in range(n + 1)]
        ax.plot(vs, [a * v * v + b * v + c for v in vs], color="#444444", linewidth=1.2,
                label="quadratic altitude(speed) through the runs", zorder=2)
    by_alt = sorted(zip(speeds, alts), key=lambda p: p[1])
    ax.plot([p[0] for p in by_alt], [p[1] for p in by_alt], color="#888888", linewidth=1.0,
            linestyle=(0, (5, 3)), label="piecewise-linear", zorder=2)

    for k, run in enumerate(runs):
        colour = RUN_COLOURS[k % len(RUN_COLOURS)]
        ax.plot([run["speed"]], [run["altitude"]], linestyle="none", marker="x", markersize=10,
                markeredgewidth=2.2, color=colour, zorder=4,
                label=f"{run['label']} ({run['mission']}): "
                      f"{run['speed']:.4f} km/s, {run['altitude']:.2f} km")
        ax.annotate(run["label"], (run["speed"], run["altitude"]), xytext=(8, 6),
                    textcoords="offset points", fontsize=9, color=colour, fontweight="bold")

    ax.axhline(altitude, color="#555555", linestyle=":", linewidth=1.0, zorder=1)
    ax.text(0.99, altitude, f"{altitude:g} km ({altitude / NMI_KM:.4g} nmi) ",
            transform=ax.get_yaxis_transform(), va="bottom", ha="right", fontsize=8,
            color="#333333")
    if v_quad is not None:
        ax.axvline(v_quad, color="#555555", linestyle=":", linewidth=1.0, zorder=1)
        ax.plot([v_quad], [altitude], linestyle="none", marker="o", markersize=9,
                markerfacecolor="none", markeredgecolor="black", markeredgewidth=1.6, zorder=5,
                label=f"interpolated (quadratic): v' = {v_quad:.4f} km/s")
        ax.annotate(f"v' \u2248 {v_quad:.3f} km/s", (v_quad, altitude), xytext=(10, -22),
                    textcoords="offset points", fontsize=9, ha="left",
                    bbox=dict(boxstyle="round,pad=0.25", facecolor="white",
                              edgecolor="#999999"), zorder=6)
    ax.plot([v_lin], [altitude], linestyle="none", marker="s", markersize=5,
            markerfacecolor="none", markeredgecolor="#666666", markeredgewidth=1.2, zorder=5,
            label=f"interpolated (linear): {v_lin:.4f} km/s")

    ax.set_xlim(v_lo, v_hi)
    lo, hi = min(alts + [altitude]), max(alts + [altitude])
    pad = 0.1 * (hi - lo or 10.0)
    ax.set_ylim(lo - pad, hi + pad)
    ax.set_xlabel("Injection speed v' (km/s), stationary Earth", fontsize=10)
    ax.set_ylabel("Injection altitude (km)", fontsize=10)
    style_axes(ax)
    ax.legend(fontsize=8, loc="lower left", framealpha=0.95)
    fig.suptitle(title, fontsize=12, fontweight="bold")
    ax.set_title("Altitude vs. speed at orbit injection (\u03c8 = 0), the example rocket, "
                 "stationary Earth", fontsize=9, color="#333333")
    fig.tight_layout()
    return save(fig, prefix, formats, dpi)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="fig7.py", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("inputs", nargs="*", metavar="INPUT",
                        help="summary.json files or output folders, or with --ascent missions")
    parser.add_argument("--ascent", metavar="PATH-TO-BINARY",
                        help="the ascent binary; solves every *.yaml input (default: the three "
                             "shipped missions)")
    parser.add_argument("--label", action="append", default=[],
                        help="label of the next run (repeat); default Run 1, Run 2, ...")
    parser.add_argument("--altitude", type=float, default=100 * NMI_KM, metavar="KM",
                        help="altitude to interpolate at, km; default 185.2 (100 nmi)")
    parser.add_argument("--out", default="fig7", metavar="PREFIX",
                        help="output path prefix; default: %(default)s")
    parser.add_argument("--format", default="png,svg",
                        help="comma-separated image formats; default: %(default)s")
    parser.add_argument("--keep", metavar="DIR",
                        help="solve missions into DIR/run-N (kept) instead of a temporary folder")
    parser.add_argument("--title", default="RALLY 6, Fig. 7 (reproduced by ascent)",
                        help="figure title; default: %(default)s")
    parser.add_argument("--dpi", type=int, default=150, help="raster resolution; default 150")
    args = parser.parse_args(argv)

    formats = parse_formats(parser, args.format)
    inputs = args.inputs
    if not inputs:
        if not args.ascent:
            parser.error("give summary.json files, or --ascent to solve the shipped missions")
        inputs = [os.path.join(REPO, m) for m in DEFAULT_MISSIONS]
    if len(inputs) < 2:
        parser.error("need at least two runs to interpolate")
    if len(args.label) > len(inputs):
        parser.error(f"{len(args.label)} --label for {len(inputs)} runs")
    missions = [p for p in inputs if p.endswith((".yaml", ".yml"))]
    if missions and not args.ascent:
        parser.error(f"{missions[0]}: a mission needs --ascent PATH-TO-BINARY to be solved")
    if args.ascent and not os.access(args.ascent, os.X_OK):
        parser.error(f"--ascent {args.ascent}: not an executable file")

    work = None
    if missions:
        if args.keep:
            os.makedirs(args.keep, exist_ok=True)
            work = args.keep
        else:
            work = tempfile.mkdtemp(prefix="ascent-fig7-")
    runs = []
    try:
        for k, given in enumerate(inputs):
            if given.endswith((".yaml", ".yml")):
                out_dir = os.path.join(work, f"run-{k + 1}")
                if os.path.exists(out_dir):
                    shutil.rmtree(out_dir)
                print(f"fig7: solving {given}", file=sys.stderr)
                given = solve(args.ascent, given, out_dir)
            mission, speed, altitude = read_point(given)
            label = args.label[k] if k < len(args.label) else f"Run {k + 1}"
            runs.append({"label": label, "mission": mission, "speed": speed,
                         "altitude": altitude})
    finally:
        if work and not args.keep:
            shutil.rmtree(work, ignore_errors=True)

    points = [(r["speed"], r["altitude"]) for r in runs]
    if len({p[1] for p in points}) < len(points):
        fail("two runs reach the same altitude; the interpolation needs distinct altitudes")
    for run in runs:
        print(f"fig7: {run['label']} ({run['mission']}): speed {run['speed']:.4f} km/s, "
              f"altitude {run['altitude']:.3f} km")

    v_lin, extrapolated = interpolate_linear(points, args.altitude)
    if extrapolated:
        print(f"fig7: warning: no two runs bracket {args.altitude:g} km; the linear value is "
              "extrapolated", file=sys.stderr)
    v_quad, coeffs, v_quad_alt = None, None, None
    if len(points) >= 3:
        v_quad, coeffs = interpolate_quadratic(points, args.altitude)
        three = nearest_three(points, args.altitude)
        v_quad_alt = lagrange([p[1] for p in three], [p[0] for p in three], args.altitude)
    quad_text = f"{v_quad:.4f} km/s" if v_quad is not None else "n/a"
    print(f"fig7: speed at {args.altitude:g} km = {v_lin:.4f} km/s (linear), "
          f"{quad_text} (quadratic)")
    if v_quad_alt is not None:
        print(f"fig7: note: speed as a quadratic in altitude gives {v_quad_alt:.4f} km/s")

    out_dir = os.path.dirname(args.out)
    if out_dir:
        os.makedirs(out_dir, exist_ok=True)
    for path in draw(runs, args.altitude, v_lin, v_quad, coeffs, args.out, formats, args.dpi,
                     args.title):
        print(f"fig7: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
