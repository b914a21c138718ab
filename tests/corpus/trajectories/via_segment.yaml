# a via move (not in format 1)
# expect: 8: 'via' moves are not supported
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - via: {to: [10, 0, 420, 0, 0, 0]}
