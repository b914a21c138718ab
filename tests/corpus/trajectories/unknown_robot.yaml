# a built-in robot that does not exist
# expect: 4: unknown robot 'hexa2'
version: 1
robot: hexa2
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
