#!/usr/bin/python3
"""An independent re-flight of a 3-D mission (flight: rotating_earth), for checking `ascent`.

Written from the contract (shared spec "3-D flight over a rotating Earth", "More models") and the
README's section of the same name, not from src/physics: a second implementation of the equations
of motion, the steering and the orbit elements, integrated by scipy's DOP853 at rtol 1e-12, stage
by stage and restarted at every attitude node (the steering has kinks there). Run it under Debian's
/usr/bin/python3 (python3-scipy, python3-ruamel.yaml; scripts/setup.sh installs them).

    reflight.py MISSION.yaml [--summary SUMMARY.json] [--orbit A_KM,E,I_DEG,RAAN_DEG,ARGP_DEG]
                [--tolerance REL] [--orbit-tolerance A_KM,E,DEG] [--rtol RTOL]
                [--budget-tolerance M_S]

MISSION.yaml is best the `mission-resolved.yaml` that `ascent solve` writes (every default filled
in, every optimised value applied), but any mission file in the subset flies.

It prints the final time, mass and inertial state and the orbit elements (a, e, i, RAAN, argument
of perigee, true anomaly) of the final inertial state. Then:

  --summary  compares with summary.json of the same flight: every stage end and the final state
             (time, mass, altitude, latitude, longitude, air-relative speed, flight-path angle and
             heading, inertial speed, range, crossrange), and the ECI position and velocity
             rebuilt from those keys; with trajectory.csv beside summary.json also the ECI state of
             its last row (printed to the full double). A state agrees when every relative
             difference is within --tolerance (default 1e-6: |dr|/|r|, |dv|/|v|, |dm|/m; angles
             and times in absolute terms below). Exit 1 when one does not.
  --orbit    checks the final elements against the given ones, within --orbit-tolerance (default
             1 km on a, 1e-4 on e, 0.01 deg on i, RAAN and argument of perigee; the angle
             residuals wrapped to (-180, 180]); exit 1 when one does not hold.

Exit 1 also when the flight fails physically (below the ground, the integrator gives up); exit 2
for a usage error, a mission whose mass runs out (an input error for ascent too) or one outside
the subset, saying which feature. The subset: the
rotating_earth model over a spherical Earth (j2 0), any rotation rate; atmospheres rally6 (Table 1
as the reference page /work/shared/reference/rally6-appendix-d.md reads it, Eq. (15)), exponential
and vacuum, each with environment.density_scale; environment.wind and wind_scale (the steps are
not ended at the table's rows: DOP853's error control takes the kinks); aerodynamics rally6 (Eq. (10)-(12), the reference page's readings), constant and none;
stages of motion in the stage form (no vehicle block) with constant mass flow and Eq. (6) thrust
at any thrust ratio; steering by `attitude` tables and by the tilt windows of Eq. (18) in the
launch plane; the vertical rise until the first of the first tilt window, launch.pitch_over (by
time or by altitude, located as an event) and the first stage with attitude; launch at rest on
the pad. Not flown: the planar model, J2, the us1976 and table atmospheres and aerodynamics,
guidance, a vehicle block, targets and optimize blocks (fly the resolved
mission instead).

Beside the state it integrates the loss budget of the contract ("the loss budget in 3-D gains
rotation_km_s"): ideal (T_vac/M), back pressure ((T_vac - T)/M), steering (T (1 - cos a)/M), drag
(D/M), gravity (-v_rel/|v_rel| . g) and rotation (v_rel/|v_rel| . (omega x (omega x r))), and prints
how far ideal minus the losses misses the air-relative speed (the closure). --summary compares
the losses with summary.json's `budget` too, within --budget-tolerance (default 1e-3 m/s).
"""

import argparse
import csv
import json
import math
import os
import re
import sys

try:
    import numpy as np
    from scipy.integrate import solve_ivp
    from ruamel.yaml import YAML
except ImportError as error:  # scripts/setup.sh installs python3-scipy and python3-ruamel.yaml
    sys.stderr.write(f"reflight: {error}; run it under /usr/bin/python3 (Debian's python3-scipy, "
                     "python3-ruamel.yaml; scripts/setup.sh installs them)\n")
    sys.exit(2)


class Unflyable(Exception):
    """A mission (or a feature of it) outside the re-flight's subset, or malformed."""


# ----------------------------------------------------------------------------------------------
# Quantities: a bare number in SI, or "<number> <unit>" with the contract's exact factors.
DEG = math.pi / 180.0
UNITS = {
    "mass": {"kg": 1.0, "g": 1e-3, "t": 1000.0, "lb": 0.45359237},
    "length": {"m": 1.0, "km": 1000.0, "ft": 0.3048, "nmi": 1852.0},
    "time": {"s": 1.0, "min": 60.0},
    "force": {"N": 1.0, "kN": 1000.0, "lbf": 4.4482216152605, "klbf": 4448.2216152605},
    "angle": {"rad": 1.0, "deg": DEG},
    "rate": {"rad/s": 1.0, "deg/s": DEG},
    "flow": {"kg/s": 1.0, "lb/s": 0.45359237},
    "speed": {"m/s": 1.0, "km/s": 1000.0, "ft/s": 0.3048},
    "pressure": {"Pa": 1.0, "kPa": 1000.0},
    "density": {"kg/m^3": 1.0},
    "mu": {"m^3/s^2": 1.0, "km^3/s^2": 1e9},
    "number": {},
}
QUANTITY = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(\S*)\s*$")


