# a ptp move without speed, angular_speed or duration
# expect: 8: segments[0].ptp: no timing
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - ptp: {to: [0, 0, 450, 0, 0, 0]}
