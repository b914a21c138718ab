# a start roll of 400 deg
# expect: 6: roll 400 deg is beyond +-360 deg
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 400, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
