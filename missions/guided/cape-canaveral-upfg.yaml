# yaml-language-server: $schema=../../schemas/mission.schema.json
name: guided-cape-canaveral-upfg
description: >-
  The report's vehicle (Table 6, the stages of missions/rotating-earth/fig7-perigee-185km.yaml)
  from Cape Canaveral due east, its first burn flown open-loop with the Fig. 7 tilt solved there,
  its second burn guided by UPFG into a 185.2 x 400 km orbit at 28.6 deg: the time to go reaching
  zero cuts the burn off (at 276.8 s, 4195 kg of propellant left of what 160 s would burn), then
  the last coast flies as written.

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
    duration: 160 s
    initial_mass: 120000 lb
    mass_flow: 700 lb/s
    vacuum_thrust: 220000 lbf
    diameter: 3 m
    intervals: 10
  - id: coast2
    duration: 10 s
    initial_mass: 4000 lb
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

# The issue's insertion requirement, on the orbit of the flown inertial state at the end of the
# flight (the coast after cutoff stays on the cutoff's conic: no J2 here): within 0.1 km of the
# target perigee and apogee and 0.001 deg of its inclination. This solve misses by 1e-8 km,
# 1.2e-5 km and 6e-10 deg.
expect:
  injection:
    perigee_altitude: {value: 185.2 km, tolerance: 0.1 km}
    apogee_altitude: {value: 400 km, tolerance: 0.1 km}
    inclination: {value: 28.6 deg, tolerance: 0.001 deg}
    orbit: closed
