# A tilted-tool pass: the programme tilts the platform by 20 deg in roll and pitch at once,
# which takes it through a region where I < 0.029 m (the supervisor would stop it there).
# The pass tolerates 15 mm in z and 4 deg in roll and pitch (`free`): room for a reshape.
version: 1
name: singular_crossing
description: Tilted deburring pass that crosses the singular region
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 450, 0, 0, 0]
segments:
  - linear: {to: [0, 0, 440, 10, 10, 0], speed: 50, angular_speed: 30, name: tilt in}
  - linear: {to: [20, 0, 430, 20, 20, 0], speed: 50, angular_speed: 20, name: deburr pass, free: {z: 15, roll: 4, pitch: 4}}
  - dwell: 0.2
  - linear: {to: [0, 0, 450, 0, 0, 0], speed: 100, angular_speed: 40, name: back to level}
