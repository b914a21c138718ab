# YAML merge keys
# expect: 8: merge keys
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {<<: {speed: 100}, to: [10, 0, 420, 0, 0, 0]}
