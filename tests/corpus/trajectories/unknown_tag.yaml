# a local tag on a segment (0.1.0 ignored it)
# expect: 8: unknown tag '!fast', expected no tag
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - !fast {linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}}
