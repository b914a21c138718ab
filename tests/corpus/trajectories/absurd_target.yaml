# a target 1e300 mm away (0.1.0: ZeroDivisionError)
# expect: 8: segments[0].linear.to: 1e+300 mm is absurd; expected at most 1e+06 mm in magnitude
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [1.0e+300, 0, 420, 0, 0, 0], speed: 100}
