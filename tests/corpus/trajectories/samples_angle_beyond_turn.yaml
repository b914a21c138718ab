# a samples pose with pitch 400 deg
# expect: 8: poses[1]: pitch 400 deg is beyond +-360 deg
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - samples: {times: [0, 0.1], poses: [[0, 0, 420, 0, 0, 0], [0, 0, 420, 0, 400, 0]]}
