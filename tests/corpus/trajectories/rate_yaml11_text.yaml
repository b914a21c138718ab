# 1e9 is text in YAML 1.1 (no dot): named as text, not taken as a number
# expect: 9: expected a number, got the text '1e9'
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
rate: 1e9
