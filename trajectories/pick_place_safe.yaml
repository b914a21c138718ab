# Pick-and-place cycle at the centre of the workspace: approach, pick, lift, transfer with a
# 30 deg yaw, place, return. Stays clear of the singular region (lowest I about 0.06 m).
version: 1
name: pick_place_safe
description: Pick-and-place cycle, level tool, 250 mm/s transfers
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [-60, 40, 420, 0, 0, 0], speed: 250, name: over pick}
  - linear: {to: [-60, 40, 500, 0, 0, 0], speed: 120, name: down to pick}
  - dwell: {duration: 0.3, name: grip}
  - linear: {to: [-60, 40, 420, 0, 0, 0], speed: 120, name: lift}
  - linear: {to: [60, -30, 430, 0, 0, 30], speed: 250, angular_speed: 90, name: transfer}
  - linear: {to: [60, -30, 500, 0, 0, 30], speed: 120, name: down to place}
  - dwell: {duration: 0.3, name: release}
  - linear: {to: [60, -30, 430, 0, 0, 30], speed: 120, name: lift}
  - linear: {to: [0, 0, 420, 0, 0, 0], speed: 250, angular_speed: 90, name: home}
