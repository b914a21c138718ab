# infinity in a target
# expect: 8: expected a finite number
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, .inf], duration: 1}
