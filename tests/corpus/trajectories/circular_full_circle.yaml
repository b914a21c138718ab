# a circular move back to where it starts (a full circle)
# expect: 9: two circular moves for a full circle
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - circular:
      {via: [30, 30, 420, 0, 0, 0], to: [0, 0, 420, 0, 0, 0], speed: 100}
