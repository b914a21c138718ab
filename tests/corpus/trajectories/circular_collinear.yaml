# a circular move whose via point lies on the line from the start to 'to'
# expect: 8: segments[0].circular.via: the start, via and to positions lie on one line
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - circular: {via: [30, 0, 420, 0, 0, 0], to: [60, 0, 420, 0, 0, 0], speed: 100}
