# a quaternion samples CSV with a quaternion far from unit norm (x, y, z, w order)
# expect: bad_quaternions.csv:5: has norm 1.41421; expected a unit quaternion
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - samples: {file: bad_quaternions.csv}
