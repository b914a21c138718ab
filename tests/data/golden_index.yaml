# Golden-report input: a slow tilt in roll and pitch into the region where I < 0.029 m and back.
version: 1
name: golden_index
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 430, 10, 10, 0]
segments:
  - linear: {to: [0, 0, 430, 20, 20, 0], angular_speed: 40, name: tilt in}
  - linear: {to: [0, 0, 430, 10, 10, 0], angular_speed: 40, name: tilt out}
