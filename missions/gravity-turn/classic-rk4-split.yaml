# yaml-language-server: $schema=../../schemas/mission.schema.json
name: gravity-turn-classic-rk4-split
description: >-
  classic.yaml (the textbook gravity turn: 68 t, T/W 1.4, I_sp 390 s, 5 m, C_D 0.5,
  rho = 1.225 e^(-h / 7.5 km), pitch-over at 130 m to 89.85 deg, burnout at a mass ratio of 7)
  flown on a fixed RK4 mesh of 4776 steps (h = 0.05 s) with split_at_events, so the pitch-over is
  placed exactly at 130 m (the plain mesh would pitch over at the first mesh point above it).
  Expected values: the same independent integration as classic.yaml's
  (tests/regression/test_gravity_turn.cpp), met to ~5e-10 (measured); held to 1e-8 relative.

environment:
  atmosphere: {model: exponential, density: 1.225 kg/m^3, scale_height: 7.5 km}
  aerodynamics: {model: constant, drag_coefficient: 0.5, lift_slope: 0}

integrator:
  method: rk4
  split_at_events: true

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
    intervals: 4776

expect:
  final:
    time: {value: 238.7755102040816 s, tolerance: 1e-9 s}
    speed: {value: 5725.8463103811 m/s, rel_tolerance: 1e-8}
    flight_path_angle: {value: 0.171179150385, tolerance: 1e-8}
    altitude: {value: 113.704041774 km, rel_tolerance: 1e-8}
    range: {value: 316.673308875 km, rel_tolerance: 1e-8}
    mass: {value: 9714.285714285714 kg, rel_tolerance: 1e-12}
