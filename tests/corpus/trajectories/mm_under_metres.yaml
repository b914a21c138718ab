# poses in millimetres under units.length m
# expect: 6: looks like millimetres
version: 1
robot: hexa
units: {length: m, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], duration: 1}
