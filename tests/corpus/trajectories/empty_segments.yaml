# an empty segment list
# expect: 7: got an empty list
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments: []
