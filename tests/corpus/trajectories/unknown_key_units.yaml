# misspelt length
# expect: 5: did you mean 'length'
version: 1
robot: hexa
units: {lenght: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
