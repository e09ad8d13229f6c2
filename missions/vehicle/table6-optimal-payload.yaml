# yaml-language-server: $schema=../../schemas/mission.schema.json
name: table6-optimal-payload
description: >-
  The largest payload the report's Table 6 vehicle (in vehicle form, as in table6-problem-1.yaml)
  puts into a 185.2 km (100 nmi) circular orbit from Cape Canaveral: the optimiser varies the
  payload, both tilt amplitudes and the coast between the burns, and requires at the end of the
  flight an altitude of 185.2 km, an inertial flight-path angle of 0 and the circular speed
  sqrt(mu / r) = 7793.0424 m/s (the planar model with Eq. (25)-(26)'s rotation after the fact,
  latitude 28.5 deg, due east). It finds about 5770.1 kg, with a coast of 43.9 s instead of 10 s;
  the capability search with the report's fixed tilt shapes (table6-capability-cape-canaveral.yaml,
  the same site, only the perigee held at 185.2 km or more) finds 4748.8 kg: 1021 kg (21.5 %) more
  from steering and coasting better, into a stricter orbit. (Circular is asked through these three
  goals rather than perigee = apogee: at e = 0 the apsides have a kink that a gradient method
  cannot see past.)
launch_site:
  latitude: 28.5 deg      # Cape Canaveral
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

optimize:
  maximize: payload
  vary:
    - {path: vehicle.payload, start: 10000 lb, min: 1000 lb, max: 30000 lb}   # the report's payload to start
    - {path: burn1.tilt.amplitude, start: -0.005 rad/s, min: -0.02 rad/s, max: 0 rad/s}
    - {path: burn2.tilt.amplitude, start: -0.01 rad/s, min: -0.05 rad/s, max: 0.02 rad/s}
    - {path: coast1.duration, start: 10 s, min: 1 s, max: 200 s}
  constraints:
    - {at: coast2, altitude: 185.2 km, tolerance: 0.01 km}
    - {at: coast2, inertial_flight_path_angle: 0 deg, tolerance: 1e-5 deg}
    - {at: coast2, inertial_speed: 7793.0424 m/s, tolerance: 0.01 m/s}

expect:
  final:
    mass: {value: 5770.105 kg, tolerance: 0.5 kg}   # the payload: coast2 carries it alone
    altitude: {value: 185.2 km, tolerance: 0.01 km}
  injection:
    inertial_speed: {value: 7.7930424 km/s, tolerance: 0.01 m/s}
    perigee_altitude: {value: 185.2 km, tolerance: 0.1 km}
    apogee_altitude: {value: 185.2 km, tolerance: 0.1 km}
