# yaml-language-server: $schema=../../schemas/mission.schema.json
name: table6-capability-cape-canaveral
description: >-
  table6-payload-capability.yaml launched from Cape Canaveral (latitude 28.5 deg, due east, the
  rotation added after the flight by Eq. (25)-(26)): the largest payload for which the report's
  fixed tilt shapes (first burn -0.005 rad/s from 10 s for 25 s; second burn from 5 s for 140 s,
  its amplitude targeted to psi = 0 at the end) still put the perigee at 185.2 km or higher. About
  4748.8 kg (the Earth's rotation adds 168 kg to the stationary Earth's 4581 kg); the optimiser,
  free to choose both amplitudes and the coast, puts 5770.1 kg into a circular orbit at that
  altitude (table6-optimal-payload.yaml).

launch_site:
  latitude: 28.5 deg
  azimuth: 90 deg

vehicle:
  payload: 10000 lb
  stages:
    - id: first
      ignition_mass: 400000 lb
      stage_mass: 274000 lb
      propellant_mass: 264000 lb
      isp: 302.3 s
      vacuum_thrust: 665000 lbf
      thrust_ratio: 1.15
      diameter: 10 ft
      jettison_mass: 6000 lb
    - id: second
      ignition_mass: 120000 lb
      stage_mass: 110000 lb
      propellant_mass: 105000 lb
      isp: 314.3 s
      vacuum_thrust: 220000 lbf
      diameter: 10 ft

stages:
  - id: burn1
    vehicle_stage: first
    intervals: 40
    tilt: {amplitude: -0.005 rad/s, start: 10 s, duration: 25 s}
  - id: coast1
    duration: 10 s
    intervals: 10
  - id: burn2
    vehicle_stage: second
    intervals: 10
    tilt: {amplitude: -0.01 rad/s, start: 5 s, duration: 140 s}
  - id: coast2
    duration: 10 s
    drop: second
    intervals: 10

targets:
  - vary: burn2.tilt.amplitude
    guesses: [-0.01, -0.013]
    at: coast2
    flight_path_angle: 0 rad
    tolerance: 2e-6

capability:
  maximize: vehicle.payload
  bracket: [5000 lb, 20000 lb]
  min_perigee_altitude: 185.2 km
  tolerance: 1 kg

expect:
  capability: {value: 4748.82 kg, tolerance: 2 kg}
  injection:
    perigee_altitude: {value: 185.2 km, tolerance: 0.05 km}
