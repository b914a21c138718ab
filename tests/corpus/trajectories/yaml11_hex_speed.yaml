# speed 0x10: YAML 1.1 reads 16
# expect: 8: '0x10' is 16 in YAML 1.1 (hexadecimal): ambiguous, write 16
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 0x10}
