"""hexa-check from Python, step by step (run it from the repository root:
``.venv/bin/python docs/api_example.py``). Every value is SI: m, rad, s."""

# %% Validate a programme: the same verdict as `hexa-check validate`
import numpy as np

import hexa_check

result = hexa_check.validate("trajectories/braking_fast_approach.yaml")
print(result.status, f"lowest I {result.index_min * 1e3:.2f} mm at {result.index_min_s:.3f} s")
for finding in result.findings:
    print(f"  line {finding.line}: {finding.cause} {finding.start_s:.3f}-{finding.end_s:.3f} s: {finding.message}")

# %% The result as plain data (the JSON report's entry: lists, numbers, strings)
data = hexa_check.as_dict(result)
print(sorted(data)[:6], "...", len(data["segments"]), "segment(s)")

# %% Load and sample a programme yourself: per-sample arrays at the controller rate
trajectory = hexa_check.load_trajectory("trajectories/fig3_escape.yaml")
samples = hexa_check.sample(trajectory)
arrays = hexa_check.as_arrays(samples)
below = arrays["index_m"] < 0.029
first = arrays["times_s"][below][0]
print(f"{arrays['times_s'].size} samples, {below.sum()} below the stop threshold, from t = {first:.3f} s")

# %% The index at any poses, and the paper's escape from one
robot = hexa_check.load_robot("hexa")
poses = np.array([[0, 0, 0.40, 0, 0, 0], [0, 0, 0.41, np.radians(20), np.radians(20), 0]])
print("I [mm]:", np.round(hexa_check.singularity_index(robot, poses) * 1e3, 2))
way_out = hexa_check.escape_from(robot, poses[1], locks=("x", "y"))
rise = way_out.displacement[2] * 1e3
print(f"escape: {way_out.duration_s:.2f} s to I = {way_out.final_index * 1e3:.2f} mm, dz {rise:+.1f} mm")

# %% The online supervisor in simulation
simulated = hexa_check.simulate("trajectories/fig3_escape.yaml")
print("supervisor:", " -> ".join(f"{e.state} {e.t_s:.3f} s" for e in simulated.events))
