# controller rate 01750: YAML 1.1 reads octal 1000
# expect: 25: '01750' is 1000 in YAML 1.1 (octal)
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
limits:
  active_joint: [-30, 100]
  universal_cone: 70
  spherical_cone: 70
actuators:
  motion: {velocity: 180, acceleration: 1800, jerk: 60000}
  braking: {velocity: 180, acceleration: 3600, jerk: 120000}
controller: {rate_hz: 01750}
supervision:
  stop_threshold: 0.029
  release_threshold: 0.031
