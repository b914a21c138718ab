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
name: hexa
description: Hexa 6-RUS parallel robot, paired layout (default robot of hexa-check)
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
controller: {rate_hz: 1000}
supervision:
  stop_threshold: 0.029
  release_threshold: 0.031
  escape: {linear_speed: 0.02, angular_speed: 12, lock: []}   # m/s, deg/s
