# a robot file that does not exist
# expect: 4: no such robot file
version: 1
robot: no_such_robot.yaml
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
