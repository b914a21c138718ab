# units.length cm with millimetre figures: the start is out of reach, as mm it is reachable
# expect: 6: read as mm,deg it is reachable
version: 1
robot: hexa
units: {length: cm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
