# a full yaw turn with a duration (the slerp would hold still for 2 s)
# expect: 8: yaw changes by 360 deg in one move (a full turn)
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [0, 0, 420, 0, 0, 360], duration: 2}
