# A 6-6 Gough-Stewart hexapod (built-in `hexapod`) turning its platform about its normal from the
# symmetric home towards yaw 90 deg: Fichter's singularity (Fichter 1986), singular at every height.
# The index falls from 0.39 m at yaw 0 to 0 at yaw 90 deg: unsafe (validate exits 1).
version: 1
robot: hexapod
units: {length: mm, angle: deg}
start: [0, 0, 500, 0, 0, 0]
segments:
  - linear: {to: [0, 0, 500, 0, 0, 89], angular_speed: 20}
  - dwell: 0.2
