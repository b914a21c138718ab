# a sample time repeated
# expect: 8: is not after the previous
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - samples: {times: [0, 0.1, 0.1], poses: [[0, 0, 420, 0, 0, 0], [1, 0, 420, 0, 0, 0], [2, 0, 420, 0, 0, 0]]}
