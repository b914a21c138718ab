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
  # Peak torque per actuator [N m] (always N m, whatever `units` says): a 400 W servo (about
  # 3.8 N m peak) behind a 10:1 gearbox gives about 38 N m; 30 N m leaves a margin. Our choice.
  torque: 30
# The controller's rate sets the floor of the gate: validate never samples more coarsely.
# stops: the stop models the controller may perform; every one listed is checked (path: the
# supervisor's controlled stop along the programmed path; independent: the emergency stop, each
# axis on its own); a programme or a configuration may add more, never remove one.
controller: {rate_hz: 1000, stops: [path, independent]}
supervision:
  # Thresholds in the file's length unit; below 1/1000 of the shortest rod is refused as a unit slip.
  stop_threshold: 0.029
  release_threshold: 0.031
  # Seconds from the controller cycle that sees I below stop_threshold to the start of the stop
  # (ISO 13855: stopping time = reaction + braking). The programme runs on meanwhile. Default:
  # one controller period, the earliest a supervisor can react (it commands the stop at the next
  # cycle); give your controller's figure, including the drive's reaction.
  reaction_time_s: 0.001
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
