# yaml-language-server: $schema=../../schemas/mission.schema.json
name: benchmark-ssto-longuski
description: >-
  Longuski's single-stage-to-orbit ascent from the Earth (Longuski, Guzman and Prussing, Optimal
  Control with Aerospace Applications, Springer 2014, pp. 222-226), as the Dymos example ssto_earth
  poses it: F = 2.1 MN, I_sp 265.2 s, m0 = 117 000 kg, C_D 0.5, S = 7.069 m^2, rho = 1.225
  e^(-y/8440 m), a flat Earth with constant g = 9.80665 m/s^2, from rest to y = 185 km, v_x =
  7796.6961 m/s, v_y = 0 in minimum time. Dymos finds t_f = 143 s (its test holds it to 0.5 s).
  ascent has no flat-Earth model; a sphere of R = 1e9 m with mu = g R^2 is one to this problem's
  precision: over the 111 km downrange the local vertical turns by 1.1e-4 rad and g falls by
  2 y / R = 3.7e-4 at 185 km, and R = 1e10 m moves the optimum by 6e-5 s. The drag is the
  physical one, D = 1/2 rho |v|^2 C_D S against the velocity, where the Dymos example takes each
  component's square (v_x^2, v_y^2): ascent's drag is the larger, so its t_f is longer, 143.59 s.
  The steering is the body axis's elevation in 11 nodes of a stretched table (fractions of the
  burn), linear between them, where the optimal control is the linear-tangent law (6 nodes give
  143.5932 s, 21 give 143.5899 s), started from a plain guess: pitch falling in a straight line
  from 85 deg to -45 deg over a 140 s burn. IPOPT reaches the optimum from there in 527 flights;
  SLSQP stops short of it at 143.612 s (FTOL_REACHED), which is why this mission names IPOPT.
flight:
  model: rotating_earth
environment:
  gravitational_parameter: 9.80665e18   # m^3/s^2: g R^2, so g = 9.80665 m/s^2 at the surface
  earth_radius: 1e9 m                  # a flat Earth to this problem's precision (see above)
  rotation_rate: 0 rad/s
  j2: 0
  atmosphere: {model: exponential, density: 1.225 kg/m^3, scale_height: 8440 m}
  aerodynamics: {model: constant, drag_coefficient: 0.5, lift_slope: 0}
integrator:
  method: dopri5
  tolerance: 1e-12
launch_site:
  latitude: 0 deg
  longitude: 0 deg
  azimuth: 90 deg
stages:
  - id: burn
    duration: 140 s
    initial_mass: 117000 kg
    mass_flow: 807.4675894621604 kg/s
    vacuum_thrust: 2.1e6 N
    diameter: 3.000088388986709 m   # S = pi d^2 / 4 = 7.069 m^2
    intervals: 100   # used by rk4 only
    attitude:
      pitch: [[0, 85 deg], [0.1, 72 deg], [0.2, 59 deg], [0.3, 46 deg], [0.4, 33 deg], [0.5, 20 deg], [0.6, 7 deg], [0.7, -6 deg], [0.8, -19 deg], [0.9, -32 deg], [1, -45 deg]]
      heading: [[0, 90 deg], [1, 90 deg]]
      stretch: true
optimize:
  minimize: final_time
  vary:
    - {path: burn.duration, start: 140 s, min: 100 s, max: 144.8 s}
    - {path: burn.attitude.pitch.1, start: 85 deg, min: -89 deg, max: 90 deg}
    - {path: burn.attitude.pitch.2, start: 72 deg, min: -89 deg, max: 90 deg}
    - {path: burn.attitude.pitch.3, start: 59 deg, min: -89 deg, max: 90 deg}
    - {path: burn.attitude.pitch.4, start: 46 deg, min: -89 deg, max: 90 deg}
    - {path: burn.attitude.pitch.5, start: 33 deg, min: -89 deg, max: 90 deg}
    - {path: burn.attitude.pitch.6, start: 20 deg, min: -89 deg, max: 90 deg}
    - {path: burn.attitude.pitch.7, start: 7 deg, min: -89 deg, max: 90 deg}
    - {path: burn.attitude.pitch.8, start: -6 deg, min: -89 deg, max: 90 deg}
    - {path: burn.attitude.pitch.9, start: -19 deg, min: -89 deg, max: 90 deg}
    - {path: burn.attitude.pitch.10, start: -32 deg, min: -89 deg, max: 90 deg}
    - {path: burn.attitude.pitch.11, start: -45 deg, min: -89 deg, max: 90 deg}
  constraints:
    - {at: burn, altitude: 185 km, tolerance: 1 m}
    - {at: burn, speed: 7796.6961 m/s, tolerance: 0.001 m/s}
    - {at: burn, flight_path_angle: 0 deg, tolerance: 1e-7 rad}
  method: ipopt

# A regression guard: this program's own optimum (Dymos: 143 s with its component-wise drag, see
# the description), and the target it meets.
expect:
  final:
    time: {value: 143.5927 s, tolerance: 0.001 s}
    altitude: {value: 185 km, tolerance: 1 m}
    speed: {value: 7796.6961 m/s, tolerance: 0.001 m/s}
    flight_path_angle: {value: 0 rad, tolerance: 1e-7 rad}
