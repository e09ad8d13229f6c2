#!/usr/bin/python3
"""The plots and the summary tell one story: check_events.py SOURCE_DIR RUN_DIR...

For each `ascent solve` output folder, the maxima plot_trajectory.py marks (its sensed
acceleration |T + L + D| / M / g0 computed from the trajectory.csv columns, and the
dynamic_pressure_pa column) are the largest rows; the summary's `events.max_acceleration` and
`events.max_dynamic_pressure` are the same quantities (spec "Launch site, injection and orbit":
|thrust + lift + drag| / M over g0 = 9.80665 m/s^2) located within the integrator's steps (spec
"Optimal ascent": not sampled at them). So the summary's value is at least the plotted one (to
rounding, 1e-9 relative: the CSV prints shortest round-trip doubles) and above it by no more than
the sampling error of a row spacing, well under 1 % on every shipped mission.
A summary without `events` is reported and skipped. Exits 1 on any mismatch.
"""

import json
import math
import os
import sys


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    sys.dont_write_bytecode = True  # leave no __pycache__ in the source tree
    sys.path.insert(0, os.path.join(sys.argv[1], "scripts", "plot"))
    import plot_trajectory  # noqa: E402  (found through the path just added)

    failed = 0
    for run_dir in sys.argv[2:]:
        run = plot_trajectory.Run(os.path.join(run_dir, "trajectory.csv"), run_dir)
        with open(os.path.join(run_dir, "summary.json"), encoding="utf-8") as f:
            events = json.load(f).get("events")
        if not isinstance(events, dict):
            print(f"skip {run_dir}: summary.json has no events")
            continue
        q = run.col["dynamic_pressure_pa"]
        checks = [("max_acceleration", "value_g", run.accel_g),
                  ("max_dynamic_pressure", "value_pa", q)]
        for event, key, series in checks:
            expected = events.get(event, {}).get(key)
            got = max(x for x in series if math.isfinite(x))
            if not isinstance(expected, (int, float)) or \
                    got - expected > 1e-9 * max(abs(expected), 1e-300) or \
                    expected - got > 1e-2 * max(abs(expected), 1e-300):
                failed += 1
                print(f"FAIL {run_dir}: plotted {event} {got!r}, summary says {expected!r}")
            else:
                print(f"ok   {run_dir}: {event} {got:.6g}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
