"""Per-cycle logs of a supervised run, as CSV (for people and spreadsheets) and NPZ (for numpy)."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from hexa_check.atomic import write_bytes_atomic, write_text_atomic
from hexa_check.supervisor import STATES


def write_log(log: dict[str, np.ndarray], stem: Path, prismatic: bool = False) -> list[Path]:
    """Write ``stem``.csv and ``stem``.npz (SI units); return the paths. ``prismatic``: the
    actuators are leg lengths or sliders (6-UPS, 6-PUS), so the joint columns are in m (q1_m) and
    their efforts in N (f1_n), else angles in rad (q1_rad) and torques in N m (tau1_nm)."""
    joint = "m" if prismatic else "rad"
    columns = ["t_s", "state", "index_m", "x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"] + [
        f"q{i}_{joint}" for i in range(1, 7)
    ]
    physics = "tracking_error_m" in log  # a MuJoCo run: its per-cycle figures too
    if physics:
        effort = [f"f{i}_n" for i in range(1, 7)] if prismatic else [f"tau{i}_nm" for i in range(1, 7)]
        columns += ["tracking_error_m", "closure_error_m", *effort]
    lines = [",".join(columns)]
    for k in range(log["t"].size):
        values = [f"{log['t'][k]:.6f}", STATES[int(log["state"][k])], f"{log['index'][k]:.9g}"]
        values += [f"{v:.9g}" for v in log["pose"][k]] + [f"{v:.9g}" for v in log["joints"][k]]
        if physics:
            values += [f"{log['tracking_error_m'][k]:.9g}", f"{log['closure_error_m'][k]:.9g}"]
            values += [f"{v:.9g}" for v in log["torque_nm"][k]]
        lines.append(",".join(values))
    csv_path = write_text_atomic(stem.parent / f"{stem.name}.csv", "\n".join(lines) + "\n")
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **log, states=np.array(STATES))  # type: ignore[arg-type]  # numpy types **kwds as allow_pickle's bool
    npz_path = write_bytes_atomic(stem.parent / f"{stem.name}.npz", buffer.getvalue())
    return [csv_path, npz_path]
