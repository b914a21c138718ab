# inch is no length unit
# expect: 5: units.length
version: 1
robot: hexa
units: {length: inch, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