def quantity(value, kind, where):
    if isinstance(value, bool):
        raise Unflyable(f"{where}: found {value!r}, expected a quantity")
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        match = QUANTITY.match(value)
        if match:
            number, unit = match.groups()
            if unit == "":
                return float(number)
            factors = UNITS[kind]
            if unit in factors:
                return float(number) * factors[unit]
            raise Unflyable(f"{where}: unit {unit!r} is not a {kind} unit ({', '.join(factors)})")
    raise Unflyable(f"{where}: found {value!r}, expected a quantity of kind {kind}")


# ----------------------------------------------------------------------------------------------
# The mission, read into plain numbers (SI).
DEFAULTS = {
    "gravitational_parameter": 3.986012e14,
    "earth_radius": 6.378145e6,
    "sea_level_pressure": 101325.0,
    "rotation_rate": 7.292116e-5,
}


PROBLEMS = []  # what read_mission found outside the subset; all are reported at once


def unsupported(what):
    PROBLEMS.append(what)


def read_table(nodes, where):
    if not isinstance(nodes, list) or len(nodes) < 2:
        raise Unflyable(f"{where}: expected a list of at least two [time, angle] nodes")
    times, angles = [], []
    for n, node in enumerate(nodes, 1):
        if not isinstance(node, list) or len(node) != 2:
            raise Unflyable(f"{where}.{n}: expected [time, angle]")
        times.append(quantity(node[0], "time", f"{where}.{n}"))
        angles.append(quantity(node[1], "angle", f"{where}.{n}"))
    if any(b <= a for a, b in zip(times, times[1:])) or times[0] < 0:
        raise Unflyable(f"{where}: node times must be >= 0 and strictly increasing")
    return times, angles


def read_mission(path):
    yaml = YAML(typ="safe")  # YAML 1.2 core schema, as the contract reads missions
    with open(path, encoding="utf-8") as stream:
        doc = yaml.load(stream)
    if not isinstance(doc, dict):
        raise Unflyable(f"{path}: not a mission (a mapping expected)")
    for key in ("vehicle", "targets", "optimize", "capability"):
        if doc.get(key):
            unsupported(f"a `{key}` block (fly the mission-resolved.yaml that `ascent solve` writes)")
    flight = doc.get("flight") or {}
    if flight.get("model", "planar") != "rotating_earth":
        raise Unflyable(f"outside the re-flight's subset: flight model {flight.get('model', 'planar')!r} "
                        "(only rotating_earth)")
    if doc.get("guidance"):
        unsupported("a `guidance` block")
    pitch_over = None
    raw_pitch_over = (doc.get("launch") or {}).get("pitch_over")
    if raw_pitch_over is not None:
        pitch_over = {"angle": quantity(raw_pitch_over["flight_path_angle"], "angle", "launch.pitch_over.flight_path_angle"),
                      "time": None, "altitude": None}
        if raw_pitch_over.get("time") is not None:
            pitch_over["time"] = quantity(raw_pitch_over["time"], "time", "launch.pitch_over.time")
        else:
            pitch_over["altitude"] = quantity(raw_pitch_over["altitude"], "length", "launch.pitch_over.altitude")

    env = dict(DEFAULTS)
    raw_env = doc.get("environment") or {}
    kinds = {"gravitational_parameter": "mu", "earth_radius": "length", "sea_level_pressure": "pressure",
             "rotation_rate": "rate"}
    for key, kind in kinds.items():
        if key in raw_env:
            env[key] = quantity(raw_env[key], kind, f"environment.{key}")
    if float(raw_env.get("j2", 0) or 0) != 0.0:
        unsupported("environment.j2 other than 0 (a spherical gravity field only)")

    atmosphere = raw_env.get("atmosphere", "rally6")
    env["rally6_atmosphere"] = atmosphere == "rally6"
    env["rho0"], env["scale_height"] = None, None
    if atmosphere == "rally6":
        pass
    elif atmosphere == "vacuum":
        env["rho0"], env["scale_height"] = 0.0, None
    elif isinstance(atmosphere, dict) and atmosphere.get("model") == "exponential":
        env["rho0"] = quantity(atmosphere["density"], "density", "environment.atmosphere.density")
        env["scale_height"] = quantity(atmosphere["scale_height"], "length", "environment.atmosphere.scale_height")
    else:
        name = atmosphere.get("model") if isinstance(atmosphere, dict) else atmosphere
        unsupported(f"atmosphere {name!r} (only exponential and vacuum)")
    # The contract's dispersions: the density multiplied (p and c unchanged), and a wind table of
    # [altitude, speed, the azimuth it blows FROM], speed and azimuth linear in altitude between
    # rows, the first row's below it, none above the last, times wind_scale.
    env["density_scale"] = float(raw_env.get("density_scale", 1))
    env["wind"] = []
    if raw_env.get("wind") is not None:
        for k, row in enumerate(raw_env["wind"]["table"]):
            where = f"environment.wind.table.{k + 1}"
            env["wind"].append((quantity(row[0], "length", where), quantity(row[1], "speed", where),
                                quantity(row[2], "angle", where)))
    env["wind_scale"] = float(raw_env.get("wind_scale", 1))

    aero = raw_env.get("aerodynamics", "rally6")
    env["rally6_aerodynamics"] = aero == "rally6"
    env["cd"], env["cdl"], env["lift_slope"] = 0.0, 0.0, 0.0
    if aero in ("rally6", "none"):
        pass
    elif isinstance(aero, dict) and aero.get("model") == "constant":
        env["cd"] = float(aero["drag_coefficient"])
        env["lift_slope"] = float(aero.get("lift_slope", 0) or 0)
    else:
        name = aero.get("model") if isinstance(aero, dict) else aero
        unsupported(f"aerodynamics {name!r} (only constant and none)")

    site = doc.get("launch_site")
    if not isinstance(site, dict):
        raise Unflyable("launch_site is required in 3-D")
    if site.get("rotation_stage") is not None:
        raise Unflyable("launch_site.rotation_stage is an input error in 3-D")
    launch = {
        "latitude": quantity(site["latitude"], "angle", "launch_site.latitude"),
        "longitude": quantity(site.get("longitude", 0), "angle", "launch_site.longitude"),
        "azimuth": quantity(site["azimuth"], "angle", "launch_site.azimuth"),
    }

    stages = []
    for n, raw in enumerate(doc.get("stages") or [], 1):
        sid = raw.get("id", f"stage {n}")
        where = f"stages.{sid}"
        if raw.get("vehicle_stage") is not None or raw.get("drop") is not None:
            unsupported(f"{where}: the vehicle form")
        for key in ("thrust_scale", "isp_scale"):
            if raw.get(key) is not None and float(raw[key]) != 1.0:
                unsupported(f"{where}.{key}")
        if PROBLEMS:
            continue  # reported below; the rest of this stage need not be readable
        stage = {
            "id": sid,
            "duration": quantity(raw["duration"], "time", f"{where}.duration"),
            "initial_mass": quantity(raw["initial_mass"], "mass", f"{where}.initial_mass"),
            "mass_flow": quantity(raw.get("mass_flow", 0), "flow", f"{where}.mass_flow"),
            "vacuum_thrust": quantity(raw.get("vacuum_thrust", 0), "force", f"{where}.vacuum_thrust"),
            "thrust_ratio": float(raw.get("thrust_ratio", 1)),
            "diameter": quantity(raw["diameter"], "length", f"{where}.diameter"),
            "pitch": None,
            "heading": None,
            "tilt": None,
        }
        tilt = raw.get("tilt")
        if tilt is not None:
            stage["tilt"] = {"amplitude": quantity(tilt["amplitude"], "rate", f"{where}.tilt.amplitude"),
                             "start": quantity(tilt["start"], "time", f"{where}.tilt.start"),
                             "duration": quantity(tilt["duration"], "time", f"{where}.tilt.duration")}
        attitude = raw.get("attitude")
        if attitude is not None:
            stage["pitch"] = read_table(attitude.get("pitch"), f"{where}.attitude.pitch")
            if attitude.get("heading") is not None:
                stage["heading"] = read_table(attitude["heading"], f"{where}.attitude.heading")
            else:
                stage["heading"] = ([0.0, 1.0], [launch["azimuth"]] * 2)
        stages.append(stage)
    if PROBLEMS:
        raise Unflyable("outside the re-flight's subset: " + "; ".join(PROBLEMS))
    if not stages:
        raise Unflyable("no stages")
    return {"name": doc.get("name", ""), "env": env, "launch": launch, "stages": stages, "pitch_over": pitch_over}


