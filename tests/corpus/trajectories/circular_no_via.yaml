# a circular move without a via point
# expect: 8: segments[0].circular: missing key 'via'
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - circular: {to: [60, 0, 420, 0, 0, 0], speed: 100}
