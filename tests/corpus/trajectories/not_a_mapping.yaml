# a YAML list where the trajectory mapping belongs
# expect: 3: expected a mapping
- version: 1
- robot: hexa