# ----------------------------------------------------------------------------------------------
# Geometry, as the contract defines it.
def unit(x):
    return x / np.linalg.norm(x)


def up_at(latitude, longitude):
    return np.array([math.cos(latitude) * math.cos(longitude), math.cos(latitude) * math.sin(longitude),
                     math.sin(latitude)])


def local_frame(r):
    """u = r/|r|, e = unit(z x u), n = u x e."""
    u = unit(r)
    e = unit(np.cross([0.0, 0.0, 1.0], u))
    n = np.cross(u, e)
    return u, e, n


def table_value(table, t):
    """Linear between nodes, constant outside them (angles as written, no wrapping)."""
    times, angles = table
    return float(np.interp(t, times, angles))


# The report's atmosphere, Table 1 as the reference page prints it (km, g/cm^3, 1/km, km, -, dyn/cm^2):
# y_f, y0, rho0, -2/(R + y0), H0, beta, p0. Layer i covers y_f(i-1) < y <= y_f(i), the first also
# y <= 0; vacuum above 140 km.
TABLE_1 = (
    (10, 10, 4.176e-4, -3.1308e-4, 6.4087, -2.0378e-1, 2.614e5),
    (25, 10, 4.176e-4, -3.1308e-4, 6.4087, 2.0064e-3, 2.614e5),
    (45, 25, 4.048e-5, -3.1235e-4, 6.4388, 6.994e-2, 2.534e4),
    (55, 55, 5.650e-7, -3.1099e-4, 7.8707, 2.4469e-3, 4.283e2),
    (85, 85, 9.193e-9, -3.0945e-4, 5.7235, -7.2257e-2, 5.02),
    (90, 85, 9.193e-9, -3.0945e-4, 5.7235, 1.7711e-3, 5.02),
    (100, 90, 3.842e-9, -3.0921e-4, 5.7323, 6.1446e-2, 2.098),
    (120, 100, 6.642e-10, -3.0873e-4, 6.3487, 2.6826e-1, 4.005e-1),
    (140, 120, 3.613e-11, -3.0778e-4, 10.7986, 2.3350e-1, 4.324e-2),
)


def rally6_atmosphere(h):
    """rho (kg/m^3), p (Pa) at altitude h (m): Eq. (15), H = H0 + beta (y - y0),
    p = p0 (H0/H)^(1/beta), rho = rho0 (H0/H)^((1 + beta)/beta) / (1 + c (y - y0)), c = -2/(R + y0)."""
    y = h / 1000.0
    for top, base, rho0, curvature, H0, beta, p0 in TABLE_1:
        if y > top:
            continue
        ratio = H0 / (H0 + beta * (y - base))
        p = p0 * ratio ** (1.0 / beta)
        rho = rho0 * ratio ** ((1.0 + beta) / beta) / (1.0 + curvature * (y - base))
        return rho * 1000.0, p / 10.0
    return 0.0, 0.0


