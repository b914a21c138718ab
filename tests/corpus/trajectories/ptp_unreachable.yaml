# a ptp move to a pose out of reach
# expect: 8: segments[0].ptp.to: the target pose is not reachable
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - ptp: {to: [900, 0, 420, 0, 0, 0], speed: 0.5}
