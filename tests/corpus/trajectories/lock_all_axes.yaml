# all six axes locked
# expect: 9: all six axes locked
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
lock: [x, y, z, roll, pitch, yaw]
