# a joint move with five joint angles
# expect: 8: segments[0].joint.to: expected a list of 6 numbers
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - joint: {to: [40, 40, 40, 40, 40], speed: 0.5}
