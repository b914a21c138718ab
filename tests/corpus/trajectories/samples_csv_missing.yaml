# a samples CSV file that does not exist
# expect: 8: no such CSV file
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - samples: {file: nowhere.csv}
