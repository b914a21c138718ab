# a CSV samples file with a bad row: the error names the CSV file and its line
# expect: bad_rows.csv:5: pitch: expected a number, got 'x'
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - samples: {file: bad_rows.csv}