def rally6_coefficients(mach):
    """C_D0, C_DL, dC_L/dalpha: Eq. (10)-(12) with the reference page's readings (4.6 in dC_L/dalpha,
    -0.2818 in C_DL above Mach 1.5); the lower branch owns each branch point."""
    a = mach - 1.14
    if mach <= 0.88889:
        cd0 = 0.25 + 0.3773 * math.exp(-16.6426 * a * a)
    elif mach <= 1.28:
        cd0 = 0.6273 - 30.902 * abs(a) ** 3.5
    else:
        cd0 = 0.17913 + 0.5318 / mach
    if mach <= 1.5:
        slope = 4.6 - 0.5 * math.cos(math.pi * mach / 1.1)
        cdl = 1.822 - 0.298 * math.cos(math.pi * mach / 1.086)
    else:
        slope = 0.8 + 6.0 / mach
        cdl = -0.2818 + 3.2727 / mach
    return cd0, cdl, slope


# The loss integrals carried beside r and v, in this order (m/s).
LOSSES = ("ideal", "back_pressure", "steering", "drag", "gravity", "rotation")


class Flight:
    def __init__(self, mission):
        self.m = mission
        env = mission["env"]
        self.env = env
        self.mu = env["gravitational_parameter"]
        self.R = env["earth_radius"]
        self.p_sl = env["sea_level_pressure"]
        self.omega = np.array([0.0, 0.0, env["rotation_rate"]])
        self.rho0, self.H = env["rho0"], env["scale_height"]
        self.wind_rows, self.wind_scale = env["wind"], env["wind_scale"]
        site = mission["launch"]
        self.u0 = up_at(site["latitude"], site["longitude"])
        _, e0, n0 = local_frame(self.u0)
        h0 = math.sin(site["azimuth"]) * e0 + math.cos(site["azimuth"]) * n0
        self.p_hat = np.cross(self.u0, h0)  # the launch plane's normal
        self.pitch_over = mission["pitch_over"]
        # The vertical rise ends at the first of: the first tilt window's start, the pitch-over,
        # the first stage with attitude (its start). rise_end = (stage index, stage time) of the
        # first tilt window or attitude stage; the pitch-over is flown as it comes.
        self.rise_end = None
        for i, s in enumerate(mission["stages"]):
            if s["pitch"] is not None:
                self.rise_end = (i, 0.0)
                break
            if s["tilt"] is not None:
                self.rise_end = (i, s["tilt"]["start"])
                break
        self.rising = True

    def atmosphere(self, h):
        """rho, p, speed of sound (c = sqrt(1.4 p / rho), Eq. (14); None in a vacuum). The
        contract's density_scale multiplies rho only: p and c are the model's."""
        if self.env["rally6_atmosphere"]:
            rho, p = rally6_atmosphere(h)
        elif self.rho0 == 0.0:
            rho, p = 0.0, 0.0
        else:
            decay = math.exp(-h / self.H)
            rho, p = self.rho0 * decay, self.p_sl * decay
        sound = math.sqrt(1.4 * p / rho) if rho > 0.0 else None
        return rho * self.env["density_scale"], p, sound

    def coefficients(self, mach):
        if self.env["rally6_aerodynamics"]:
            return rally6_coefficients(mach)
        return self.env["cd"], self.env["cdl"], self.env["lift_slope"]

    def vertical(self, index, tau):
        """Whether the body axis is still the local vertical at (stage index, stage time)."""
        if not self.rising:
            return False
        if self.rise_end is None:
            return True
        return (index, tau) <= self.rise_end

    def wind(self, r):
        """The wind's velocity at r: blowing FROM azimuth a, so toward a + 180 deg."""
        rows = self.wind_rows
        h = np.linalg.norm(r) - self.R
        if not rows or h > rows[-1][0]:
            return np.zeros(3)
        if h <= rows[0][0]:
            speed, azimuth = rows[0][1], rows[0][2]
        else:
            k = next(i for i in range(1, len(rows)) if h <= rows[i][0])
            f = (h - rows[k - 1][0]) / (rows[k][0] - rows[k - 1][0])
            speed = rows[k - 1][1] + f * (rows[k][1] - rows[k - 1][1])
            azimuth = rows[k - 1][2] + f * (rows[k][2] - rows[k - 1][2])
        _, e, n = local_frame(r)
        return -self.wind_scale * speed * (math.sin(azimuth) * e + math.cos(azimuth) * n)

    def body_axis(self, index, stage, tau, r, v_rel):
        u, e, n = local_frame(r)
        if stage["pitch"] is not None:
            theta = table_value(stage["pitch"], tau)
            beta = table_value(stage["heading"], tau)
            return math.cos(theta) * (math.sin(beta) * e + math.cos(beta) * n) + math.sin(theta) * u
        if self.vertical(index, tau):
            return u
        v_p = v_rel - np.dot(v_rel, self.p_hat) * self.p_hat
        norm = np.linalg.norm(v_p)
        if not norm > 0:
            return u
        along = v_p / norm
        alpha = 0.0
        tilt = stage["tilt"]
        if tilt is not None and tilt["start"] < tau <= tilt["start"] + tilt["duration"]:
            # Eq. (18): alpha = C (t - t0) [1 - (t - t0)/td] inside the window, in stage time.
            x = tau - tilt["start"]
            alpha = tilt["amplitude"] * x * (1.0 - x / tilt["duration"])
        return math.cos(alpha) * along - math.sin(alpha) * np.cross(self.p_hat, along)

    def forces(self, index, stage, tau, r, v):
        """Specific force (thrust, drag, lift over the mass), its pieces for the loss budget."""
        radius = np.linalg.norm(r)
        h = radius - self.R
        rho, p, sound = self.atmosphere(h)
        x = stage["thrust_ratio"]
        thrust = stage["vacuum_thrust"] * (1.0 - (x - 1.0) / x * p / self.p_sl)  # Eq. (6)
        mass = stage["initial_mass"] - stage["mass_flow"] * tau
        v_rel = v - np.cross(self.omega, r) - self.wind(r)
        b = self.body_axis(index, stage, tau, r, v_rel)
        force = thrust * b
        speed = np.linalg.norm(v_rel)
        drag, alpha = 0.0, 0.0
        if speed > 0.0:
            v_hat = v_rel / speed
            alpha = math.atan2(np.linalg.norm(np.cross(b, v_hat)), np.dot(b, v_hat))
            if rho > 0.0:
                q = 0.5 * rho * speed * speed
                S = math.pi * stage["diameter"] ** 2 / 4.0
                cd0, cdl, slope = self.coefficients(speed / sound)
                drag = (cd0 + cdl * alpha * alpha) * q * S
                force = force - drag * v_hat
                w = b - np.dot(b, v_hat) * v_hat
                if slope != 0.0 and np.linalg.norm(w) > 0.0:
                    force = force + slope * q * S * math.sin(alpha) * unit(w)
        else:
            v_hat = b  # on the pad the losses are taken along the axis the speed starts to grow in
        g = -self.mu * r / radius ** 3
        losses = np.array([
            stage["vacuum_thrust"] / mass,
            (stage["vacuum_thrust"] - thrust) / mass,
            thrust * (1.0 - math.cos(alpha)) / mass,
            drag / mass,
            -np.dot(v_hat, g),
            np.dot(v_hat, np.cross(self.omega, np.cross(self.omega, r))),
        ])
        return force / mass, g, losses

    def derivative(self, index, stage, t0):
        def f(t, y):
            r, v = y[:3], y[3:6]
            accel, g, losses = self.forces(index, stage, t - t0, r, v)
            return np.concatenate([v, g + accel, losses])

        return f

    def kick(self, y):
        """launch.pitch_over: v_rel <- |v_rel| (cos gamma d + sin gamma u), d = unit(p x u), r kept."""
        r, v = y[:3], y[3:6]
        spin = np.cross(self.omega, r)
        speed = np.linalg.norm(v - spin)
        u = unit(r)
        d = unit(np.cross(self.p_hat, u))
        gamma = self.pitch_over["angle"]
        y = y.copy()
        y[3:6] = speed * (math.cos(gamma) * d + math.sin(gamma) * u) + spin
        self.rising = False
        return y

    def fly(self, rtol=1e-12):
        site = self.m["launch"]
        r = self.R * up_at(site["latitude"], site["longitude"])
        v = np.cross(self.omega, r)  # at rest on the pad
        y = np.concatenate([r, v, np.zeros(len(LOSSES))])
        t = 0.0
        ends = []
        # m, m/s, m/s: 1e-12 relative of |r| ~ 6.6e6 m is ~7e-6 m
        atol = np.array([1e-6] * 3 + [1e-9] * 3 + [1e-9] * len(LOSSES))
        self.rising = True
        po = self.pitch_over
        for index, stage in enumerate(self.m["stages"]):
            duration = stage["duration"]
            mass_end = stage["initial_mass"] - stage["mass_flow"] * duration
            if mass_end <= 0.0:
                raise Unflyable(f"stage {stage['id']}: the mass runs out ({mass_end} kg at its end)")
            # Break points (the right-hand side is only C0 or jumps there): attitude nodes, the
            # tilt window's ends, the end of the vertical rise and a timed pitch-over.
            breaks = {0.0, duration}
            if stage["pitch"] is not None:
                for table in (stage["pitch"], stage["heading"]):
                    breaks.update(tn for tn in table[0] if 0.0 < tn < duration)
            if stage["tilt"] is not None:
                tilt = stage["tilt"]
                breaks.update(x for x in (tilt["start"], tilt["start"] + tilt["duration"]) if 0.0 < x < duration)
            if po is not None and po["time"] is not None and t < po["time"] < t + duration:
                breaks.add(po["time"] - t)
            breaks = sorted(breaks)
            f = self.derivative(index, stage, t)
            for a, b in zip(breaks, breaks[1:]):
                lo = t + a
                while True:
                    if self.rising and po is not None and po["time"] is not None and po["time"] <= lo:
                        y = self.kick(y)  # due at the start of this piece (time reached)
                    events = None
                    if self.rising and po is not None and po["altitude"] is not None:
                        if np.linalg.norm(y[:3]) - self.R >= po["altitude"]:
                            y = self.kick(y)
                        else:
                            def reached(tt, yy):
                                return np.linalg.norm(yy[:3]) - self.R - po["altitude"]
                            reached.terminal, reached.direction = True, 1.0
                            events = [reached]
                    sol = solve_ivp(f, (lo, t + b), y, method="DOP853", rtol=rtol, atol=atol, events=events)
                    if sol.status == -1:
                        raise RuntimeError(f"stage {stage['id']}: integration failed: {sol.message}")
                    y = sol.y[:, -1]
                    if np.linalg.norm(y[:3]) < self.R - 1.0:
                        raise RuntimeError(f"stage {stage['id']}: below the ground at t = {sol.t[-1]} s")
                    if sol.status == 1:  # the pitch-over altitude reached: kick there, go on
                        y = self.kick(sol.y_events[0][0])
                        lo = sol.t_events[0][0]
                        continue
                    break
                # A pitch-over timed at this break point (a tilt window's start, say) comes before
                # the end of the rise there, as in the planar model, whose psi is pi/2 up to it.
                if self.rising and po is not None and po["time"] is not None and po["time"] <= t + b:
                    y = self.kick(y)
                # The rise ends at the start of the first tilt window (or attitude stage).
                if self.rise_end is not None and (index, b) >= self.rise_end:
                    self.rising = False
            if self.rise_end is not None and index >= self.rise_end[0]:
                self.rising = False
            t += duration
            ends.append({"id": stage["id"], "time_s": t, "mass_kg": mass_end, "r": y[:3].copy(),
                         "v": y[3:6].copy(), "losses": dict(zip(LOSSES, y[6:])), "index": index})
        return ends

    # Reported quantities, as the contract defines them.
    def describe(self, end):
        r, v, t = end["r"], end["v"], end["time_s"]
        u, e, n = local_frame(r)
        v_rel = v - np.cross(self.omega, r) - self.wind(r)  # air-relative: the wind's too
        speed = np.linalg.norm(v_rel)
        horizontal = v_rel - np.dot(v_rel, u) * u
        psi = math.atan2(np.dot(u, v_rel), np.linalg.norm(np.cross(u, v_rel))) if speed > 0 else math.pi / 2
        heading = (math.degrees(math.atan2(np.dot(horizontal, e), np.dot(horizontal, n))) % 360.0
                   if np.linalg.norm(horizontal) > 0 else None)
        radius = np.linalg.norm(r)
        latitude = math.asin(r[2] / radius)
        longitude = math.atan2(r[1], r[0]) - self.omega[2] * t  # Earth-fixed
        longitude = math.degrees(math.atan2(math.sin(longitude), math.cos(longitude)))
        # Great-circle range over the surface, Earth-fixed: the pad's point against the vehicle's.
        lon_ef = math.radians(longitude)
        here = up_at(latitude, lon_ef)
        range_m = self.R * math.atan2(np.linalg.norm(np.cross(self.u0, here)), np.dot(self.u0, here))
        return {
            "time_s": t, "mass_kg": end["mass_kg"], "altitude_km": (radius - self.R) / 1000.0,
            "latitude_deg": math.degrees(latitude), "longitude_deg": longitude,
            "speed_km_s": speed / 1000.0, "flight_path_angle_rad": psi, "heading_deg": heading,
            "inertial_speed_km_s": np.linalg.norm(v) / 1000.0, "range_km": range_m / 1000.0,
            "crossrange_km": np.dot(r, self.p_hat) / 1000.0,
        }

    def state_from_summary(self, s):
        """The ECI r and v that summary.json's keys describe (the inverse of describe)."""
        t = s["time_s"]
        latitude = math.radians(s["latitude_deg"])
        longitude = math.radians(s["longitude_deg"]) + self.omega[2] * t  # inertial
        r = (self.R + s["altitude_km"] * 1000.0) * up_at(latitude, longitude)
        u, e, n = local_frame(r)
        psi = s["flight_path_angle_rad"]
        beta = math.radians(s["heading_deg"] if s["heading_deg"] is not None else 0.0)
        v_rel = s["speed_km_s"] * 1000.0 * (math.cos(psi) * (math.sin(beta) * e + math.cos(beta) * n)
                                            + math.sin(psi) * u)
        return r, v_rel + np.cross(self.omega, r) + self.wind(r)


