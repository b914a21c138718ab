# A 6-PUS linear-drive Hexa (built-in `linear_hexa`) pitching its platform to 60 deg: I falls from
# 0.066 m to below the stop threshold 0.029 m (at about 57 deg) inside every limit: unsafe.
version: 1
robot: linear_hexa
units: {length: mm, angle: deg}
start: [0, 0, 500, 0, 0, 0]
segments:
  - linear: {to: [0, 0, 500, 0, 60, 0], angular_speed: 30}
  - dwell: 0.2
