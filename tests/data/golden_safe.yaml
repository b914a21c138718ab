# Golden-report input: a short vertical move at the centre of the workspace (safe).
version: 1
name: golden_safe
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [0, 0, 470, 0, 0, 0], speed: 200, name: down}
  - dwell: 0.05
