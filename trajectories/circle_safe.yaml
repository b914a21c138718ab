# A circular move: a half circle of radius 60 mm in a level plane through a via point, then a
# quarter arc back over the centre with a 20 deg yaw turn by slerp. Stays clear of the singular
# region (lowest I about 0.06 m); hexa-check samples the arc exactly (every sample on the circle).
version: 1
name: circle_safe
description: Half circle and quarter arc through via points, 150 mm/s along the arc
robot: hexa
units: {length: mm, angle: deg}
start: [-60, 0, 450, 0, 0, 0]
segments:
  - circular: {via: [0, 60, 450, 0, 0, 0], to: [60, 0, 450, 0, 0, 0], speed: 150, name: half circle}
  - dwell: 0.2
  - circular: {via: [42.43, -42.43, 450, 0, 0, 0], to: [0, -60, 450, 0, 0, 20], speed: 150, angular_speed: 45, name: quarter arc}
  - linear: {to: [-60, 0, 450, 0, 0, 0], speed: 150, angular_speed: 45, name: back}
