# yaml-language-server: $schema=../../schemas/mission.schema.json
name: rotating-earth-cape-retrograde
description: >-
  Problem 1's vehicle from Cape Canaveral flown due west (azimuth 270), against the Earth's
  rotation, its first-burn tilt re-solved for psi = 0 at the end of the last coast: a retrograde
  orbit (inclination above 90 deg) that starts 408 m/s behind the pad's own motion.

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
  azimuth: 270 deg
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
