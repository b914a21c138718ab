# misspelt top-level key
# expect: 7: did you mean 'segments'
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segmets:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
