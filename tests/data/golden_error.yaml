# Golden-report input: a misspelt key (sped) makes the file invalid.
version: 1
name: golden_error
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [0, 0, 470, 0, 0, 0], sped: 200}
