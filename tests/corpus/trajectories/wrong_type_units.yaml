# units is a text, not a mapping
# expect: 5: units: expected a mapping
version: 1
robot: hexa
units: mm
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
