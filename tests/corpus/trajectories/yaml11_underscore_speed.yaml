# speed 1_00: YAML 1.1 reads 100
# expect: 8: '1_00' is 100 in YAML 1.1 (digit separators): ambiguous, write 100
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 1_00}
