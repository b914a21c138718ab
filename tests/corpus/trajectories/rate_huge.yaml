# controller rate 1e9
# expect: 9: rate [Hz]: expected a number <= 100000
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
rate: 1.0e+9
