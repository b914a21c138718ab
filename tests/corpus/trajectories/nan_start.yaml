# NaN in the start pose
# expect: 6: expected a finite number
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, .nan, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