def orbit_elements(r, v, mu):
    """a (m), e, i, RAAN, argument of perigee, true anomaly (deg, 0-360) from an inertial state."""
    radius, speed2 = np.linalg.norm(r), np.dot(v, v)
    h = np.cross(r, v)
    energy = speed2 / 2.0 - mu / radius
    a = -mu / (2.0 * energy) if energy != 0 else math.inf
    e_vec = ((speed2 - mu / radius) * r - np.dot(r, v) * v) / mu
    ecc = np.linalg.norm(e_vec)
    inc = math.degrees(math.acos(max(-1.0, min(1.0, h[2] / np.linalg.norm(h)))))
    node = np.cross([0.0, 0.0, 1.0], h)
    raan = argp = nu = None
    if np.linalg.norm(node) / np.linalg.norm(h) >= 1e-9:
        raan = math.degrees(math.atan2(node[1], node[0])) % 360.0
        if ecc >= 1e-9:
            # The angle from the node to the perigee, in the direction of motion.
            argp = math.degrees(math.atan2(np.dot(np.cross(node, e_vec), h) / np.linalg.norm(h),
                                           np.dot(node, e_vec))) % 360.0
    if ecc >= 1e-9:
        nu = math.degrees(math.atan2(np.dot(np.cross(e_vec, r), h) / np.linalg.norm(h), np.dot(e_vec, r))) % 360.0
    return {"a_km": a / 1000.0, "e": ecc, "i_deg": inc, "raan_deg": raan, "argp_deg": argp, "nu_deg": nu}


