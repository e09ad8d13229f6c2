#!/usr/bin/env python3
"""The steering a guided burn flew, as a stage's open-loop `attitude` tables.

Reads a guided run's trajectory.csv (its body_x/y/z_eci columns, the unit thrust axis in ECI) and
prints, for one stage of motion, the YAML an open-loop twin of the mission flies instead of the
guidance: `duration` (the guided cutoff less the stage's start) and `attitude` pitch and heading
tables, one node per trajectory row of the stage. The angles invert the README's 3-D steering
formula b = cos(theta) (sin(beta) e + cos(beta) n) + sin(theta) u (u = r/|r|, e = z x u / |z x u|,
n = u x e, in ECI, where the local east and north are the same vectors as in the Earth-fixed frame):
theta = asin(b . u), beta = atan2(b . e, b . n), the heading unwrapped so it stays continuous.
Between nodes the twin interpolates linearly in stage time, as the guided law's linear tangent
between cycles does to first order, so the nominal twin flies close to, not exactly on, the guided
trajectory.

Usage: attitude_from_guided.py RUN_FOLDER/trajectory.csv --stage burn2
"""
import argparse
import csv
import math
import sys


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def pitch_heading(row):
    r = [float(row[k]) for k in ("x_eci_km", "y_eci_km", "z_eci_km")]
    b = unit([float(row[k]) for k in ("body_x_eci", "body_y_eci", "body_z_eci")])
    u = unit(r)
    e = unit(cross([0.0, 0.0, 1.0], u))
    n = cross(u, e)
    pitch = math.degrees(math.asin(max(-1.0, min(1.0, dot(b, u)))))
    heading = math.degrees(math.atan2(dot(b, e), dot(b, n)))
    return pitch, heading


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trajectory")
    parser.add_argument("--stage", required=True, help="the guided stage of motion's id")
    args = parser.parse_args()
    with open(args.trajectory, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["stage"] == args.stage]
    if not rows:
        sys.exit(f"{args.trajectory}: no rows of stage {args.stage}")
    start = float(rows[0]["time_s"])
    nodes = []
    for r in rows:
        t = float(r["time_s"]) - start
        if nodes and t <= nodes[-1][0]:
            continue  # a stage's repeated boundary row: node times must increase
        nodes.append((t, *pitch_heading(r)))
    # Unwrap the heading so a table never jumps by 360 deg between two nodes.
    for i in range(1, len(nodes)):
        t, p, h = nodes[i]
        while h - nodes[i - 1][2] > 180.0:
            h -= 360.0
        while h - nodes[i - 1][2] < -180.0:
            h += 360.0
        nodes[i] = (t, p, h)
    print(f"    duration: {nodes[-1][0]!r} s")
    print("    attitude:")
    print("      pitch:")
    for t, p, _ in nodes:
        print(f"        - [{t!r} s, {p!r} deg]")
    print("      heading:")
    for t, _, h in nodes:
        print(f"        - [{t!r} s, {h!r} deg]")


if __name__ == "__main__":
    main()
