# a programme rate below the robot's controller rate (1 kHz): sampling more coarsely weakens the gate
# expect: 9: rate: 1 Hz is below the controller rate of robot builtin:hexa (1000 Hz)
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
rate: 1
