# yaml-language-server: $schema=../../schemas/mission.schema.json
name: table6-payload-capability
description: >-
  The payload capability of the Table 6 vehicle (in vehicle form, as in table6-problem-1.yaml) to
  an orbit with its perigee at least 100 nmi (185.2 km) up, stationary Earth: the largest payload
  for which the second-burn tilt still brings psi to 0 at the end of the flight (the report's Run 3
  steering: first-burn tilt (-0.005 rad/s, 10 s, 25 s) fixed, a second-burn window from 5 s for
  140 s) and the orbit through that final state still has its perigee at 185.2 km or higher. Each
  trial payload moves every stage mass (the report's IMA) and re-runs the whole targeting; a
  bisection on reaches / does not reach shrinks the bracket to 1 kg. Injected at psi = 0 the final
  point is an apsis: above circular speed it is the perigee, so the condition is the injection
  altitude (187.69 km with the report's 10000 lb, 2.5 km of margin); below it the point is the
  apogee and the perigee falls fast. That crossing, not the altitude, ends the capability: about
  4581 kg (10099 lb), injected at 7.7915 km/s, 187.16 km. The expected values are this program's
  (a regression guard: the bisection's 1 kg and 1 kg more).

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
  capability: {value: 4581.05 kg, tolerance: 2 kg}
  final:
    flight_path_angle: {value: 0, tolerance: 1e-6}
    altitude: {value: 187.162 km, tolerance: 0.05 km}
    speed: {value: 7.79149 km/s, tolerance: 0.5 m/s}
