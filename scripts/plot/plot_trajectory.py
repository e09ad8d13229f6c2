#!/usr/bin/python3
"""Plot one or several ascent trajectories, overlaid.

Reads the `trajectory.csv` that `ascent solve` writes (give the file or the output folder that
holds it) and draws six panels:

  altitude against range, and against time: speed, flight-path angle, angle of attack,
  dynamic pressure, and sensed acceleration.

Stage boundaries (rows where the `stage` column changes; a boundary appears twice in the file,
once as the end of one stage and once as the start of the next) are drawn as vertical lines
on the time panels and as markers on the altitude-range panel, each with the name of the stage
that starts there. A boundary several runs share (same stage, same time) is drawn once, in
grey; one that only one run has is drawn in that run's colour.

The acceleration is the sensed (specific-force) acceleration, gravity excluded:

    a = sqrt((T cos(alpha) - D)^2 + (T sin(alpha) + L)^2) / M / g0,   g0 = 9.80665 m/s^2

with T, D, L, alpha and M the `thrust_n`, `drag_n`, `lift_n`, `alpha_rad` and `mass_kg`
columns: |thrust + lift + drag| / M, as the summary's `events.max_acceleration` defines it
(an empty drag or lift, undefined in vacuum, counts as zero).
Angles are shown in degrees, dynamic pressure in kPa.

A 3-D trajectory (flight: rotating_earth; its file has the latitude_deg and longitude_deg
columns) adds a seventh panel, the ground track: latitude against longitude, the launch site
marked with a star and each stage start with a circle and the stage's name. Planar files keep
their six panels.

Outputs, for each format in --format (default png and svg):

  PREFIX.png, PREFIX.svg       one figure with all six panels (always written)
  with --separate, also one figure per panel:
  PREFIX-altitude-range, PREFIX-speed, PREFIX-flight-path-angle, PREFIX-angle-of-attack,
  PREFIX-dynamic-pressure, PREFIX-acceleration   (.png, .svg)
  and, for 3-D trajectories, PREFIX-ground-track

Each run's legend label is --label (in the order of the runs), else the name of the folder
holding its trajectory.csv. The title names the mission(s), read from the `summary.json` next
to each trajectory.csv when there is one. The paths written are printed on stdout.

Examples:

  ascent solve missions/rally6/problem-1.yaml --out out/p1
  scripts/plot/plot_trajectory.py out/p1 --out out/p1/plots/trajectory

  scripts/plot/plot_trajectory.py out/p1 out/p2 out/r3 \\
      --label "Run 1" --label "Run 2" --label "Run 3" --out runs --separate

Needs Debian's python3-matplotlib (hence /usr/bin/python3); uses the Agg backend, no display.
"""

import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import matplotlib.transforms as mtransforms  # noqa: E402
from matplotlib.ticker import AutoMinorLocator  # noqa: E402

G0 = 9.80665  # m/s^2, standard gravity
COLUMNS = ["stage", "time_s", "speed_km_s", "flight_path_angle_rad", "altitude_km", "range_km",
           "mass_kg", "alpha_rad", "thrust_n", "drag_n", "lift_n", "mach", "dynamic_pressure_pa"]
# One colour per run, in the order given; fig7.py uses the same cycle for Run 1, 2, 3.
RUN_COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2",
               "#17becf", "#7f7f7f", "#bcbd22"]
BOUNDARY_GREY = "#555555"
# The columns only a 3-D trajectory.csv has (after the planar ones), for the ground track.
GROUND_TRACK_COLUMNS = ["latitude_deg", "longitude_deg"]


