# The built-in robot `linear_hexa`: a 6-PUS linear-drive Hexa (a Hexaglide-type robot with
# vertical rails): the Hexa's paired layout with each revolute drive replaced by a slider.
#
# Where the numbers come from: the base layout is the built-in `hexa`'s paired layout (pairs on the
# sides of a triangle, 0.1 m apart; SchapplM/robotics-toolbox's 6-RUS example, Pierrot 1990) at
# radius 0.25 m, with one vertical rail per leg (direction +z, towards the platform); rods 0.4 m,
# platform pairs at radius 0.1 m, 0.1 m apart, rotated 60 deg. Rails, rods, slider range, cones
# and actuator figures are hexa-check's choice, not a published machine. The sliders sit below
# their platform joints (slider_branch -1). With these numbers I = 0.066 m at home (z = 0.5 m), falling
# below 0.029 m as the platform pitches by about 57 deg.
version: 1
architecture: 6-PUS
name: linear_hexa
description: 6-PUS linear-drive Hexa, vertical rails on the Hexa's paired layout
source: >-
  the built-in hexa's paired layout (SchapplM/robotics-toolbox 6-RUS example, Pierrot 1990) at
  0.25 m with vertical rails; rod 0.4 m; slider range, cones and actuator limits chosen by hexa-check
units: {length: m, angle: deg}
geometry:
  legs:
    - {rail_point: [0.05, -0.25, 0], rail_direction: [0, 0, 1], rod_length: 0.4, platform_joint: [0.0616025, -0.0933013, 0]}
    - {rail_point: [-0.05, -0.25, 0], rail_direction: [0, 0, 1], rod_length: 0.4, platform_joint: [-0.0616025, -0.0933013, 0]}
    - {rail_point: [0.191506, 0.168301, 0], rail_direction: [0, 0, 1], rod_length: 0.4, platform_joint: [0.05, 0.1, 0]}
    - {rail_point: [0.241506, 0.0816987, 0], rail_direction: [0, 0, 1], rod_length: 0.4, platform_joint: [0.111603, -0.00669873, 0]}
    - {rail_point: [-0.241506, 0.0816987, 0], rail_direction: [0, 0, 1], rod_length: 0.4, platform_joint: [-0.111603, -0.00669873, 0]}
    - {rail_point: [-0.191506, 0.168301, 0], rail_direction: [0, 0, 1], rod_length: 0.4, platform_joint: [-0.05, 0.1, 0]}
slider_branch: -1
home: [0, 0, 0.5, 0, 0, 0]
limits:
  slider: [-0.1, 0.45]
  universal_cone: 70
  spherical_cone: 70
# Linear actuators (ball screws): m/s, m/s^2, m/s^3. Braking with twice the acceleration and jerk.
actuators:
  motion: {velocity: 0.2, acceleration: 2.0, jerk: 40.0}
  braking: {velocity: 0.2, acceleration: 4.0, jerk: 80.0}
  # Peak force per slider [N] (always N): a 200 W servo (about 1.9 N m peak) on a ball screw of
  # 20 mm lead gives 2 pi T / lead = 600 N; 300 N leaves a margin. Our choice. The servo (kp 2e5 N/m,
  # kd 2e3 N s/m) is the default for prismatic drives (hexa_check/robot/servo.py).
  force: 300
controller: {rate_hz: 1000, stops: [path, independent]}
supervision:
  stop_threshold: 0.029
  release_threshold: 0.031
  reaction_time_s: 0.001
  escape: {linear_speed: 0.02, angular_speed: 12, lock: []}   # m/s, deg/s
# Masses [kg], centres of mass [file length unit, m here; body frame] and principal inertias about the
# centre of mass [kg m^2] (always kg and kg m^2). No published figures: our estimates, the built-in
# hexa's rod, platform and payload (robot/builtin/hexa.yaml) with a slider for each arm.
# - slider (frame: origin at the universal joint B_i on the carriage, x along the rail): a linear-guide
#   carriage with the joint's fork, 0.5 kg, a 60 mm block: I = m a^2 / 6 = 3.0e-4.
# - rod (frame: origin at B_i, x along the rod): carbon tube 0.4 m, 12 mm, plus ball cups: 0.1 kg;
#   across 0.1 * 0.4^2 / 12 = 1.3e-3, along 0.1 * 0.006^2 / 2 = 1.8e-6.
# - platform: aluminium plate of radius 0.12 m (joints at 0.1 m), 0.5 kg;
#   disc: Izz = m r^2 / 2 = 3.6e-3, Ixx = Iyy = m r^2 / 4 = 1.8e-3.
# - payload: a 0.5 kg tool, an 80 mm cube whose centre is 50 mm below the platform (+z);
#   I = m a^2 / 6 = 5.3e-4.
dynamics:
  platform: {mass: 0.5, com: [0, 0, 0], inertia: [1.8e-3, 1.8e-3, 3.6e-3]}
  slider: {mass: 0.5, com: [0, 0, 0], inertia: [3.0e-4, 3.0e-4, 3.0e-4]}
  rod: {mass: 0.1, com: [0.2, 0, 0], inertia: [1.8e-6, 1.3e-3, 1.3e-3]}
  payload: {mass: 0.5, com: [0, 0, 0.05], inertia: [5.3e-4, 5.3e-4, 5.3e-4]}
