# a circular move with 'vias' for 'via'
# expect: 8: did you mean 'via'
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - circular: {via: [30, 30, 420, 0, 0, 0], vias: 1, to: [60, 0, 420, 0, 0, 0], speed: 100}
