# a tool 5000 m from the platform (before: loaded; the first trajectory failed at its start)
# expect: 18: tool: 5000 m is absurd
version: 1
name: bad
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
tool: [0, 0, 5000.0, 0, 0, 0]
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
