# yaml-language-server: $schema=../../schemas/mission.schema.json
name: rotating-earth-cape-due-east-jet-stream
description: >-
  missions/rotating-earth/cape-canaveral-due-east.yaml flown through a westerly jet stream
  (environment.wind): the same vehicle, pad and target (an air-relative psi = 0 at the end of the
  last coast), with v_rel = v - omega x r - w in the aerodynamics, the steering, the pitch of the
  gravity turn and the outputs. The tilt and the gravity turn steer along v_rel, so the wind
  turns the vehicle into it (weathercocking): the air rising past the pad drifts east while the
  vehicle rises, its v_rel leans west, and a tailwind of 40 m/s at 12 km lofts the turn. The
  first-burn amplitude the target needs is about twice the calm one (the calm guesses -0.001 and
  -0.005 rad/s lead the secant to a westward, retrograde solution: hence these). Expected values
  are this solve's own output (no independent reference exists for a flight in this wind), held as
  the calm mission holds its own: 1e-6 relative, 1e-5 deg on angles, 1 m on crossrange.

flight:
  model: rotating_earth

environment:
  gravitational_parameter: 3.986012e14
  earth_radius: 6378.145 km
  sea_level_pressure: 101325 Pa
  rotation_rate: 7.292116e-5 rad/s
  atmosphere: rally6
  aerodynamics: rally6
  # A westerly jet stream over the Cape (speed, and the azimuth it blows FROM): calm at the pad,
  # 40 m/s at 12 km, dying away by 50 km; above the last row there is no wind.
  wind:
    table:
      - [0 km, 0 m/s, 270 deg]
      - [12 km, 40 m/s, 260 deg]
      - [30 km, 10 m/s, 250 deg]
      - [50 km, 0 m/s, 250 deg]

integrator:
  method: rk4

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
    tilt:
      amplitude: -0.001 rad/s
      start: 10 s
      duration: 25 s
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
    thrust_ratio: 1
    diameter: 3 m
    intervals: 10
  - id: coast2
    duration: 10 s
    initial_mass: 10000 lb
    thrust_ratio: 1
    diameter: 3 m
    intervals: 10

targets:
  - vary: burn1.tilt.amplitude
    guesses: [-0.012, -0.015]
    at: coast2
    flight_path_angle: 0 rad
    tolerance: 2e-6
    max_iterations: 50
    goal_tolerance: 1e-6 rad

# Pins of this program's own output (ascent solve of this file), not an independent reference.
expect:
  targets:
    - {value: -0.01835503291510857 rad/s, rel_tolerance: 1e-6}
  final:
    time: {value: 290 s, tolerance: 1e-9 s}
    flight_path_angle: {value: 0, tolerance: 1e-6}
    speed: {value: 8.468295444378409 km/s, rel_tolerance: 1e-6}
    altitude: {value: 80.93064092125651 km, rel_tolerance: 1e-6}
    range: {value: 805.5521363013784 km, rel_tolerance: 1e-6}
    latitude: {value: 28.1835055428 deg, tolerance: 1e-5 deg}
    longitude: {value: -72.38432007 deg, tolerance: 1e-5 deg}
    crossrange: {value: 1.0110357923856936 km, tolerance: 0.001 km}
    inertial_speed: {value: 8.882141104441896 km/s, rel_tolerance: 1e-6}
  injection:
    inclination: {value: 28.5047701197 deg, tolerance: 1e-5 deg}
    raan: {value: 189.461859583 deg, tolerance: 1e-5 deg}
    perigee_altitude: {value: 80.93064092115313 km, rel_tolerance: 1e-6}
    apogee_altitude: {value: 5064.898768853802 km, rel_tolerance: 1e-6}
    orbit: closed
