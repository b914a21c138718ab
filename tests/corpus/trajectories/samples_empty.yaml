# a samples step without rows (before: no line)
# expect: 8: 0 sample(s); expected at least 2
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - samples: {times: [], poses: []}
