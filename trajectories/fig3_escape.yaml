# The situation of the paper's Fig. 3: a slow test run (new programme, low speed) tilts the
# platform in roll and pitch while it rises a little, and the supervisor stops it near
# t = 1 s when I falls to 0.029 m. The escape along the gradient of I from the trip pose moves
# it about 5 mm in x, y and +z with little rotation (README, "The paper's Fig. 3, compared").
version: 1
name: fig3_escape
description: Slow tilt into the singular region (paper Fig. 3 situation)
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 430, 2, 2, 0]
segments:
  - linear: {to: [0, 0, 410, 20, 20, 0], duration: 1.5, name: slow tilt, free: {z: 30, roll: 8, pitch: 8}}
  - dwell: 0.5
