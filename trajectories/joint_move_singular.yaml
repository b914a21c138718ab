# Joint moves between two safe poses (I about 0.036 m and 0.034 m). The straight line between them
# stays clear (lowest I 0.0336 m as a linear move between them), but the joint-interpolated motion
# (ptp: every joint on a straight line in joint space, synchronised) swings the platform through
# the singular region: its lowest I is about 0.020 m, at 57 % of the move. hexa-check samples a
# joint move by direct kinematics, so the dip is found. Unsafe on purpose.
version: 1
name: joint_move_singular
description: ptp and joint moves between two safe poses whose joint-space path crosses I < 0.029 m
robot: hexa
units: {length: mm, angle: deg}
start: [-65, -20, 456, 31, -1.5, -21.5]
segments:
  - ptp: {to: [139, 110, 379, -19.5, 40, -5.5], speed: 0.2, name: ptp across}
  - dwell: 0.5
  - joint: {to: [37.917, 45.836, 60.983, 60.559, 35.401, 49.287], angular_speed: 30, name: joints back}
