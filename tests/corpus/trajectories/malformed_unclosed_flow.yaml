# malformed YAML: a flow list never closed
# expect: 8: malformed YAML
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0, speed: 100}
  - dwell: 1
