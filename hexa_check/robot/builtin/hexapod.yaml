# The built-in robot `hexapod`: a 6-6 Gough-Stewart platform (6-UPS) on semi-regular hexagons.
#
# Where the numbers come from: the layout is Fichter's (Fichter 1986, "A Stewart platform-based
# manipulator: general theory and practical construction"): base joints in pairs at 0/120/240 deg
# +- alpha, platform joints at 60/180/300 deg +- beta, each base joint linked to the nearest
# platform joint of the neighbouring pair. Radii 0.5 m (base) and 0.3 m (platform) and
# alpha = beta = 10 deg are hexa-check's stated choice (docs/domain.md, "Other parallel robots"),
# a size of common positioning and motion hexapods; so are the stroke, the cones, the rates and
# the actuator figures. With these numbers I = 0.39 m at the home pose (z = 0.5 m) and, as Fichter
# showed, I -> 0 as the platform turns by +-90 deg about its normal, at every height.
# - stroke 0.4..1.1 m: wide enough that the +-90 deg yaw (legs up to 0.89 m at z = 0.5 m) lies
#   inside it, so a programme towards Fichter's singularity meets the index, not the stroke;
# - passive cones of 65 deg about the mounting normals (+z of base and platform): the legs lean at
#   34 deg at home and at 56 deg at yaw 90 deg, z = 0.5 m.
version: 1
architecture: 6-UPS
name: hexapod
description: 6-6 Gough-Stewart platform (6-UPS), Fichter's semi-regular layout
source: >-
  Fichter 1986 semi-regular 6-6 layout (base 0.5 m, platform 0.3 m, alpha = beta = 10 deg:
  hexa-check's choice); stroke, cones and actuator limits chosen by hexa-check
units: {length: m, angle: deg}
geometry:
  semi_regular:
    base_radius: 0.5
    base_half_angle: 10
    platform_radius: 0.3
    platform_half_angle: 10
home: [0, 0, 0.5, 0, 0, 0]
limits:
  stroke: [0.4, 1.1]
  universal_cone: 65
  spherical_cone: 65
# Linear actuators (ball screws): m/s, m/s^2, m/s^3. Braking with twice the acceleration and jerk.
actuators:
  motion: {velocity: 0.1, acceleration: 1.0, jerk: 20.0}
  braking: {velocity: 0.1, acceleration: 2.0, jerk: 40.0}
controller: {rate_hz: 1000, stops: [path, independent]}
supervision:
  stop_threshold: 0.029
  release_threshold: 0.031
  reaction_time_s: 0.001
  escape: {linear_speed: 0.02, angular_speed: 12, lock: []}   # m/s, deg/s
