# misspelt segment kind
# expect: 8: did you mean 'dwell'
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - dwel: 1
