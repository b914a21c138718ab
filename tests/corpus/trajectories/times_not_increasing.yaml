# sample times go back
# expect: 9: expected strictly increasing times
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - samples:
      times: [0, 0.5, 0.4]
      poses: [[0, 0, 420, 0, 0, 0], [1, 0, 420, 0, 0, 0], [2, 0, 420, 0, 0, 0]]
