# a tool offset with five numbers
# expect: 7: tool: expected a list of 6 numbers
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
tool: [0, 0, 80, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
