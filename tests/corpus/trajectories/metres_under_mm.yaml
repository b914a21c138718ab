# poses in metres under units.length mm
# expect: 6: looks like metres
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 0.42, 0, 0, 0]
segments:
  - linear: {to: [0.01, 0, 0.42, 0, 0, 0], duration: 1}
