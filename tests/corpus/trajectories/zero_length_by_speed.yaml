# a move to where the robot already is, timed by speed
# expect: 8: zero length
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [0, 0, 420, 0, 0, 0], speed: 100}
