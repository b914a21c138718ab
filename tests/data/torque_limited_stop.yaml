# The fast approach of trajectories/braking_fast_approach.yaml with a 2.1 mm index margin (the
# supervisor trips at I = 0.0311 m) on a robot with 6 N m drives. Kinematically the stop from the
# trip stays clear of 0.029 m; simulated in MuJoCo the saturated drives brake later and the
# platform crosses below it (tests/test_mujoco_backend.py).
version: 1
name: torque_limited_stop
robot: hexa_weak_drives.yaml
units: {length: mm, angle: deg}
margin: 2.1
start: [32.1, -24.0, 383.6, 6.3, -1.5, 24.7]
segments:
  - linear: {to: [-35.6, -43.6, 461.1, -23.1, -15.9, 15.2], speed: 300, name: fast approach}
  - dwell: 0.2
