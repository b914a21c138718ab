# a pose with five numbers
# expect: 8: expected a list of 6 numbers, got 5 items
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0], speed: 100}
