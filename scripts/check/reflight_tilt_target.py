#!/usr/bin/python3
"""The tilt amplitude that the independent re-flight needs for psi = 0 at the end of the flight.

    reflight_tilt_target.py MISSION.yaml STAGE_ID GUESS1 GUESS2 [--tolerance RAD_S] [--rtol RTOL]

A secant on STAGE_ID's tilt amplitude (rad/s), each trial flown by scripts/check/reflight.py (the
contract's equations, scipy's DOP853, not src/physics), until two iterates differ by less than
--tolerance (default 1e-12 rad/s); the air-relative flight-path angle of the final state is the
goal, as the report's target (Eq. (18)'s C, PSSS = 0). It prints the amplitude to 17 digits and
the final psi. A reference for the converged amplitude of a 3-D target that does not come from
ascent itself (tests/regression/test_rotating_earth_targets.cpp). Under /usr/bin/python3
(python3-scipy, python3-ruamel.yaml). Exit 1 when the secant does not converge in 30 steps.
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reflight  # noqa: E402  (beside this file)


def final_psi(mission, stage_id, amplitude, rtol):
    for stage in mission["stages"]:
        if stage["id"] == stage_id:
            stage["tilt"]["amplitude"] = amplitude
    flight = reflight.Flight(mission)
    ends = flight.fly(rtol=rtol)
    return flight.describe(ends[-1])["flight_path_angle_rad"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mission")
    parser.add_argument("stage")
    parser.add_argument("guesses", nargs=2, type=float)
    parser.add_argument("--tolerance", type=float, default=1e-12)
    parser.add_argument("--rtol", type=float, default=1e-12)
    args = parser.parse_args()
    mission = reflight.read_mission(args.mission)
    if not any(s["id"] == args.stage and s["tilt"] is not None for s in mission["stages"]):
        sys.stderr.write(f"reflight_tilt_target: {args.mission}: no stage {args.stage!r} with a tilt window\n")
        return 2
    x0, x1 = args.guesses
    y0 = final_psi(mission, args.stage, x0, args.rtol)
    for _ in range(30):
        y1 = final_psi(mission, args.stage, x1, args.rtol)
        x2 = x1 - y1 * (x1 - x0) / (y1 - y0)
        print(f"amplitude {x1!r} rad/s: final psi {y1!r} rad")
        if abs(x2 - x1) < args.tolerance:
            psi = final_psi(mission, args.stage, x2, args.rtol)
            print(f"converged: amplitude {x2!r} rad/s, final psi {psi!r} rad")
            return 0
        x0, y0, x1 = x1, y1, x2
    sys.stderr.write("reflight_tilt_target: no convergence in 30 secant steps\n")
    return 1


if __name__ == "__main__":
    sys.exit(main())
