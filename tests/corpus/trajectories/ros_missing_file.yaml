# a ros step naming a ROS trajectory file that does not exist
# expect: 8: segments[0].ros.file: no such ROS trajectory file 'recorded.yaml'
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - ros: {file: recorded.yaml}
