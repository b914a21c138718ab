# A fast approach (300 mm/s) to a tilted pose just above the stop threshold. The path itself
# stays above 0.029 m, but a stop started during the approach (each actuator braking as hard
# as it can) carries the platform into the singular region: unsafe only because it cannot
# stop in time. The same move at 100 mm/s validates safe.
version: 1
name: braking_fast_approach
description: Fast approach to a tilted pose near the singular region
robot: hexa
units: {length: mm, angle: deg}
start: [32.1, -24.0, 383.6, 6.3, -1.5, 24.7]
segments:
  - linear: {to: [-35.6, -43.6, 461.1, -23.1, -15.9, 15.2], speed: 300, name: fast approach}
  - dwell: 0.2
  - linear: {to: [32.1, -24.0, 383.6, 6.3, -1.5, 24.7], speed: 100, name: retreat}
