# Test robot: the built-in hexa with weak drives (6 N m instead of 30 N m) and stiff servos
# (kp 30000 N m/rad), so that it trips where the kinematic backend does but brakes slower.
# The built-in default robot `hexa`: a 6-RUS Hexa with Pierrot's paired layout.
#
# Where the numbers come from (the Braunschweig Hexa's dimensions are not published):
# - base: three drive-axis pairs on the sides of a triangle, pair centres at radius 0.2 m, 0.1 m
#   between the two joints of a pair; arm 0.3 m, rod 0.4 m: the public 6-RUS Hexa example of
#   SchapplM/robotics-toolbox (examples_tests/ParRob/ParRob_class_example_6RUS_Hexa.m).
# - platform: the same paired layout at radius 0.1 m, rotated 60 deg so that the two legs of a
#   drive pair go to two different platform pairs (Pierrot et al. 1990). With these numbers the
#   index at the home pose is 0.059 m, it grows with +z (paper section 5), and tilting the
#   platform by about 25-30 deg brings it below the paper's 0.029 m.
# - limits, rate and actuator figures are our choice for a robot of this size (0.3 m arms):
#   active joints -30..100 deg and 70 deg passive-joint cones keep the legs away from inverse
#   singularities (the paper's Hexa is limited the same way; near the +z boundary it is the
#   universal-joint cone that binds); they do not exclude the regions where I < 0.029 m.
version: 1
name: hexa_weak_drives
description: The built-in Hexa with 6 N m drives and stiff servos (test robot for the physics backend)
source: >-
  SchapplM/robotics-toolbox 6-RUS Hexa example (base 0.2/0.1 m, arm 0.3 m, rod 0.4 m);
  platform 0.1/0.1 m rotated 60 deg (Pierrot 1990 layout); limits chosen by hexa-check
units: {length: m, angle: deg}
geometry:
  paired_layout:
    base_radius: 0.2
    base_pair_spacing: 0.1
    platform_radius: 0.1
    platform_pair_spacing: 0.1
    platform_rotation: 60
    first_pair_angle: -90
  arm_length: 0.3
  rod_length: 0.4
elbow_branch: -1
home: [0, 0, 0.4, 0, 0, 0]
limits:
  active_joint: [-30, 100]
  universal_cone: 70
  spherical_cone: 70
actuators:
  motion: {velocity: 180, acceleration: 1800, jerk: 60000}
  braking: {velocity: 180, acceleration: 3600, jerk: 120000}
  # Peak torque per actuator [N m] (always N m, whatever `units` says): a 400 W servo (about
  # 3.8 N m peak) behind a 10:1 gearbox gives about 38 N m; 30 N m leaves a margin. Our choice.
  torque: 6
  servo: {stiffness: 30000, damping: 100, tracking_tolerance: 0.001}
controller: {rate_hz: 1000}
supervision:
  stop_threshold: 0.029
  release_threshold: 0.031
  escape: {linear_speed: 0.02, angular_speed: 12, lock: []}   # m/s, deg/s
# Masses [kg], centres of mass [file length unit, m here; body frame] and principal inertias about the
# centre of mass [kg m^2] (always kg and kg m^2). No published figures: our estimates for a robot of this size.
# Arm frame and rod frame: x along the body (arm: from the drive axis to the elbow; rod: from the
# elbow to the platform joint). Slender bodies: I = m L^2 / 12 across, m r^2 / 2 along.
# - arm: aluminium tube 0.3 m, 30 mm x 2 mm (~0.45 kg/m) plus joint hardware: 0.4 kg;
#   across 0.4 * 0.3^2 / 12 = 3.0e-3, along 0.4 * 0.015^2 / 2 = 4.5e-5.
# - rod: carbon tube 0.4 m, 12 mm (~0.15 kg/m) plus ball cups: 0.1 kg;
#   across 0.1 * 0.4^2 / 12 = 1.3e-3, along 0.1 * 0.006^2 / 2 = 1.8e-6.
# - platform: aluminium plate of radius 0.12 m (joints at 0.1 m), 0.5 kg;
#   disc: Izz = m r^2 / 2 = 3.6e-3, Ixx = Iyy = m r^2 / 4 = 1.8e-3.
# - payload: a 0.5 kg tool, an 80 mm cube whose centre is 50 mm below the platform (+z);
#   I = m a^2 / 6 = 5.3e-4.
dynamics:
  platform: {mass: 0.5, com: [0, 0, 0], inertia: [1.8e-3, 1.8e-3, 3.6e-3]}
  arm: {mass: 0.4, com: [0.15, 0, 0], inertia: [4.5e-5, 3.0e-3, 3.0e-3]}
  rod: {mass: 0.1, com: [0.2, 0, 0], inertia: [1.8e-6, 1.3e-3, 1.3e-3]}
  payload: {mass: 0.5, com: [0, 0, 0.05], inertia: [5.3e-4, 5.3e-4, 5.3e-4]}
