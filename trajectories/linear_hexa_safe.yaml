# A 6-PUS linear-drive Hexa (built-in `linear_hexa`): moves and tilts that stay well inside its
# workspace (I >= 0.055 m, stop threshold 0.029 m).
version: 1
robot: linear_hexa
units: {length: mm, angle: deg}
start: [0, 0, 500, 0, 0, 0]
segments:
  - linear: {to: [40, 0, 560, 0, 0, 0], speed: 100}
  - linear: {to: [40, 30, 560, 10, 15, 10], speed: 100, angular_speed: 20}
  - dwell: 0.2
  - linear: {to: [0, 0, 500, 0, 0, 0], speed: 100, angular_speed: 20}
