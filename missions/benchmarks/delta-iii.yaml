# yaml-language-server: $schema=../../schemas/mission.schema.json
name: benchmark-delta-iii
description: >-
  Betts' Delta III launch to a geosynchronous transfer orbit (Practical Methods for Optimal Control
  Using Nonlinear Programming, 2nd ed., section 6.15; PSOPT's `launch` example flies the same data):
  nine solid boosters, a first and a second stage, in four stages of motion over a rotating
  spherical Earth, the final mass maximised into a = 24361.14 km, e = 0.7308, i = 28.5 deg, RAAN
  269.8 deg, argument of perigee 130.5 deg (true anomaly free). The published optimum is 7529.712 kg
  at t_f = 924.14 s (Betts; PSOPT 7529.661, YAPSS 7529.712, ASSET 7529.749). The steering is a pitch
  and a heading table per stage of motion (23 values with phase4's duration), started from a plain
  guess: pitch falling in straight lines from 89 deg at lift-off to -15 deg at the end, heading due
  east throughout, phase4 burning 650 s. From there the feasibility phase finds a feasible point
  (the guess reaches an apogee of 13 562 km against 35 786 km), then SLSQP the optimum: about
  7529.587 kg at t_f = 924.144 s.

flight:
  model: rotating_earth

environment:
  gravitational_parameter: 3.986012e14   # m^3/s^2, Betts' mu
  earth_radius: 6378145 m
  rotation_rate: 7.29211585e-5 rad/s       # Betts' omega (not the report's 7.292116e-5)
  j2: 0                                    # a spherical gravity field
  sea_level_pressure: 101325 Pa            # only divides p(h) in Eq. (6): no effect at thrust_ratio 1
  atmosphere: {model: exponential, density: 1.225 kg/m^3, scale_height: 7200 m}
  aerodynamics: {model: constant, drag_coefficient: 0.5, lift_slope: 0}

integrator:
  method: dopri5
  tolerance: 1e-10

launch_site:
  latitude: 28.5 deg      # geocentric
  longitude: 0 deg
  azimuth: 90 deg         # due east: the launch plane, and the default heading

stages:
  - id: phase1
    duration: 75.2 s
    initial_mass: 301454 kg
    mass_flow: 1723.2728050868184 kg/s
    vacuum_thrust: 4854100 N
    thrust_ratio: 1
    diameter: 4 m          # S = pi d^2 / 4 = 4 pi m^2
    intervals: 100         # rk4 only; dopri5 chooses its steps
    attitude:
      pitch: [[0 s, 89 deg], [25 s, 80 deg], [50 s, 65 deg], [75.2 s, 50 deg]]
      heading: [[0 s, 90 deg], [75.2 s, 90 deg]]
  - id: phase2
    duration: 75.2 s
    initial_mass: 158183.88505747126 kg
    mass_flow: 1044.6823795549035 kg/s
    vacuum_thrust: 2968600 N
    thrust_ratio: 1
    diameter: 4 m
    intervals: 100
    attitude:
      pitch: [[0 s, 50 deg], [37.6 s, 40 deg], [75.2 s, 30 deg]]
      heading: [[0 s, 90 deg], [75.2 s, 90 deg]]
  - id: phase3
    duration: 110.6 s
    initial_mass: 72783.77011494253 kg
    mass_flow: 366.0919540229885 kg/s
    vacuum_thrust: 1083100 N
    thrust_ratio: 1
    diameter: 4 m
    intervals: 100
    attitude:
      pitch: [[0 s, 30 deg], [55.3 s, 20 deg], [110.6 s, 10 deg]]
      heading: [[0 s, 90 deg], [110.6 s, 90 deg]]
  - id: phase4
    duration: 650 s        # a guess; optimised below, at most 700 s (stage 2's propellant)
    initial_mass: 23464 kg
    mass_flow: 24.02857142857143 kg/s
    vacuum_thrust: 110094 N
    thrust_ratio: 1
    diameter: 4 m
    intervals: 650
    attitude:             # nodes out to 700 s, the longest burn, so that every duration is steered
      pitch: [[0 s, 25 deg], [220 s, 10 deg], [440 s, -5 deg], [700 s, -15 deg]]
      heading: [[0 s, 90 deg], [700 s, 90 deg]]

# Every node angle varies: pitch from 0 to 90 deg (phase4, past circular speed, may point below
# the horizon: -45 to 60 deg), heading from 45 to 135 deg. Node times stay where they are.
optimize:
  maximize: final_mass
  vary:
    - {path: phase1.attitude.pitch.1, start: 89 deg, min: 0 deg, max: 90 deg}
    - {path: phase1.attitude.pitch.2, start: 80 deg, min: 0 deg, max: 90 deg}
    - {path: phase1.attitude.pitch.3, start: 65 deg, min: 0 deg, max: 90 deg}
    - {path: phase1.attitude.pitch.4, start: 50 deg, min: 0 deg, max: 90 deg}
    - {path: phase1.attitude.heading.1, start: 90 deg, min: 45 deg, max: 135 deg}
    - {path: phase1.attitude.heading.2, start: 90 deg, min: 45 deg, max: 135 deg}
    - {path: phase2.attitude.pitch.1, start: 50 deg, min: 0 deg, max: 90 deg}
    - {path: phase2.attitude.pitch.2, start: 40 deg, min: 0 deg, max: 90 deg}
    - {path: phase2.attitude.pitch.3, start: 30 deg, min: 0 deg, max: 90 deg}
    - {path: phase2.attitude.heading.1, start: 90 deg, min: 45 deg, max: 135 deg}
    - {path: phase2.attitude.heading.2, start: 90 deg, min: 45 deg, max: 135 deg}
    - {path: phase3.attitude.pitch.1, start: 30 deg, min: 0 deg, max: 90 deg}
    - {path: phase3.attitude.pitch.2, start: 20 deg, min: 0 deg, max: 90 deg}
    - {path: phase3.attitude.pitch.3, start: 10 deg, min: 0 deg, max: 90 deg}
    - {path: phase3.attitude.heading.1, start: 90 deg, min: 45 deg, max: 135 deg}
    - {path: phase3.attitude.heading.2, start: 90 deg, min: 45 deg, max: 135 deg}
    - {path: phase4.attitude.pitch.1, start: 25 deg, min: -45 deg, max: 60 deg}
    - {path: phase4.attitude.pitch.2, start: 10 deg, min: -45 deg, max: 60 deg}
    - {path: phase4.attitude.pitch.3, start: -5 deg, min: -45 deg, max: 60 deg}
    - {path: phase4.attitude.pitch.4, start: -15 deg, min: -45 deg, max: 60 deg}
    - {path: phase4.attitude.heading.1, start: 90 deg, min: 45 deg, max: 135 deg}
    - {path: phase4.attitude.heading.2, start: 90 deg, min: 45 deg, max: 135 deg}
    - {path: phase4.duration, start: 650 s, min: 300 s, max: 700 s}
  constraints:
    - {at: phase4, semi_major_axis: 24361.14 km, tolerance: 0.1 km}
    - {at: phase4, eccentricity: 0.7308, tolerance: 1e-6}
    - {at: phase4, inclination: 28.5 deg, tolerance: 1e-4 deg}
    - {at: phase4, raan: 269.8 deg, tolerance: 1e-4 deg}
    - {at: phase4, argument_of_perigee: 130.5 deg, tolerance: 1e-4 deg}

# A regression guard (this program's optimum, 0.125 kg below Betts' 7529.712 kg; the output of
# this program, checked independently by cli.reflight), and the orbit.
expect:
  final:
    mass: {value: 7529.587 kg, tolerance: 0.05 kg}
    time: {value: 924.144 s, tolerance: 0.01 s}
  injection:
    semi_major_axis: {value: 24361.14 km, tolerance: 0.1 km}
    eccentricity: {value: 0.7308, tolerance: 1e-6}
    inclination: {value: 28.5 deg, tolerance: 1e-4 deg}
    raan: {value: 269.8 deg, tolerance: 1e-4 deg}
    argument_of_perigee: {value: 130.5 deg, tolerance: 1e-4 deg}
