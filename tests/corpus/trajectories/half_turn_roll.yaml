# a 180 deg roll in one move (either way round is as short)
# expect: 8: roll changes by 180 deg in one move (180 deg or more)
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [0, 0, 420, 180, 0, 0], duration: 2}
