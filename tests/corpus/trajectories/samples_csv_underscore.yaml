# a CSV cell 1_0 on line 52 (Python reads 10, NumPy refuses; 0.1.0 said line 2)
# expect: underscore_rows.csv:52: y: expected a number, got '1_0'
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - samples: {file: underscore_rows.csv}
