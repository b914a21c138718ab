# a linear move without a target
# expect: 8: missing key 'to'
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {speed: 100}
