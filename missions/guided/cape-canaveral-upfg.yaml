# yaml-language-server: $schema=../../schemas/mission.schema.json
name: guided-cape-canaveral-upfg
description: >-
  The report's vehicle (Table 6, the stages of missions/rotating-earth/fig7-perigee-185km.yaml)
  from Cape Canaveral due east, its first burn flown open-loop with the Fig. 7 tilt solved there,
  its second burn guided by UPFG into a 185.2 x 400 km orbit at 28.6 deg: the time to go reaching
  zero cuts the burn off, the rest of its propellant kept, then the last coast flies as written.

flight:
  model: rotating_earth

integrator: {method: dopri5, tolerance: 1e-10}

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
    tilt: {amplitude: -0.0056851591806788854 rad/s, start: 10 s, duration: 25 s}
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
  - id: coast2
    duration: 10 s
    initial_mass: 10000 lb
    diameter: 3 m
    intervals: 10

guidance:
  law: upfg
  from: burn2
  target:
    perigee_altitude: 185.2 km
    apogee_altitude: 400 km
    inclination: 28.6 deg
  cycle: 1 s
