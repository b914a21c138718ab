# a joint move with 'sped' for 'speed'
# expect: 8: did you mean 'speed'
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - joint: {to: [40, 40, 40, 40, 40, 40], sped: 0.5}
