# A 6-6 Gough-Stewart hexapod (built-in `hexapod`): a pick-and-place style programme that stays
# well inside its workspace (I >= 0.17 m, stop threshold 0.029 m).
version: 1
robot: hexapod
units: {length: mm, angle: deg}
start: [0, 0, 500, 0, 0, 0]
segments:
  - linear: {to: [50, 0, 550, 0, 0, 0], speed: 50}
  - linear: {to: [50, 40, 550, 5, 0, 15], speed: 50, angular_speed: 10}
  - dwell: 0.2
  - linear: {to: [0, 0, 500, 0, 0, 0], speed: 50, angular_speed: 10}
