# first sample away from the current pose
# expect: 8: expected the first sample at the current pose
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - samples: {times: [0, 0.1], poses: [[50, 0, 420, 0, 0, 0], [51, 0, 420, 0, 0, 0]]}
