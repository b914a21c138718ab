# a ros step with 'fil' for 'file'
# expect: 8: did you mean 'file'
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - ros: {fil: recorded.yaml}
