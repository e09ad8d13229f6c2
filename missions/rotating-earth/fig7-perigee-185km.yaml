# yaml-language-server: $schema=../../schemas/mission.schema.json
name: rotating-earth-fig7-perigee-185km
description: >-
  The Fig. 7 vehicle (Table 6, the tilts of Run 2 to start from) flown in 3-D over the rotating
  Earth from Cape Canaveral due east, both tilt amplitudes solved by Newton's method for an
  air-relative psi = 0 and a perigee of the flown inertial orbit at 100 nmi = 185.2 km at the end
  of the last coast. Due east from 28.5 deg the inclination is then 28.5 deg to the degree (the
  flown one; Eq. (26) makes it exactly the latitude). Compare missions/rally6/fig7-two-goals.yaml,
  which solves the planar flight and corrects it after the fact.

flight:
  model: rotating_earth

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
    perigee_altitude: 185.2 km
    tolerance: [1e-9 rad/s, 1e-9 rad/s]
    goal_tolerance: {flight_path_angle: 1e-6 rad, perigee_altitude: 1 m}
