# a CSV value of 1.797e308 (0.1.0: internal error, dydx must contain only finite values)
# expect: absurd_rows.csv:4: 1.797e+308 mm is absurd
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - samples: {file: absurd_rows.csv}
