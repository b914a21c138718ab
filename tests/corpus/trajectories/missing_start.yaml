# no start key
# expect: 3: missing key 'start'
version: 1
robot: hexa
units: {length: mm, angle: deg}
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
