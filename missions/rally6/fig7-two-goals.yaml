# yaml-language-server: $schema=../../schemas/mission.schema.json
name: rally6-fig7-two-goals
description: >-
  The injection the report reads off Fig. 7, solved instead of interpolated: the Table 6 vehicle of
  Appendix D, both tilt amplitudes varied together (Newton's method, from Run 2's values -0.006 and
  -0.007034643 rad/s) until psi = 0 and the altitude is 100 nmi = 185.2 km at the end of the last
  coast (t = 290 s); then Eq. (25)-(26) for a due-east launch from Cape Kennedy, the rotation speed
  taken at the end of the first coast (the report's y1). The stationary-Earth injection speed comes
  out 7.8308 km/s against the report's 7.833 km/s: 2.2 m/s (3e-4) lower. The report plots three runs
  that reach 89.5, 155.6 and 188.5 km by different tilt programs (Run 1 tilts the first burn only) and
  interpolates by eye to 185.2 km; from our three runs (scripts/figures/fig7.py) a straight line
  between Runs 2 and 3 gives 7.8280 and a quadratic through all three 7.8333. Between 155.6 and
  188.5 km the curve is neither: the speed at 185.2 km depends on the tilt program that gets there,
  which no curve through three differently-flown runs can know, and this mission flies it; the
  report's reading coincides with the quadratic and is off by a hand-drawn curve's error. The
  targets expected are this solve's (3e-4 relative, the report's sensitivity to unit factors); the
  goals to their goal tolerances; the speed and the inertial speed are the report's 7.833 and 8.246
  km/s to 0.003 km/s (what Fig. 7 can be read to), inclination 28.5 deg exactly (due east); the
  apogee is vis-viva's 1063 nmi for 8.246 km/s to 10 nmi (3 nmi per m/s here; the report reads
  "about 1075 nmi" off Fig. 3). Every number but the speeds is computed, not read off a figure.

stages:
  - id: burn1
    duration: 120 s
    initial_mass: 400000 lb
    mass_flow: 2200 lb/s
    vacuum_thrust: 665000 lbf
    thrust_ratio: 1.15
    diameter: 3 m
    intervals: 40
    tilt: {amplitude: -0.006 rad/s, start: 10 s, duration: 25 s}
  - id: coast1
    duration: 10 s
    initial_mass: 136000 lb
    thrust_ratio: 1.15
    diameter: 3 m
    intervals: 10
  - id: burn2
    duration: 150 s
    initial_mass: 120000 lb
    mass_flow: 700 lb/s
    vacuum_thrust: 220000 lbf
    diameter: 3 m
    intervals: 10
    tilt: {amplitude: -0.007034643 rad/s, start: 5 s, duration: 140 s}
  - id: coast2
    duration: 10 s
    initial_mass: 10000 lb
    diameter: 3 m
    intervals: 10

targets:
  - vary: [burn1.tilt.amplitude, burn2.tilt.amplitude]
    start: [-0.006 rad/s, -0.007034643 rad/s]
    at: coast2
    flight_path_angle: 0 rad
    altitude: 185.2 km
    tolerance: [1e-9 rad/s, 1e-9 rad/s]
    goal_tolerance: {flight_path_angle: 1e-6 rad, altitude: 1 m}

launch_site:
  latitude: 28.5 deg
  azimuth: 90 deg
  rotation_stage: coast1

expect:
  targets:
    - {value: [-5.101785e-3 rad/s, -1.041217e-2 rad/s], rel_tolerance: 3e-4}
  final:
    time: {value: 290 s, tolerance: 1e-9 s}
    flight_path_angle: {value: 0, tolerance: 1e-6}
    altitude: {value: 185.2 km, tolerance: 1 m}
    speed: {value: 7.833 km/s, tolerance: 0.003 km/s}
  injection:
    inertial_speed: {value: 8.246 km/s, tolerance: 0.003 km/s}
    inertial_azimuth: {value: 90 deg, tolerance: 1e-9 deg}
    inclination: {value: 28.5 deg, tolerance: 1e-9 deg}
    perigee_altitude: {value: 185.2 km, tolerance: 1 m}
    apogee_altitude: {value: 1063 nmi, tolerance: 10 nmi}
    orbit: closed
