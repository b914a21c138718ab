# pitch 31.4 under angle: rad (degrees written as radians; it would wrap to -0.9 deg)
# expect: 8: pitch 31.4 rad is beyond +-2 pi rad
version: 1
robot: hexa
units: {length: mm, angle: rad}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 31.4, 0], speed: 100}