def wrap180(x):
    """An angle difference wrapped to (-180, 180]."""
    y = math.fmod(x, 360.0)
    if y <= -180.0:
        y += 360.0
    elif y > 180.0:
        y -= 360.0
    return y


# ----------------------------------------------------------------------------------------------
WORST = [0.0, "nothing"]  # the largest relative difference seen by compare_state: [value, where]


def compare_state(label, mine, theirs, flight, rel, lines):
    """Compares one state with summary.json's; returns False when any difference is out."""
    ok = True
    r_mine, v_mine = mine["r"], mine["v"]
    r_theirs, v_theirs = flight.state_from_summary(theirs)
    d = flight.describe(mine)
    rows = []
    # Relative differences (|dx| / |x|); the time is compared to 1e-9 s.
    dt = abs(d["time_s"] - theirs["time_s"])
    rows.append(("time_s", d["time_s"], theirs["time_s"], dt, dt <= 1e-9))
    dm = abs(d["mass_kg"] - theirs["mass_kg"]) / abs(theirs["mass_kg"])
    rows.append(("mass_kg (rel)", d["mass_kg"], theirs["mass_kg"], dm, dm <= rel))
    dr = np.linalg.norm(r_mine - r_theirs) / np.linalg.norm(r_theirs)
    rows.append(("ECI |dr|/|r| (from lat, lon, alt)", np.linalg.norm(r_mine), np.linalg.norm(r_theirs), dr, dr <= rel))
    dv = np.linalg.norm(v_mine - v_theirs) / np.linalg.norm(v_theirs)
    rows.append(("ECI |dv|/|v| (from speed, psi, heading)", np.linalg.norm(v_mine), np.linalg.norm(v_theirs), dv,
                 dv <= rel))
    for key in ("speed_km_s", "inertial_speed_km_s", "altitude_km", "range_km"):
        if theirs.get(key) is None:
            continue
        x = abs(d[key] - theirs[key]) / max(abs(theirs[key]), 1e-300)
        rows.append((f"{key} (rel)", d[key], theirs[key], x, x <= rel))
    # Angles and the crossrange: absolute, at the positional tolerance (rel x |r| over the radius).
    angle_tol = math.degrees(rel)
    for key in ("latitude_deg", "longitude_deg", "heading_deg"):
        if theirs.get(key) is None or d[key] is None:
            continue
        x = abs(wrap180(d[key] - theirs[key]))
        rows.append((f"{key} (abs)", d[key], theirs[key], x, x <= angle_tol))
    x = abs(d["flight_path_angle_rad"] - theirs["flight_path_angle_rad"])
    rows.append(("flight_path_angle_rad (abs)", d["flight_path_angle_rad"], theirs["flight_path_angle_rad"], x, x <= rel))
    if theirs.get("crossrange_km") is not None:
        x = abs(d["crossrange_km"] - theirs["crossrange_km"])
        tol = rel * np.linalg.norm(r_theirs) / 1000.0
        rows.append(("crossrange_km (abs)", d["crossrange_km"], theirs["crossrange_km"], x, x <= tol))
    lines.append(f"{label}:")
    for name, a, b, diff, good in rows:
        ok &= bool(good)
        if name.endswith("(rel)") or name.startswith("ECI") or name == "mass_kg (rel)":
            if diff > WORST[0]:
                WORST[:] = [diff, f"{label}, {name}"]
        lines.append(f"  {name:42s} reflight {a:<24.17g} ascent {b:<24.17g} diff {diff:.3e}{'' if good else '  OUT'}")
    return ok


