# a robot in mm with the thresholds copied from the metre file (0.029 mm = 29 um)
# expect: 27: implausibly small for a robot with 400 mm rods
version: 1
name: bad
units: {length: mm, angle: deg}
geometry:
  paired_layout:
    base_radius: 200
    base_pair_spacing: 100
    platform_radius: 100
    platform_pair_spacing: 100
    platform_rotation: 60
    first_pair_angle: -90
  arm_length: 300
  rod_length: 400
elbow_branch: -1
home: [0, 0, 400, 0, 0, 0]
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
