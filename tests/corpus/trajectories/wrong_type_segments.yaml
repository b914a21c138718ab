# segments is a mapping, not a list
# expect: 7: segments: expected a non-empty list
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments: {linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}}
