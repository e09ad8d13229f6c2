# yaml-language-server: $schema=../../schemas/mission.schema.json
name: rally6-problem-1-dopri5
description: >-
  Problem 1 of the RALLY 6 report (Appendix D, run 1) with the integration converged: the same
  vehicle, tilt window and target as problem-1.yaml, flown with dopri5 at 1e-10 instead of the
  report's fixed RK4 mesh, and the secant run to a step of 1e-12 rad/s (goal within 1e-9 rad) so
  its own error does not hide the integration's. Expected values: the converged answer, from
  dopri5 at 1e-13, which RK4 split at events with 256x the report's intervals (an independent
  method) meets to 1e-12 relative; this mission meets it to ~1e-10 (measured). Held to 1e-8
  relative (1e-9 rad on psi). The report's mesh (problem-1.yaml) gives a tilt amplitude 3.5e-3
  smaller in magnitude (-8.0681e-3) and the final altitude 8 m higher: that is its error.

environment:
  gravitational_parameter: 3.986012e14
  earth_radius: 6378.145 km
  sea_level_pressure: 101325 Pa
  atmosphere: rally6
  aerodynamics: rally6

integrator:
  method: dopri5
  tolerance: 1e-10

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
    tolerance: 1e-12
    max_iterations: 50
    goal_tolerance: 1e-9 rad

expect:
  targets:
    - {value: -8.0962067642e-3, rel_tolerance: 1e-8}
  stages:
    burn1:
      speed: {value: 2.180738585322 km/s, rel_tolerance: 1e-8}
      flight_path_angle: {value: 0.3279722880153, rel_tolerance: 1e-8}
      altitude: {value: 42.612622794148 km, rel_tolerance: 1e-8}
      range: {value: 69.63089782832 km, rel_tolerance: 1e-8}
  final:
    time: {value: 290 s, tolerance: 1e-9 s}
    speed: {value: 8.422418806016 km/s, rel_tolerance: 1e-8}
    flight_path_angle: {value: 0, tolerance: 1e-9}
    altitude: {value: 89.513621442899 km, rel_tolerance: 1e-8}
    range: {value: 794.028727787974 km, rel_tolerance: 1e-8}
