"""Samples CSV with quaternions (t,x,y,z,qw,qx,qy,qz): the same motion as an RPY CSV gives the same
verdict and index to 1e-12; quaternions from scipy (an independent conversion), with flipped signs
and off-unit norms; located errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from hexa_check.errors import InputError
from hexa_check.kinematics.rotation import rpy_to_matrix
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory.loader import load_trajectory
from hexa_check.trajectory.quaternions import continuous_signs, quaternion_matrices
from hexa_check.validation import validate_trajectory

ROBOT = load_robot("hexa")


def _motion(tilt_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """Times [s] (M,) and poses (M, 6) [mm, deg] of a wavy motion with a roll of up to ``tilt_deg``."""
    t = np.linspace(0.0, 2.0, 81)
    w = np.pi * (1 - np.cos(np.pi * t / 2.0)) / 2  # 0 -> pi, at rest at both ends (samples steps start and end at rest)
    poses = np.column_stack(
        [
            30 * np.sin(w),
            20 * (1 - np.cos(w)),
            450 + 10 * np.sin(w / 2),
            tilt_deg * np.sin(w / 2),
            8 * np.sin(w),
            -10 + 25 * w / np.pi,
        ]
    )
    return t, poses


def _write(folder: Path, name: str, header: str, rows: np.ndarray, start: np.ndarray) -> Path:
    csv = folder / f"{name}.csv"
    csv.write_text(header + "\n" + "\n".join(",".join(repr(float(v)) for v in row) for row in rows) + "\n")
    prog = folder / f"{name}.yaml"
    prog.write_text(
        "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\n"
        f"start: [{', '.join(repr(float(v)) for v in start)}]\nsegments:\n  - samples: {{file: {name}.csv}}\n"
    )
    return prog


def _pair(folder: Path, tilt_deg: float) -> tuple[Path, Path]:
    t, poses = _motion(tilt_deg)
    rpy = _write(folder, f"rpy{tilt_deg:g}", "t,x,y,z,roll,pitch,yaw", np.column_stack([t, poses]), poses[0])
    xyzw = Rotation.from_euler("ZYX", np.radians(poses[:, [5, 4, 3]])).as_quat()  # intrinsic Z-Y-X = Rz Ry Rx
    wxyz = xyzw[:, [3, 0, 1, 2]]
    rng = np.random.default_rng(7)
    wxyz *= rng.choice([-1.0, 1.0], size=(len(t), 1)) * rng.uniform(0.996, 1.004, size=(len(t), 1))
    quat = _write(
        folder, f"quat{tilt_deg:g}", "t,x,y,z,qw,qx,qy,qz", np.column_stack([t, poses[:, :3], wxyz]), poses[0]
    )
    return rpy, quat


@pytest.mark.parametrize(("tilt", "verdict"), [(5.0, "safe"), (32.0, "unsafe")])
def test_quaternion_csv_and_rpy_csv_agree(tmp_path: Path, tilt: float, verdict: str) -> None:
    rpy_file, quat_file = _pair(tmp_path, tilt)
    rpy, quat = load_trajectory(rpy_file), load_trajectory(quat_file)
    assert quat.steps[0].poses is not None and rpy.steps[0].poses is not None
    rotation_gap = np.abs(rpy_to_matrix(quat.steps[0].poses[:, 3:]) - rpy_to_matrix(rpy.steps[0].poses[:, 3:]))
    assert rotation_gap.max() < 1e-12
    a, b = sample_trajectory(ROBOT, rpy), sample_trajectory(ROBOT, quat)
    assert np.isfinite(a.index).all() and np.abs(a.index - b.index).max() <= 1e-12
    ra, rb = validate_trajectory(ROBOT, rpy), validate_trajectory(ROBOT, quat)
    assert ra.status == rb.status == verdict
    assert ra.index_min is not None and rb.index_min is not None and abs(ra.index_min - rb.index_min) <= 1e-12
    assert [(f.cause, f.start_s, f.end_s) for f in ra.findings] == [(f.cause, f.start_s, f.end_s) for f in rb.findings]


def test_signs_are_made_continuous_and_matrices_match_scipy() -> None:
    rng = np.random.default_rng(3)
    q = rng.normal(size=(50, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    fixed = continuous_signs(q)
    assert (np.einsum("ij,ij->i", fixed[1:], fixed[:-1]) >= 0).all()
    assert np.abs(np.abs(fixed) - np.abs(q)).max() == 0
    reference = Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix()
    assert np.abs(quaternion_matrices(q) - reference).max() < 1e-14
    assert np.abs(quaternion_matrices(fixed) - reference).max() < 1e-14  # -q is the same rotation


@pytest.mark.parametrize(
    ("rows", "line", "fragment"),
    [
        ("0,0,0,450,1,0,0,0\n1,1,0,450,0.5,0.5,0,0\n", 3, "has norm 0.707107; expected a unit quaternion"),
        ("0,0,0,450,1,0,0,0\n1,1,0,450,1,0,0\n", 3, "expected 8 comma-separated numbers (t,x,y,z,qw,qx,qy,qz)"),
        ("0,0,0,450,1,0,0,0\n1,1,0,450,1,0,x,0\n", 3, "qy: expected a number, got 'x'"),
    ],
)
def test_bad_quaternion_rows_are_located(tmp_path: Path, rows: str, line: int, fragment: str) -> None:
    (tmp_path / "q.csv").write_text("t,x,y,z,qw,qx,qy,qz\n" + rows)
    prog = tmp_path / "p.yaml"
    prog.write_text(
        "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 450, 0, 0, 0]\n"
        "segments:\n  - samples: {file: q.csv}\n"
    )
    with pytest.raises(InputError) as info:
        load_trajectory(prog)
    assert info.value.file == str(tmp_path / "q.csv") and info.value.line == line
    assert fragment in str(info.value), str(info.value)


def test_unknown_header_names_both_forms(tmp_path: Path) -> None:
    (tmp_path / "q.csv").write_text("t,x,y,z,qx,qy,qz,qw\n0,0,0,450,0,0,0,1\n")
    prog = tmp_path / "p.yaml"
    prog.write_text(
        "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 450, 0, 0, 0]\n"
        "segments:\n  - samples: {file: q.csv}\n"
    )
    with pytest.raises(InputError) as info:
        load_trajectory(prog)
    assert "expected 't,x,y,z,roll,pitch,yaw' or 't,x,y,z,qw,qx,qy,qz'" in str(info.value)


def test_yaw_through_180_deg_stays_continuous() -> None:
    from hexa_check.trajectory.quaternions import read_quaternion_rows
    from hexa_check.units import make_units

    yaw = np.radians(np.linspace(170.0, 190.0, 21))
    wxyz = np.column_stack([np.cos(yaw / 2), 0 * yaw, 0 * yaw, np.sin(yaw / 2)])
    wxyz[::2] *= -1  # every other sign flipped
    rows = [",".join(repr(float(v)) for v in [k * 0.1, 0, 0, 450, *q]) for k, q in enumerate(wxyz)]
    _, poses = read_quaternion_rows(rows, list(range(2, 23)), "q.csv", make_units("mm", "deg"))
    yaw_deg = np.array(poses)[:, 5]
    assert np.abs(np.abs(np.diff(yaw_deg)) - 1.0).max() < 1e-9  # 1 deg per row, no 360 deg jump
    assert np.abs(np.array(poses)[:, 3:5]).max() < 1e-12
