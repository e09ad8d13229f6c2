# yaml-language-server: $schema=../../schemas/mission.schema.json
name: rally6-problem-1-us1976
description: >-
  Problem 1 of the RALLY 6 report (Appendix D, run 1) in the U.S. Standard Atmosphere 1976 instead
  of the report's Table 1 (same vehicle, tilt window and target), integrated with dopri5 at 1e-10
  and the secant run to 1e-12 rad/s, as problem-1-dopri5.yaml is. Expected values: the converged
  answer from dopri5 at 1e-13, which RK4 split at events with 256x the report's intervals meets to
  1e-12 relative; held to 1e-8 relative (1e-9 rad on psi). Against the converged Table 1 answer the
  1976 atmosphere moves the tilt amplitude by 4.9e-5 relative and the final altitude by +3.7 m.

environment:
  gravitational_parameter: 3.986012e14
  earth_radius: 6378.145 km
  sea_level_pressure: 101325 Pa
  atmosphere: us1976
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
    - {value: -8.095807449028e-3, rel_tolerance: 1e-8}
  stages:
    burn1:
      speed: {value: 2.180132183787 km/s, rel_tolerance: 1e-8}
      flight_path_angle: {value: 0.3280642014385, rel_tolerance: 1e-8}
      altitude: {value: 42.61110879514 km, rel_tolerance: 1e-8}
      range: {value: 69.601337704295 km, rel_tolerance: 1e-8}
  final:
    time: {value: 290 s, tolerance: 1e-9 s}
    speed: {value: 8.4219530962 km/s, rel_tolerance: 1e-8}
    flight_path_angle: {value: 0, tolerance: 1e-9}
    altitude: {value: 89.517320858304 km, rel_tolerance: 1e-8}
    range: {value: 793.902797004792 km, rel_tolerance: 1e-8}
