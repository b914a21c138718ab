# dwell 1:30: YAML 1.1 reads 90 (base 60)
# expect: 8: '1:30' is 90 in YAML 1.1 (base 60)
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - dwell: 1:30
