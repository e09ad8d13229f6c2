# yaml-language-server: $schema=../../schemas/mission.schema.json
name: guided-cape-canaveral-upfg-optimal
description: >-
  missions/guided/cape-canaveral-upfg.yaml with its atmospheric phase shaped for the guided one:
  burn1's tilt amplitude chosen by the optimiser (SLSQP) to leave the most mass at burn2's cutoff,
  guidance inserting into the same 185.2 x 400 km, 28.6 deg orbit on every flight. From the Fig. 7
  tilt (-5.685e-3 rad/s, 7796.97 kg at cutoff) it finds -6.7177e-3 rad/s and 7981.42 kg: 184 kg
  more in orbit, in 5 iterations and 15 flights. Expected values are this solve's own (no
  independent reference exists), the mass to 0.5 kg (the optimum is flat: 1e-9 in the objective).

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


optimize:
  maximize: mass
  at: burn2
  vary:
    - {path: burn1.tilt.amplitude, start: -0.0056851591806788854 rad/s, min: -0.009 rad/s, max: -0.003 rad/s}

expect:
  stages:
    burn2:
      mass: {value: 7981.42 kg, tolerance: 0.5 kg}
  injection:
    perigee_altitude: {value: 185.2 km, tolerance: 0.1 km}
    apogee_altitude: {value: 400 km, tolerance: 0.1 km}
    inclination: {value: 28.6 deg, tolerance: 0.001 deg}
