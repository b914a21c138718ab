# start is a text, not six numbers
# expect: 6: start: expected a list of 6 numbers
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: zero
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
