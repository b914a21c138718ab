# a dwell of ten years
# expect: 8: expected a number <= 86400
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - dwell: 3.2e+8
