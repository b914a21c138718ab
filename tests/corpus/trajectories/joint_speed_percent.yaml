# a joint speed written as a percentage (expected a fraction)
# expect: 8: segments[0].joint.speed (a fraction of the motion limits)
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - joint: {to: [40, 40, 40, 40, 40, 40], speed: 50}
