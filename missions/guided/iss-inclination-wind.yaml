# yaml-language-server: $schema=../../schemas/mission.schema.json
name: guided-iss-inclination-wind
description: >-
  Table 6's vehicle (the stages of missions/vehicle/table6-capability-cape-canaveral.yaml) from
  Cape Canaveral towards the north-east, through a westerly jet stream, its first burn flown
  open-loop with the Fig. 7 tilt, its second burn guided by UPFG into a 185.2 x 300 km orbit at
  51.6 deg (the space station's inclination): the time to go reaching zero cuts the burn off before
  the second stage burns out (1710 kg of propellant left), then the last coast flies as written. In the vehicle form, so a
  Monte Carlo can disperse the payload (vehicle.payload) beside the flown thrust and Isp.

flight:
  model: rotating_earth

environment:
  # A westerly jet stream over the Cape (speed, and the azimuth it blows FROM): calm at the pad,
  # 40 m/s at 12 km, dying away by 50 km; above the last row (calm) there is no wind.
  wind:
    table:
      - [0 km, 0 m/s, 270 deg]
      - [12 km, 40 m/s, 260 deg]
      - [30 km, 10 m/s, 250 deg]
      - [50 km, 0 m/s, 250 deg]

integrator: {method: dopri5, tolerance: 1e-10}

launch_site:
  latitude: 28.5 deg
  longitude: -80.6 deg
  azimuth: 45 deg

vehicle:
  payload: 8000 lb                 # Table 6 carries 10000 lb; 2000 lb less (and its ignition masses) leaves the guided burn a margin of propellant a 3-sigma dispersion cannot burn
  stages:
    - id: first
      ignition_mass: 398000 lb
      stage_mass: 274000 lb
      propellant_mass: 264000 lb
      isp: 302.3 s
      vacuum_thrust: 665000 lbf
      thrust_ratio: 1.15
      diameter: 10 ft
      jettison_mass: 6000 lb
    - id: second
      ignition_mass: 118000 lb
      stage_mass: 110000 lb
      propellant_mass: 105000 lb
      isp: 314.3 s
      vacuum_thrust: 220000 lbf
      diameter: 10 ft

stages:
  - id: burn1
    vehicle_stage: first
    intervals: 40
    tilt: {amplitude: -0.014 rad/s, start: 10 s, duration: 25 s}
  - id: coast1
    duration: 10 s
    intervals: 10
  - id: burn2
    vehicle_stage: second
    intervals: 10
  - id: coast2
    duration: 10 s
    intervals: 10

guidance:
  law: upfg
  from: burn2
  target:
    perigee_altitude: 185.2 km
    apogee_altitude: 300 km
    inclination: 51.6 deg
  cycle: 1 s

# The issue's insertion requirement, on the orbit of the flown inertial state at the end of the
# flight (the coast after cutoff stays on the cutoff's conic: no J2 here): within 0.1 km of the
# target perigee and apogee and 0.001 deg of its inclination. The pins are this solve's own
# output, not an independent reference: it misses by 1.5e-7 km, -7.1e-5 km and -3.2e-8 deg.
expect:
  injection:
    perigee_altitude: {value: 185.2 km, tolerance: 0.1 km}
    apogee_altitude: {value: 300 km, tolerance: 0.1 km}
    inclination: {value: 51.6 deg, tolerance: 0.001 deg}
    orbit: closed
