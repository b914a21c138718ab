# malformed YAML: a tab used for indentation
# expect: 8: tabs are not allowed in YAML indentation
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
	- dwell: 1