class Run:
    """One trajectory: its columns as lists of floats (NaN where empty), and its stages."""

    def __init__(self, path, label):
        self.path = path
        self.label = label
        self.mission = None
        self.final = None
        self.stage = []
        self.col = {name: [] for name in COLUMNS[1:]}
        # 3-D only: latitude and longitude (deg), or None for a planar file.
        self.latitude = None
        self.longitude = None
        self._read()
        self._read_summary()
        self.accel_g = [sensed_acceleration_g(t, d, l, a, m) for t, d, l, a, m in zip(
            self.col["thrust_n"], self.col["drag_n"], self.col["lift_n"],
            self.col["alpha_rad"], self.col["mass_kg"])]
        # Stage starts: (time, index of the first row, name); the first stage starts at row 0.
        self.starts = []
        for i, name in enumerate(self.stage):
            if i == 0 or name != self.stage[i - 1]:
                self.starts.append((self.col["time_s"][i], i, name))

    def _read(self):
        with open(self.path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            try:
                header = next(reader)
            except StopIteration:
                sys.exit(f"plot_trajectory: {self.path}: empty file")
            if header[:len(COLUMNS)] != COLUMNS:
                sys.exit(f"plot_trajectory: {self.path}: header is\n  {','.join(header)}\n"
                         f"expected it to start with\n  {','.join(COLUMNS)}")
            track = [header.index(name) if name in header else None
                     for name in GROUND_TRACK_COLUMNS]
            if None not in track:
                self.latitude, self.longitude = [], []
            for lineno, row in enumerate(reader, start=2):
                if not row:
                    continue
                if len(row) < len(COLUMNS):
                    sys.exit(f"plot_trajectory: {self.path}:{lineno}: {len(row)} fields, "
                             f"expected at least {len(COLUMNS)}")
                self.stage.append(row[0])
                for name, text in zip(COLUMNS[1:], row[1:len(COLUMNS)]):
                    try:
                        self.col[name].append(float(text) if text.strip() else math.nan)
                    except ValueError:
                        sys.exit(f"plot_trajectory: {self.path}:{lineno}: column {name}: "
                                 f"'{text}' is not a number")
                if self.latitude is not None:
                    for name, k, out in zip(GROUND_TRACK_COLUMNS, track,
                                            (self.latitude, self.longitude)):
                        text = row[k] if k < len(row) else ""
                        try:
                            out.append(float(text) if text.strip() else math.nan)
                        except ValueError:
                            sys.exit(f"plot_trajectory: {self.path}:{lineno}: column {name}: "
                                     f"'{text}' is not a number")
        if not self.stage:
            sys.exit(f"plot_trajectory: {self.path}: no data rows")

    def _read_summary(self):
        summary = os.path.join(os.path.dirname(self.path), "summary.json")
        if not os.path.isfile(summary):
            return
        try:
            with open(summary, encoding="utf-8") as f:
                data = json.load(f)
        except (OSError, ValueError):
            return
        self.mission = data.get("mission")
        self.final = data.get("final")


def sensed_acceleration_g(thrust, drag, lift, alpha, mass):
    """|thrust + lift + drag| / M in g: along-velocity T cos(a) - D, normal T sin(a) + L.

    An aerodynamic force left empty (undefined where the density is zero) counts as zero."""
    drag = 0.0 if math.isnan(drag) else drag
    lift = 0.0 if math.isnan(lift) else lift
    along = thrust * math.cos(alpha) - drag
    normal = thrust * math.sin(alpha) + lift
    return math.hypot(along, normal) / mass / G0


# Each panel: file suffix, title, x data, y data, x label, y label.
def _time(run):
    return run.col["time_s"]


PANELS = [
    ("altitude-range", "Altitude against range",
     lambda r: r.col["range_km"], lambda r: r.col["altitude_km"], "Range (km)", "Altitude (km)"),
    ("speed", "Speed",
     _time, lambda r: r.col["speed_km_s"], "Time from launch (s)", "Speed (km/s)"),
    ("flight-path-angle", "Flight-path angle",
     _time, lambda r: [math.degrees(x) for x in r.col["flight_path_angle_rad"]],
     "Time from launch (s)", "Flight-path angle \u03c8 (deg)"),
    ("angle-of-attack", "Angle of attack",
     _time, lambda r: [math.degrees(x) for x in r.col["alpha_rad"]],
     "Time from launch (s)", "Angle of attack \u03b1 (deg)"),
    ("dynamic-pressure", "Dynamic pressure",
     _time, lambda r: [x / 1e3 for x in r.col["dynamic_pressure_pa"]],
     "Time from launch (s)", "Dynamic pressure q (kPa)"),
    ("acceleration", "Sensed acceleration (gravity excluded)",
     _time, lambda r: r.accel_g,
     "Time from launch (s)", "Sensed acceleration (g)\n|T + L + D| / M, excl. gravity"),
]


def distinct_boundaries(runs, colours):
    """Each distinct stage start (time, name) once, with its colour: grey when several runs have
    it, the run's own colour when only one run does. In time order."""
    owners = {}
    for run, colour in zip(runs, colours):
        for t, _, name in run.starts:
            key = (round(t, 9), name)
            owners.setdefault(key, []).append(colour)
    return [(t, name, cols[0] if len(cols) == 1 and len(runs) > 1 else BOUNDARY_GREY)
            for (t, name), cols in sorted(owners.items())]


def style_axes(ax, title, xlabel, ylabel):
    ax.set_title(title, fontsize=10, loc="left")
    ax.set_xlabel(xlabel, fontsize=9)
    ax.set_ylabel(ylabel, fontsize=9)
    ax.tick_params(labelsize=8)
    ax.xaxis.set_minor_locator(AutoMinorLocator())
    ax.yaxis.set_minor_locator(AutoMinorLocator())
    ax.grid(True, which="major", color="#cccccc", linewidth=0.6)
    ax.grid(True, which="minor", color="#eeeeee", linewidth=0.4)
    ax.set_axisbelow(True)


def mark_time_boundaries(ax, runs, colours):
    """Vertical lines at the stage starts, the starting stage's name beside each."""
    # Names go in a row along the top, inside the axes, just right of their line.
    text_tf = mtransforms.offset_copy(ax.get_xaxis_transform(), fig=ax.figure,
                                      x=2.5, y=-3, units="points")
    for t, name, colour in distinct_boundaries(runs, colours):
        if t > 0.0:
            ax.axvline(t, color=colour, linestyle=(0, (4, 3)), linewidth=0.8, zorder=1)
        ax.text(t, 1.0, name, transform=text_tf, rotation=90, ha="left", va="top",
                fontsize=7, color=colour, zorder=5,
                bbox=dict(boxstyle="square,pad=0.1", facecolor="white",
                          edgecolor="none", alpha=0.8))


def mark_range_boundaries(ax, runs, colours):
    """Markers where each stage starts on the altitude-range curves, with the stage names."""
    for run, colour in zip(runs, colours):
        xs = [run.col["range_km"][i] for _, i, _ in run.starts[1:]]
        ys = [run.col["altitude_km"][i] for _, i, _ in run.starts[1:]]
        ax.plot(xs, ys, linestyle="none", marker="o", markersize=4, markerfacecolor="white",
                markeredgecolor=colour, markeredgewidth=1.0, zorder=4)
    # Names on the lowest trajectory, below and right of its markers (the side away from the
    # other runs); a boundary close to the previous one lifts its label above that one's.
    run = min(runs, key=lambda r: max(r.col["altitude_km"]))
    x_span = max(max(r.col["range_km"]) for r in runs) or 1.0
    marks = [(run.col["range_km"][i], run.col["altitude_km"][i], name)
             for _, i, name in run.starts[1:]]
    offsets = [(8, -8)] * len(marks)
    for k in range(1, len(marks)):
        if abs(marks[k][0] - marks[k - 1][0]) < 0.06 * x_span and offsets[k - 1] == (8, -8):
            offsets[k - 1], offsets[k] = (8, -14), (8, -1)
    for (x, y, name), offset in zip(marks, offsets):
        ax.annotate(name, (x, y), xytext=offset, textcoords="offset points", fontsize=7,
                    ha="left", va="center", color=BOUNDARY_GREY,
                    bbox=dict(boxstyle="square,pad=0.1", facecolor="white",
                              edgecolor="none", alpha=0.8), zorder=5)


def unwrapped_track(run):
    """Longitude and latitude with a NaN break where the track crosses the antimeridian."""
    xs, ys = [], []
    for k, (lon, lat) in enumerate(zip(run.longitude, run.latitude)):
        if k > 0 and abs(lon - run.longitude[k - 1]) > 180.0:
            xs.append(math.nan)
            ys.append(math.nan)
        xs.append(lon)
        ys.append(lat)
    return xs, ys


GROUND_TRACK = ("ground-track", "Ground track (Earth-fixed)")


def draw_ground_track(ax, runs, colours):
    """Latitude against longitude of the 3-D runs: the pad a star, each stage start a circle
    with the starting stage's name."""
    for run, colour in zip(runs, colours):
        if run.latitude is None:
            continue
        xs, ys = unwrapped_track(run)
        ax.plot(xs, ys, color=colour, linewidth=1.4, label=run.label, zorder=3)
        ax.plot([run.longitude[0]], [run.latitude[0]], linestyle="none", marker="*",
                markersize=11, color=colour, markeredgecolor="black", markeredgewidth=0.5,
                zorder=5)
        for _, i, name in run.starts[1:]:
            ax.plot([run.longitude[i]], [run.latitude[i]], linestyle="none", marker="o",
                    markersize=4, markerfacecolor="white", markeredgecolor=colour,
                    markeredgewidth=1.0, zorder=4)
            ax.annotate(name, (run.longitude[i], run.latitude[i]), xytext=(6, -8),
                        textcoords="offset points", fontsize=7, ha="left", va="center",
                        color=BOUNDARY_GREY, bbox=dict(boxstyle="square,pad=0.1",
                                                       facecolor="white", edgecolor="none",
                                                       alpha=0.8), zorder=5)
    first = next(run for run in runs if run.latitude is not None)
    ax.annotate("launch site", (first.longitude[0], first.latitude[0]), xytext=(6, 8),
                textcoords="offset points", fontsize=7, ha="left", color=BOUNDARY_GREY)
    style_axes(ax, GROUND_TRACK[1], "Longitude (deg, east positive)", "Latitude (deg)")


HEAD_ROOM = 0.18  # fraction of the data's span added above it, for the stage names
EVENT_UNITS = {"dynamic-pressure": ("kPa", "{:.1f}"), "acceleration": ("g", "{:.2f}")}


def mark_maximum(ax, panel, runs, colours):
    """A marker at each run's maximum, its value and time in a legend placed clear of the data."""
    _, _, xdata, ydata, _, _ = panel
    handles, texts = [], []
    for run, colour in zip(runs, colours):
        xs, ys = xdata(run), ydata(run)
        finite = [k for k, y in enumerate(ys) if math.isfinite(y)]
        if not finite:
            continue
        k = max(finite, key=lambda j: ys[j])
        (handle,) = ax.plot([xs[k]], [ys[k]], linestyle="none", marker="v", markersize=6,
                            color=colour, zorder=4)
        handles.append(handle)
        prefix = f"{run.label}: " if len(runs) > 1 else ""
        unit, fmt = EVENT_UNITS[panel[0]]
        texts.append(f"{prefix}max {fmt.format(ys[k])} {unit} at {xs[k]:.4g} s "
                     f"({run.stage[k]})")
    if handles:
        # Below the band of stage names (the top HEAD_ROOM of the axes).
        ax.legend(handles, texts, loc="best", fontsize=7, framealpha=0.9, handletextpad=0.3,
                  borderpad=0.4, bbox_to_anchor=(0.0, 0.0, 1.0, 1.0 / (1.0 + HEAD_ROOM)))


def draw_panel(ax, panel, runs, colours):
    _, title, xdata, ydata, xlabel, ylabel = panel
    for run, colour in zip(runs, colours):
        ax.plot(xdata(run), ydata(run), color=colour, linewidth=1.4, label=run.label, zorder=3)
    style_axes(ax, title, xlabel, ylabel)
    if panel[0] == "altitude-range":
        mark_range_boundaries(ax, runs, colours)
        ax.set_xlim(left=0.0)
        ax.set_ylim(bottom=0.0)
    else:
        t_end = max(max(run.col["time_s"]) for run in runs)
        ax.set_xlim(0.0, t_end)
        mark_time_boundaries(ax, runs, colours)
    if panel[0] in ("dynamic-pressure", "acceleration", "speed"):
        ax.set_ylim(bottom=0.0)
    if panel[0] in EVENT_UNITS:
        mark_maximum(ax, panel, runs, colours)
    # Leave head room for the stage names along the top.
    if panel[0] != "altitude-range":
        lo, hi = ax.get_ylim()
        ax.set_ylim(lo, hi + HEAD_ROOM * (hi - lo))


def mission_title(runs, title):
    if title:
        return title
    names = []
    for run in runs:
        name = run.mission or run.label
        if name not in names:
            names.append(name)
    return "ascent trajectory \u2014 " + ", ".join(names)


def final_line(runs):
    """A subtitle with the final state of a single run, when its summary.json says it."""
    if len(runs) != 1 or not isinstance(runs[0].final, dict):
        return None
    f = runs[0].final
    parts = []
    for key, fmt in (("time_s", "t {:.6g} s"), ("speed_km_s", "v {:.4f} km/s"),
                     ("flight_path_angle_rad", "\u03c8 {:.3g} rad"),
                     ("altitude_km", "altitude {:.2f} km"), ("range_km", "range {:.1f} km"),
                     ("mass_kg", "mass {:.0f} kg")):
        if isinstance(f.get(key), (int, float)):
            parts.append(fmt.format(f[key]))
    return ("final: " + ", ".join(parts)) if parts else None


def save(fig, base, formats, dpi, written):
    for ext in formats:
        path = f"{base}.{ext}"
        fig.savefig(path, dpi=dpi, format=ext, metadata=None if ext != "svg" else {"Date": None})
        written.append(path)


def figure_legend(fig, runs, colours, y):
    handles = [plt.Line2D([], [], color=c, linewidth=1.8) for c in colours]
    fig.legend(handles, [run.label for run in runs], loc="upper center",
               bbox_to_anchor=(0.5, y), ncol=min(len(runs), 5), fontsize=9, frameon=False)


def plot(runs, prefix, formats, dpi, separate, title):
    colours = [RUN_COLOURS[i % len(RUN_COLOURS)] for i in range(len(runs))]
    title = mission_title(runs, title)
    subtitle = final_line(runs)
    written = []

    three_d = any(run.latitude is not None for run in runs)
    if three_d:
        fig, axes = plt.subplots(4, 2, figsize=(12, 16.5))
        draw_ground_track(axes.flat[len(PANELS)], runs, colours)
        axes.flat[len(PANELS) + 1].axis("off")
    else:
        fig, axes = plt.subplots(3, 2, figsize=(12, 12.5))
    for ax, panel in zip(axes.flat, PANELS):
        draw_panel(ax, panel, runs, colours)
    fig.suptitle(title, fontsize=13, fontweight="bold", y=0.985)
    top = 0.945
    if subtitle:
        fig.text(0.5, 0.962, subtitle, ha="center", fontsize=9, color="#333333")
    figure_legend(fig, runs, colours, 0.962 if not subtitle else 0.958)
    fig.tight_layout(rect=(0.0, 0.0, 1.0, top), h_pad=1.6, w_pad=2.0)
    save(fig, prefix, formats, dpi, written)
    plt.close(fig)

    if separate:
        for panel in PANELS:
            fig, ax = plt.subplots(figsize=(7.5, 5.2))
            draw_panel(ax, panel, runs, colours)
            ax.set_title(panel[1], fontsize=10, loc="left")
            fig.suptitle(title, fontsize=11, fontweight="bold")
            if panel[0] not in EVENT_UNITS:
                top = 1.0 if panel[0] == "altitude-range" else 1.0 / (1.0 + HEAD_ROOM)
                ax.legend(fontsize=8, loc="best", framealpha=0.9,
                          bbox_to_anchor=(0.0, 0.0, 1.0, top))
            fig.tight_layout()
            save(fig, f"{prefix}-{panel[0]}", formats, dpi, written)
            plt.close(fig)
        if three_d:
            fig, ax = plt.subplots(figsize=(7.5, 5.2))
            draw_ground_track(ax, runs, colours)
            fig.suptitle(title, fontsize=11, fontweight="bold")
            ax.legend(fontsize=8, loc="best", framealpha=0.9)
            fig.tight_layout()
            save(fig, f"{prefix}-{GROUND_TRACK[0]}", formats, dpi, written)
            plt.close(fig)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="plot_trajectory.py", description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", metavar="RUN",
                        help="a trajectory.csv, or an `ascent solve` output folder holding one")
    parser.add_argument("--label", action="append", default=[],
                        help="legend label of the next run (repeat, in the order of the runs); "
                             "default: the name of the folder holding its trajectory.csv")
    parser.add_argument("--out", default="trajectory", metavar="PREFIX",
                        help="output path prefix (folders are created); default: %(default)s")
    parser.add_argument("--format", default="png,svg",
                        help="comma-separated image formats; default: %(default)s")
    parser.add_argument("--separate", action="store_true",
                        help="also write one figure per panel, PREFIX-<panel>.<format>")
    parser.add_argument("--title", help="figure title; default: from the missions' names")
    parser.add_argument("--dpi", type=int, default=150, help="raster resolution; default 150")
    args = parser.parse_args(argv)

    if len(args.label) > len(args.runs):
        parser.error(f"{len(args.label)} --label for {len(args.runs)} runs")
    formats = [f.strip().lower() for f in args.format.split(",") if f.strip()]
    for f in formats:
        if f not in ("png", "svg", "pdf"):
            parser.error(f"--format: '{f}' is not one of png, svg, pdf")

    runs = []
    for k, given in enumerate(args.runs):
        path = os.path.join(given, "trajectory.csv") if os.path.isdir(given) else given
        if not os.path.isfile(path):
            parser.error(f"{given}: no such file (expected a trajectory.csv or a folder with one)")
        if k < len(args.label):
            label = args.label[k]
        else:
            label = os.path.basename(os.path.dirname(os.path.abspath(path))) or path
        runs.append(Run(path, label))

    out_dir = os.path.dirname(args.out)
    if out_dir:
        os.makedirs(out_dir, exist_ok=True)
    for path in plot(runs, args.out, formats, args.dpi, args.separate, args.title):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
