# a list instead of the robot mapping
# expect: 3: expected a mapping
- version: 1
- name: bad
