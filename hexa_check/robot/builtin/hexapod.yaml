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
  # Peak force per actuator [N] (always N, whatever `units` says): a 400 W servo (about 1.3 N m rated,
  # 3.8 N m peak) on a ball screw of 10 mm lead gives 2 pi T / lead = 800 N rated, 2400 N peak;
  # 1500 N leaves a margin. Our choice, not a published machine. The servo (kp 2e5 N/m, kd 2e3 N s/m)
  # is the default for prismatic drives (hexa_check/robot/servo.py).
  force: 1500
controller: {rate_hz: 1000, stops: [path, independent]}
supervision:
  stop_threshold: 0.029
  release_threshold: 0.031
  reaction_time_s: 0.001
  escape: {linear_speed: 0.02, angular_speed: 12, lock: []}   # m/s, deg/s
# Masses [kg], centres of mass [file length unit, m here; body frame] and principal inertias about the
# centre of mass [kg m^2] (always kg and kg m^2). No published figures: our estimates for a hexapod of
# this size (legs 0.6 m at home). Slender bodies: I = m L^2 / 12 across, m r^2 / 2 along.
# - cylinder (frame: origin at the universal joint A_i, x along the leg): motor, gearbox and ball-screw
#   housing, 0.5 m, radius 40 mm, 3 kg, centre 0.2 m from A_i;
#   across 3 * 0.5^2 / 12 = 6.3e-2, along 3 * 0.04^2 / 2 = 2.4e-3.
# - piston (frame: origin at the spherical joint C_i, x along the leg, so the rod lies at -x): steel
#   tube 0.4 m, radius 15 mm, 1 kg, centre 0.2 m before C_i;
#   across 1 * 0.4^2 / 12 = 1.3e-2, along 1 * 0.015^2 / 2 = 1.1e-4.
# - platform: aluminium disc of radius 0.35 m (joints at 0.3 m), 15 mm thick: 15 kg;
#   Izz = m r^2 / 2 = 0.92, Ixx = Iyy = m r^2 / 4 = 0.46.
# - payload: a 10 kg load, a 0.2 m cube whose centre is 0.1 m below the platform (+z);
#   I = m a^2 / 6 = 6.7e-2.
dynamics:
  platform: {mass: 15, com: [0, 0, 0], inertia: [0.46, 0.46, 0.92]}
  cylinder: {mass: 3, com: [0.2, 0, 0], inertia: [2.4e-3, 6.3e-2, 6.3e-2]}
  piston: {mass: 1, com: [-0.2, 0, 0], inertia: [1.1e-4, 1.3e-2, 1.3e-2]}
  payload: {mass: 10, com: [0, 0, 0.1], inertia: [6.7e-2, 6.7e-2, 6.7e-2]}
