# a full yaw turn timed by angular_speed (was a two-line Ruckig message with a jerk of -1.7e16)
# expect: 8: split the move into 4 linear moves
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [0, 0, 420, 0, 0, 360], angular_speed: 30}