def compare_csv(path, mine, rel, lines):
    with open(path, newline="", encoding="utf-8") as stream:
        rows = list(csv.DictReader(stream))
    if not rows or "x_eci_km" not in rows[-1]:
        lines.append(f"{path}: no ECI columns; not compared")
        return True
    last = rows[-1]
    r = np.array([float(last[k]) for k in ("x_eci_km", "y_eci_km", "z_eci_km")]) * 1000.0
    v = np.array([float(last[k]) for k in ("vx_eci_km_s", "vy_eci_km_s", "vz_eci_km_s")]) * 1000.0
    dr = np.linalg.norm(mine["r"] - r) / np.linalg.norm(r)
    dv = np.linalg.norm(mine["v"] - v) / np.linalg.norm(v)
    dt = abs(float(last["time_s"]) - mine["time_s"])
    dm = abs(float(last["mass_kg"]) - mine["mass_kg"]) / float(last["mass_kg"])
    ok = dr <= rel and dv <= rel and dm <= rel and dt <= 1e-9
    lines.append(f"trajectory.csv last row (ECI, full precision): |dr|/|r| {dr:.3e}  |dv|/|v| {dv:.3e}  "
                 f"|dr| {np.linalg.norm(mine['r'] - r):.4g} m  |dv| {np.linalg.norm(mine['v'] - v):.4g} m/s  "
                 f"dm/m {dm:.3e}  dt {dt:.1e} s{'' if ok else '  OUT'}")
    return ok


def compare_budget(budget, losses, tolerance, lines):
    """summary.json's budget against the integrals flown here (m/s, absolute)."""
    keys = {"back_pressure": "back_pressure_loss_km_s", "steering": "steering_loss_km_s", "drag": "drag_loss_km_s",
            "gravity": "gravity_loss_km_s", "rotation": "rotation_km_s"}
    ok = True
    lines.append(f"budget (m/s, tolerance {tolerance:g}):")
    for name, key in keys.items():
        if key not in budget:
            lines.append(f"  {key}: missing from the summary  OUT")
            ok = False
            continue
        theirs = budget[key] * 1000.0
        diff = abs(losses[name] - theirs)
        good = diff <= tolerance
        ok &= good
        lines.append(f"  {key:42s} reflight {losses[name]:<24.17g} ascent {theirs:<24.17g} diff {diff:.3e}"
                     f"{'' if good else '  OUT'}")
    return ok


