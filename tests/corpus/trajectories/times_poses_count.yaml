# three times but two poses
# expect: 8: 3 times but 2 poses
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - samples: {times: [0, 0.1, 0.2], poses: [[0, 0, 420, 0, 0, 0], [1, 0, 420, 0, 0, 0]]}
