# yaml-language-server: $schema=../../schemas/mission.schema.json
name: rally6-problem-3-vacuum
description: >-
  A vacuum variant of Problem 3 with an independent answer: no atmosphere and no aerodynamic
  force, the second-burn tilt -0.02 rad/s, so the vehicle burns out climbing below circular speed
  and the final coast runs to the apogee. With nothing but gravity acting, the coast to psi = 0
  must last exactly Kepler's time to the apsis from the burnout state; the regression suite
  computes that time analytically and compares. Expected values are this program's (regression
  guard, 1e-6 relative), since issue 11 with the launch thrust of Eq. (6) at p(0) = 0, the vacuum
  thrust, where the listing's T_vac / x ran the first 3 s step 13 % short (29 km lower here).
environment:
  atmosphere: vacuum
  aerodynamics: none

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
    tilt: {amplitude: -0.02 rad/s, start: 5 s, duration: 140 s}
  - id: coast2
    duration: 10 s
    initial_mass: 10000 lb
    diameter: 3 m
    intervals: 10

targets:
  - vary: coast2.duration
    guesses: [10 s, 100 s]
    at: coast2
    flight_path_angle: 0 rad
    tolerance: 1e-6

expect:
  targets:
    - {value: 579.88316 s, rel_tolerance: 1e-6}
  final:
    speed: {value: 6.659078 km/s, rel_tolerance: 1e-6}
    flight_path_angle: {value: 0, tolerance: 1e-9}
    altitude: {value: 632.6031 km, rel_tolerance: 1e-6}
    range: {value: 4063.154 km, rel_tolerance: 1e-6}
