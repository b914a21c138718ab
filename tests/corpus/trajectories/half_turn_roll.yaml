# a 180 deg roll in one move (either way round is as short)
# expect: 8: the move rotates by a half turn (180 deg)
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [0, 0, 420, 180, 0, 0], duration: 2}
