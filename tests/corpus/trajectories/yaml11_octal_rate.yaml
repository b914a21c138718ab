# rate 01000: YAML 1.1 reads octal 512
# expect: 9: '01000' is 512 in YAML 1.1 (octal): ambiguous, write 1000 for decimal, or 0o1000 for octal
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
rate: 01000
