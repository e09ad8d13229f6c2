# yaml-language-server: $schema=../../schemas/mission.schema.json
name: table6-problem-1
description: >-
  Problem 1 of the RALLY 6 report flown with the vehicle as Table 6 describes it, not as the
  program was fed: the stages of motion are derived with the report's relations applied exactly
  (SMZ = M0, SMD = T_vac / I_sp, TBD * SMD = M_p). Table 6's masses add up only with 6000 lb
  dropped with the first stage (400000 - 274000 - 120000 lb), declared here as the first stage's
  jettison_mass (an interstage). The payload is 120000 - 110000 = 10000 lb, what the report's
  final coast carries: the spent second stage (5000 lb dry, 15000 lb at its burnout) is dropped
  at the start of that coast, while the spent first stage rides through the first coast
  (136000 lb), as the report has it. Against the raw-form run (missions/rally6/problem-1.yaml)
  two things differ. The report rounded SMD to 2200 and 700 lb/s (exactly 2199.80 and 699.968
  lb/s), so its burns last 120 s and 150 s where Table 6 gives 120.0108 s and 150.0068 s: the
  same propellant burnt 0.009 % longer at the same thrust; alone, that shrinks the magnitude of
  the tilt amplitude by 1.2e-4 relative and moves the final speed by +0.56 m/s. And the report flew a 3 m diameter where
  Table 6 says 10 ft (3.048 m, 3.2 % more drag area): alone, it shrinks the amplitude's
  magnitude by 4.9e-3 and moves the speed by -3.3 m/s. Together: amplitude -8.02779e-3 rad/s against -8.06809e-3, final speed 8.42087
  against 8.42362 km/s, altitude 89.541 against 89.522 km, range 793.41 against 794.01 km, at
  290.018 s instead of 290 s (tests/regression/test_table6_vehicle.cpp holds these). The expected
  values are this program's, a regression guard (1e-6 relative); the masses are Table 6's.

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
    tilt:
      amplitude: -0.001 rad/s
      start: 10 s
      duration: 25 s
  - id: coast1
    duration: 10 s
    intervals: 10
  - id: burn2
    vehicle_stage: second
    intervals: 10
  - id: coast2
    duration: 10 s
    drop: second
    intervals: 10

targets:
  - vary: burn1.tilt.amplitude
    guesses: [-0.001, -0.005]
    at: coast2
    flight_path_angle: 0 rad
    tolerance: 2e-6
    max_iterations: 50
    goal_tolerance: 1e-6 rad

expect:
  targets:
    - {value: -8.0277889e-3, rel_tolerance: 1e-6}
  stages:
    burn1:
      time: {value: 120.01082707 s, rel_tolerance: 1e-9}
      speed: {value: 2.1780675 km/s, rel_tolerance: 1e-6}
      altitude: {value: 42.599126 km, rel_tolerance: 1e-6}
      mass: {value: 136000 lb, rel_tolerance: 1e-12}
    coast1:
      mass: {value: 136000 lb, rel_tolerance: 1e-12}
    burn2:
      time: {value: 280.01764525 s, rel_tolerance: 1e-9}
      mass: {value: 15000 lb, rel_tolerance: 1e-12}
  final:
    time: {value: 290.01764525 s, rel_tolerance: 1e-9}
    speed: {value: 8.4208704 km/s, rel_tolerance: 1e-6}
    flight_path_angle: {value: 0, tolerance: 1e-6}
    altitude: {value: 89.540534 km, rel_tolerance: 1e-6}
    range: {value: 793.41095 km, rel_tolerance: 1e-6}
    mass: {value: 10000 lb, rel_tolerance: 1e-12}
