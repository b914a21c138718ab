# a joint move to a joint angle beyond the robot's joint limits
# expect: 8: joint 3 at 120 deg is outside its limits
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - joint: {to: [40, 40, 120, 40, 40, 40], speed: 0.5}
