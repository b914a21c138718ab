# a speed of 1e2 (YAML 1.1 reads it as text, YAML 1.2 and the JSON Schema as 100; before: no hint)
# expect: 8: got the text '1e2' (YAML 1.1 reads an exponent without a decimal point as text: write 1.0e2)
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 1e2}
