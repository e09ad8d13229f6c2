# yaml-language-server: $schema=../../schemas/mission.schema.json
name: gravity-turn-classic
description: >-
  The classic textbook gravity turn: a 68 t single stage with a lift-off thrust-to-weight ratio of
  1.4 (T = 1.4 x 68 t x 9.80665 m/s^2 = 933593.08 N, constant) and I_sp 390 s (mass flow
  T / (I_sp g0) = 95200 / 390 kg/s), 5 m diameter, C_D 0.5 without lift, in an exponential
  atmosphere rho = 1.225 e^(-h / 7.5 km); a vertical rise to 130 m, a pitch-over to 89.85 deg,
  then alpha = 0 (gravity and drag turn the path) until burnout at a mass ratio of 7 (the
  propellant 6/7 of the lift-off mass, burnt in 390 (6/7) / 1.4 = 238.7755 s). Flown with dopri5
  at 1e-10. Expected values: an independent RK4 integration of the same equations written in
  tests/regression/test_gravity_turn.cpp (steps of 1/64 s, converged to ~1e-11), which this
  mission meets to a few 1e-10 (measured); held to 1e-8 relative (speed, altitude, range), 1e-8 rad.

environment:
  atmosphere: {model: exponential, density: 1.225 kg/m^3, scale_height: 7.5 km}
  aerodynamics: {model: constant, drag_coefficient: 0.5, lift_slope: 0}

integrator:
  method: dopri5
  tolerance: 1e-10
  output_step: 1 s

launch:
  pitch_over: {altitude: 130 m, flight_path_angle: 89.85 deg}

stages:
  - id: burn
    duration: 238.7755102040816 s
    initial_mass: 68 t
    mass_flow: 244.1025641025641 kg/s
    vacuum_thrust: 933593.08 N
    thrust_ratio: 1
    diameter: 5 m
    intervals: 2388  # used by rk4 only

expect:
  final:
    time: {value: 238.7755102040816 s, tolerance: 1e-9 s}
    speed: {value: 5725.8463103811 m/s, rel_tolerance: 1e-8}
    flight_path_angle: {value: 0.171179150385, tolerance: 1e-8}
    altitude: {value: 113.704041774 km, rel_tolerance: 1e-8}
    range: {value: 316.673308875 km, rel_tolerance: 1e-8}
    mass: {value: 9714.285714285714 kg, rel_tolerance: 1e-12}
