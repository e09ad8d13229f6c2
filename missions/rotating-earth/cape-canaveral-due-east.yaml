# yaml-language-server: $schema=../../schemas/mission.schema.json
name: rotating-earth-cape-due-east
description: >-
  Problem 1's vehicle (Table 6, Appendix D run 1) flown in 3-D over the rotating Earth from Cape
  Canaveral (28.5 deg N geocentric, 80.6 deg W), due east, its first-burn tilt amplitude re-solved
  for an air-relative psi = 0 at the end of the last coast. The pad's 408 m/s of eastward speed and
  the Coriolis and centrifugal terms act through the whole ascent. Against the planar Problem 1
  (missions/rally6/problem-1.yaml: -8.0681e-3 rad/s, 8.4236 km/s at 89.52 km) the amplitude is
  -9.0095e-3 rad/s and the injection 8.4559 km/s air-relative at 81.35 km, 8.8698 km/s inertial;
  the flown inclination is 28.501 deg (Eq. (26) says 28.5 exactly for a due-east launch).
  Expected values are this solve's own (the comment above `expect` names their independent
  check), held to 1e-6 relative (1e-5 deg on angles, 1 m on crossrange): loose for another
  compiler's rounding, tight enough that any change of the 3-D model or its integration fails.

flight:
  model: rotating_earth

environment:
  gravitational_parameter: 3.986012e14
  earth_radius: 6378.145 km
  sea_level_pressure: 101325 Pa
  rotation_rate: 7.292116e-5 rad/s
  atmosphere: rally6
  aerodynamics: rally6

integrator:
  method: rk4

launch_site:
  latitude: 28.5 deg
  longitude: -80.6 deg
  azimuth: 90 deg
stages:
  - id: burn1
    duration: 120 s
    initial_mass: 400000 lb
    mass_flow: 2200 lb/s
    vacuum_thrust: 665000 lbf
    thrust_ratio: 1.15
    diameter: 3 m
    intervals: 40
    tilt:
      amplitude: -0.001 rad/s
      start: 10 s
      duration: 25 s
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
    thrust_ratio: 1
    diameter: 3 m
    intervals: 10
  - id: coast2
    duration: 10 s
    initial_mass: 10000 lb
    thrust_ratio: 1
    diameter: 3 m
    intervals: 10

targets:
  - vary: burn1.tilt.amplitude
    guesses: [-0.001, -0.005]
    at: coast2
    flight_path_angle: 0 rad
    tolerance: 2e-6
    max_iterations: 50
    goal_tolerance: 1e-6 rad

# The values below are the program's own output (RK4 on the report's mesh, pinned so that a change
# of the 3-D model or of its integration fails `ascent check`), not an independent reference. The
# independent check is cli.reflight (tests/cli/reflight.sh): this mission's mission-resolved.yaml,
# switched to dopri5 at 1e-12, flown by ascent and by scripts/check/reflight.py (the contract's
# equations under scipy's DOP853, not src/physics) agrees at every stage end to 1e-8 (measured
# 5.6e-10) and in the loss budget to 1e-5 m/s. The report's mesh steps across the jumps of the
# right-hand side that split_at_events lands on (the end of the vertical rise, the Mach 1.28
# branch), which makes it first order (on the polar mission 5.7e-2, 8e-3, 8e-4 of the altitude at 1,
# 10, 100 times the intervals; split, 1.3e-2, 3.3e-6, 6e-11), so the pinned flight lies off the
# exact one: final altitude 81.348 against 81.261 km, 0.11 %, speed 1.2e-4 relative, and the exact
# flight of the pinned amplitude ends at psi = -1.0e-4 rad.
expect:
  targets:
    - {value: -0.00900950871572478 rad/s, rel_tolerance: 1e-6}
  final:
    time: {value: 290 s, tolerance: 1e-9 s}
    flight_path_angle: {value: 0, tolerance: 1e-6}
    speed: {value: 8.455870268452552 km/s, rel_tolerance: 1e-6}
    altitude: {value: 81.34756184694078 km, rel_tolerance: 1e-6}
    range: {value: 801.9863832050892 km, rel_tolerance: 1e-6}
    latitude: {value: 28.1791357605 deg, tolerance: 1e-5 deg}
    longitude: {value: -72.4211583484 deg, tolerance: 1e-5 deg}
    crossrange: {value: 0.23439246830996127 km, tolerance: 0.001 km}
    inertial_speed: {value: 8.869757113742539 km/s, rel_tolerance: 1e-6}
  injection:
    inclination: {value: 28.5010280002 deg, tolerance: 1e-5 deg}
    raan: {value: 189.415483572 deg, tolerance: 1e-5 deg}
    perigee_altitude: {value: 81.34756184694172 km, rel_tolerance: 1e-6}
    apogee_altitude: {value: 4979.709402697444 km, rel_tolerance: 1e-6}
    orbit: closed
