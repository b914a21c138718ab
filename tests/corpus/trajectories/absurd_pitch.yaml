# a pitch of 1e300 deg (0.1.0: validated, SAFE)
# expect: 8: 1e+300 deg is absurd
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 1.0e+300, 0], speed: 100}
