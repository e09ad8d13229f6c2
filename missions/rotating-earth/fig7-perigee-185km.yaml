# yaml-language-server: $schema=../../schemas/mission.schema.json
name: rotating-earth-fig7-perigee-185km
description: >-
  The Fig. 7 vehicle (Table 6, the tilts of Run 2 to start from) flown in 3-D over the rotating
  Earth from Cape Canaveral due east, both tilt amplitudes solved by Newton's method for an
  air-relative psi = 0 and a perigee of the flown inertial orbit at 100 nmi = 185.2 km at the end
  of the last coast. Newton starts near the root where the injection is the perigee (the two goals
  have a second root, which Run 2's -0.006 and -0.007034643 rad/s lead to: psi = 0 at the apogee
  of an orbit whose perigee, 185.2 km, is on the far side). Due east from 28.5 deg the flown
  inclination is 28.5008 deg. Against missions/rally6/fig7-two-goals.yaml, which solves the planar
  flight and corrects it after the fact (8.246 km/s inertial, apogee 1063 nmi), the 3-D flight
  needs -5.6852e-3 and -1.11325e-2 rad/s and injects at 8.2324 km/s inertial, apogee 1906.9 km.
  Expected values are this solve's own (the comment above `expect` names their independent
  check), held to 1e-6 relative (1e-5 deg on angles, 1 m on crossrange): loose for another
  compiler's rounding, tight enough that any change of the 3-D model or its integration fails.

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
    start: [-5.7e-3 rad/s, -1.11e-2 rad/s]
    at: coast2
    flight_path_angle: 0 rad
    perigee_altitude: 185.2 km
    tolerance: [1e-9 rad/s, 1e-9 rad/s]
    goal_tolerance: {flight_path_angle: 1e-6 rad, perigee_altitude: 1 m}

# The values below are the program's own output (RK4 on the report's mesh, pinned so that a change
# of the 3-D model or of its integration fails `ascent check`), not an independent reference. The
# independent check is cli.reflight (tests/cli/reflight.sh): this mission's mission-resolved.yaml,
# switched to dopri5 at 1e-12, flown by ascent and by scripts/check/reflight.py (the contract's
# equations under scipy's DOP853, not src/physics) agrees at every stage end to 1e-8 (measured
# 2.2e-10) and in the loss budget to 1e-5 m/s. The report's mesh steps across the jumps of the
# right-hand side that split_at_events lands on (the end of the vertical rise, the Mach 1.28
# branch), which makes it first order (on the polar mission 5.7e-2, 8e-3, 8e-4 of the altitude at 1,
# 10, 100 times the intervals; split, 1.3e-2, 3.3e-6, 6e-11), so the pinned flight lies off the
# exact one: final altitude 185.200 against 184.517 km, 0.37 %, speed 7.0e-5 relative, and the exact
# flight of the pinned amplitude ends at psi = -8.7e-4 rad.
expect:
  targets:
    - {value: [-0.0056851591806788854 rad/s, -0.011132466496903332 rad/s], rel_tolerance: 1e-6}
  final:
    time: {value: 290 s, tolerance: 1e-9 s}
    flight_path_angle: {value: 0, tolerance: 1e-6}
    speed: {value: 7.811894432989305 km/s, rel_tolerance: 1e-6}
    altitude: {value: 185.2 km, tolerance: 1 m}
    range: {value: 674.698642143795 km, rel_tolerance: 1e-6}
    latitude: {value: 28.2614355235 deg, tolerance: 1e-5 deg}
    longitude: {value: -73.7154924478 deg, tolerance: 1e-5 deg}
    crossrange: {value: 0.16507487448165192 km, tolerance: 0.001 km}
    inertial_speed: {value: 8.232447631316667 km/s, rel_tolerance: 1e-6}
  injection:
    inclination: {value: 28.5008400709 deg, tolerance: 1e-5 deg}
    raan: {value: 189.410269171 deg, tolerance: 1e-5 deg}
    perigee_altitude: {value: 185.2 km, tolerance: 1 m}
    apogee_altitude: {value: 1906.8604557754659 km, rel_tolerance: 1e-6}
    orbit: closed
