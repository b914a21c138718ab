# a robot file that is itself bad: the error names the robot file and its line
# expect: ../robots/unknown_key.yaml:6: did you mean 'geometry'
version: 1
robot: ../robots/unknown_key.yaml
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