def parse_list(text, n, what):
    try:
        values = [float(x) for x in text.split(",")]
    except ValueError:
        values = []
    if len(values) != n:
        sys.stderr.write(f"reflight: {what}: expected {n} comma-separated numbers, found {text!r}\n")
        sys.exit(2)
    return values


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mission")
    parser.add_argument("--summary", help="summary.json of the same flight to compare with")
    parser.add_argument("--orbit", help="a_km,e,i_deg,raan_deg,argp_deg the final elements must match")
    parser.add_argument("--tolerance", type=float, default=1e-6,
                        help="relative agreement required with --summary (default 1e-6)")
    parser.add_argument("--orbit-tolerance", default="1,1e-4,0.01",
                        help="a_km,e,deg: the --orbit tolerances (default 1 km, 1e-4, 0.01 deg)")
    parser.add_argument("--rtol", type=float, default=1e-12, help="DOP853's rtol (default 1e-12)")
    parser.add_argument("--budget-tolerance", type=float, default=1e-3,
                        help="m/s: how well each loss must agree with summary.json's budget (default 1e-3)")
    args = parser.parse_args(argv)
    orbit_target = parse_list(args.orbit, 5, "--orbit") if args.orbit else None
    orbit_tol = parse_list(args.orbit_tolerance, 3, "--orbit-tolerance")

    try:
        mission = read_mission(args.mission)
        flight = Flight(mission)
        ends = flight.fly(rtol=args.rtol)
    except Unflyable as error:
        sys.stderr.write(f"reflight: {args.mission}: cannot fly it: {error}\n")
        return 2
    except RuntimeError as error:  # a physical failure of the flight, as ascent's exit 1
        sys.stderr.write(f"reflight: {args.mission}: the flight failed: {error}\n")
        return 1
    except (KeyError, TypeError, ValueError) as error:
        sys.stderr.write(f"reflight: {args.mission}: cannot read it: {type(error).__name__} {error}\n")
        return 2

    final = ends[-1]
    d = flight.describe(final)
    el = orbit_elements(final["r"], final["v"], flight.mu)
    fmt = lambda x: "null" if x is None else f"{x:.10g}"  # noqa: E731
    print(f"reflight {mission['name']}: {len(ends)} stages, DOP853 rtol {args.rtol:g}")
    print(f"final time      {d['time_s']:.12g} s")
    print(f"final mass      {d['mass_kg']:.12g} kg")
    print(f"final r (ECI)   {' '.join(f'{x:.12g}' for x in final['r'])} m")
    print(f"final v (ECI)   {' '.join(f'{x:.12g}' for x in final['v'])} m/s")
    print(f"altitude {d['altitude_km']:.9g} km, speed {d['speed_km_s']:.9g} km/s (air-relative), "
          f"inertial {d['inertial_speed_km_s']:.9g} km/s")
    print(f"orbit: a {el['a_km']:.9g} km, e {el['e']:.9g}, i {fmt(el['i_deg'])} deg, RAAN {fmt(el['raan_deg'])} deg, "
          f"argp {fmt(el['argp_deg'])} deg, true anomaly {fmt(el['nu_deg'])} deg")
    if el["a_km"] > 0 and el["e"] < 1:
        print(f"       perigee altitude {el['a_km'] * (1 - el['e']) - flight.R / 1000:.6g} km, "
              f"apogee altitude {el['a_km'] * (1 + el['e']) - flight.R / 1000:.6g} km")
    losses = final["losses"]
    print("losses (m/s): " + ", ".join(f"{name} {losses[name]:.10g}" for name in LOSSES))
    closure = (losses["ideal"] - sum(losses[name] for name in LOSSES[1:])) - d["speed_km_s"] * 1000.0
    print(f"budget closure: ideal - losses - air-relative speed = {closure:.3e} m/s")

    status = 0
    if args.summary:
        with open(args.summary, encoding="utf-8") as stream:
            summary = json.load(stream)
        if summary.get("status") != "ok":
            sys.stderr.write(f"reflight: {args.summary}: status {summary.get('status')!r}, nothing to compare\n")
            return 1
        lines = []
        ok = True
        stage_ends = {s["id"]: s["end"] for s in summary.get("stages", [])}
        for end in ends:
            if end["id"] in stage_ends:
                ok &= compare_state(f"end of {end['id']}", end, stage_ends[end["id"]], flight, args.tolerance, lines)
        ok &= compare_state("final", final, summary["final"], flight, args.tolerance, lines)
        if summary.get("budget"):
            ok &= compare_budget(summary["budget"], losses, args.budget_tolerance, lines)
        trajectory = os.path.join(os.path.dirname(os.path.abspath(args.summary)), "trajectory.csv")
        if os.path.exists(trajectory):
            ok &= compare_csv(trajectory, final, args.tolerance, lines)
        print(f"against {args.summary} (relative tolerance {args.tolerance:g}):")
        print("\n".join(lines))
        print(f"largest relative difference of a stage end or the final state: {WORST[0]:.3e} ({WORST[1]})")
        print("summary: agrees" if ok else "summary: DISAGREES")
        status = max(status, 0 if ok else 1)

    if orbit_target:
        names = ("a_km", "e", "i_deg", "raan_deg", "argp_deg")
        tols = (orbit_tol[0], orbit_tol[1], orbit_tol[2], orbit_tol[2], orbit_tol[2])
        ok = True
        for name, want, tol in zip(names, orbit_target, tols):
            got = el[name]
            if got is None:
                diff = math.inf
            elif name.endswith("_deg"):
                diff = abs(wrap180(got - want))
            else:
                diff = abs(got - want)
            good = diff <= tol
            ok &= good
            print(f"orbit {name:9s} got {fmt(got):>16s} want {want:<14.10g} diff {diff:.3e} (tolerance {tol:g})"
                  f"{'' if good else '  OUT'}")
        print("orbit: holds" if ok else "orbit: DOES NOT HOLD")
        status = max(status, 0 if ok else 1)
    return status


if __name__ == "__main__":
    sys.exit(main())
