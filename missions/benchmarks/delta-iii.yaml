# yaml-language-server: $schema=../../schemas/mission.schema.json
name: benchmark-delta-iii
description: >-
  Betts' Delta III launch to a geosynchronous transfer orbit (Practical Methods for Optimal Control
  Using Nonlinear Programming, 2nd ed., section 6.15; PSOPT's `launch` example flies the same data):
  nine solid boosters, a first and a second stage, in four stages of motion over a rotating
  spherical Earth. This file is the benchmark's flight with a hand-made steering guess (pitch and
  heading node tables); the optimum Betts publishes maximises the final mass, 7529.712 kg at
  t_f = 924.14 s, into a = 24361.14 km, e = 0.7308, i = 28.5 deg, RAAN 269.8 deg, argument of
  perigee 130.5 deg. The steering below is a hand-tuned guess (pitch and heading nodes, rounded
  after a throw-away Nelder-Mead search on the orbit elements); with phase4's guessed 650 s it
  ends at 7845.43 kg in a = 18022.7 km, e = 0.63600 (perigee 182.2 km, apogee 23107 km),
  i = 28.524 deg, RAAN 269.755 deg, argument of perigee 129.793 deg: the plane and the line of
  apsides are nearly Betts', the apogee is short by the 13 s of burn the optimum adds (flown
  663.14 s, the same steering gives a = 21738 km). No angle of attack above 10 deg at q >= 1 kPa
  (no warning); max q 35.3 kPa at 55 s, max acceleration 3.80 g. No expect block yet: the
  optimize block and what it must reach come with the optimiser.

# The data (Betts section 6.15; the same numbers in PSOPT examples/launch):
#   solid booster (x9): 19290 kg each, 17010 kg of it propellant (dry 2280 kg), 628500 N, 75.2 s
#   stage 1:           104380 kg, 95550 kg propellant (dry 8830 kg), 1083100 N, 261 s
#   stage 2:            19300 kg, 16820 kg propellant (dry 2480 kg), 110094 N, 700 s (at most)
#   payload:             4164 kg
# Thrust is constant (no back-pressure loss: thrust_ratio 1, whatever the atmosphere's pressure);
# each engine group's mass flow is its propellant over its burn time:
#   booster 17010 / 75.2 = 226.1968085106383 kg/s, stage 1 95550 / 261 = 366.0919540229885 kg/s,
#   stage 2 16820 / 700 = 24.02857142857143 kg/s.
# The numbers below were computed in exact rational arithmetic, then written as the shortest
# decimal that reads back to the nearest double.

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
  # 0 - 75.2 s: six boosters and stage 1 burn; the other three boosters are carried unlit.
  #   initial mass 4164 + 19300 + 104380 + 9 x 19290 = 301454 kg
  #   mass flow 6 x 17010 / 75.2 + 95550 / 261 = 14092925/8178 = 1723.2728050868184 kg/s
  #   thrust 6 x 628500 + 1083100 = 4854100 N
  - id: phase1
    duration: 75.2 s
    initial_mass: 301454 kg
    mass_flow: 1723.2728050868184 kg/s
    vacuum_thrust: 4854100 N
    thrust_ratio: 1
    diameter: 4 m          # S = pi d^2 / 4 = 4 pi m^2
    intervals: 100         # rk4 only; dopri5 chooses its steps
    attitude:
      pitch: [[0 s, 90 deg], [10 s, 90 deg], [75.2 s, 28 deg]]
      heading: [[0 s, 90 deg], [75.2 s, 90.6 deg]]
  # 75.2 - 150.4 s: the six spent boosters dropped (6 x 2280 = 13680 kg); three boosters and stage 1 burn.
  #   initial mass 301454 - 1723.2728... x 75.2 - 13680 = 13761998/87 = 158183.88505747126 kg
  #   mass flow 3 x 17010 / 75.2 + 95550 / 261 = 17086825/16356 = 1044.6823795549035 kg/s
  #   thrust 3 x 628500 + 1083100 = 2968600 N
  - id: phase2
    duration: 75.2 s
    initial_mass: 158183.88505747126 kg
    mass_flow: 1044.6823795549035 kg/s
    vacuum_thrust: 2968600 N
    thrust_ratio: 1
    diameter: 4 m
    intervals: 100
    attitude:
      pitch: [[0 s, 28 deg], [75.2 s, 26 deg]]
      heading: [[0 s, 90.6 deg], [75.2 s, 90.6 deg]]
  # 150.4 - 261 s: the last three spent boosters dropped (3 x 2280 = 6840 kg); stage 1 alone.
  #   initial mass 158183.885... - 1044.682... x 75.2 - 6840 = 6332188/87 = 72783.77011494253 kg
  #   mass flow 95550 / 261 = 31850/87 = 366.0919540229885 kg/s
  #   thrust 1083100 N; it ends at 4164 + 19300 + 8830 = 32294 kg, stage 1 empty
  - id: phase3
    duration: 110.6 s
    initial_mass: 72783.77011494253 kg
    mass_flow: 366.0919540229885 kg/s
    vacuum_thrust: 1083100 N
    thrust_ratio: 1
    diameter: 4 m
    intervals: 100
    attitude:
      pitch: [[0 s, 26 deg], [110.6 s, 18 deg]]
      heading: [[0 s, 90.6 deg], [110.6 s, 93 deg]]
  # from 261 s: stage 1's dry mass dropped (8830 kg); stage 2 to a free final time (at most 700 s).
  #   initial mass 32294 - 8830 = 4164 + 19300 = 23464 kg
  #   mass flow 16820 / 700 = 841/35 = 24.02857142857143 kg/s
  #   thrust 110094 N; the duration is the guess the optimiser starts from
  - id: phase4
    duration: 650 s
    initial_mass: 23464 kg
    mass_flow: 24.02857142857143 kg/s
    vacuum_thrust: 110094 N
    thrust_ratio: 1
    diameter: 4 m
    intervals: 650
    attitude:
      pitch: [[0 s, 19 deg], [325 s, 6 deg], [650 s, 0 deg]]
      heading: [[0 s, 92.5 deg], [650 s, 111 deg]]
