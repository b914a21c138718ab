# a 400-byte name that aliases to 260,000 texts (0.1.0: a 7.9 MB error line)
# expect: 9: name: expected a text, got [['xxxxxxxxxxxxxxxx', 'xxxxx... 'xxxxxxxxxxxxxxxx']]]]]]]]]]
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
name: [&a0 [xxxxxxxxxxxxxxxx, xxxxxxxxxxxxxxxx], &a1 [*a0, *a0, *a0, *a0], &a2 [*a1, *a1, *a1, *a1], &a3 [*a2, *a2, *a2, *a2], &a4 [*a3, *a3, *a3, *a3], &a5 [*a4, *a4, *a4, *a4], &a6 [*a5, *a5, *a5, *a5], &a7 [*a6, *a6, *a6, *a6], &a8 [*a7, *a7, *a7, *a7]]
