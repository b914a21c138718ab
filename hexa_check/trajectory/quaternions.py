"""Samples CSV files with quaternion orientation: header ``t,x,y,z,qw,qx,qy,qz``.

The header decides the form (``samples.py`` reads ``t,x,y,z,roll,pitch,yaw`` itself). Each
quaternion (scalar first, Hamilton convention, the rotation from the base frame to the platform)
is normalised; one whose norm is off 1 by more than ``NORM_TOLERANCE`` is an error at its line
(a wrong column order or a typo, not rounding). q and -q are the same rotation: the sign is made
continuous (each quaternion in the hemisphere of the one before), and the rotation becomes
roll-pitch-yaw (R = Rz Ry Rx, docs/domain.md), unwrapped along the rows, in the file's angle unit.
"""

from __future__ import annotations

import io
import math

import numpy as np

from hexa_check.errors import InputError
from hexa_check.kinematics.rotation import matrix_to_rpy
from hexa_check.trajectory.model import FloatArray
from hexa_check.trajectory.spec import QUATERNION_COLUMNS, QUATERNION_HEADER
from hexa_check.units import Units

NORM_TOLERANCE = 0.01  #: |norm - 1| above this is an error, below it the quaternion is normalised


def quaternion_matrices(quaternions: FloatArray) -> FloatArray:
    """Rotation matrices (M, 3, 3) of unit quaternions (M, 4) [qw, qx, qy, qz]."""
    w, x, y, z = (quaternions[:, k] for k in range(4))
    R = np.empty((quaternions.shape[0], 3, 3))
    R[:, 0, 0] = 1 - 2 * (y * y + z * z)
    R[:, 0, 1] = 2 * (x * y - w * z)
    R[:, 0, 2] = 2 * (x * z + w * y)
    R[:, 1, 0] = 2 * (x * y + w * z)
    R[:, 1, 1] = 1 - 2 * (x * x + z * z)
    R[:, 1, 2] = 2 * (y * z - w * x)
    R[:, 2, 0] = 2 * (x * z - w * y)
    R[:, 2, 1] = 2 * (y * z + w * x)
    R[:, 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def continuous_signs(quaternions: FloatArray) -> FloatArray:
    """The quaternions (M, 4) with signs flipped so that each is within 90 deg (4D) of the one before."""
    out = np.array(quaternions, dtype=float)
    for k in range(1, out.shape[0]):
        if float(out[k] @ out[k - 1]) < 0.0:
            out[k] = -out[k]
    return out


def read_quaternion_rows(
    rows: list[str], lines: list[int], csv: str, units: Units
) -> tuple[list[float], list[list[float]]]:
    """Times [s] and poses [x y z roll pitch yaw] in the file's units of quaternion CSV rows."""
    table = _table(rows, lines, csv)
    quaternions = table[:, 4:8]
    norms = np.linalg.norm(quaternions, axis=1)
    off = np.flatnonzero(~(np.abs(norms - 1.0) <= NORM_TOLERANCE))
    if off.size:
        k = int(off[0])
        raise InputError(
            f"quaternion [{', '.join(f'{v:g}' for v in quaternions[k])}] has norm {norms[k]:.6g}; expected a unit "
            f"quaternion (within {NORM_TOLERANCE:g}) in the order qw, qx, qy, qz",
            csv,
            lines[k],
        )
    unit = continuous_signs(quaternions / norms[:, None])
    rpy = np.unwrap(matrix_to_rpy(quaternion_matrices(unit)), axis=0) / units.angle_to_rad
    poses = np.hstack([table[:, 1:4], rpy])
    return table[:, 0].tolist(), poses.tolist()


def _table(rows: list[str], lines: list[int], csv: str) -> np.ndarray:
    """Rows of 8 comma-separated finite numbers as an (M, 8) array; a bad row is an error at its line."""
    width = len(QUATERNION_COLUMNS)
    if not rows:
        return np.zeros((0, width))
    try:
        table = np.loadtxt(io.StringIO("\n".join(rows)), delimiter=",", ndmin=2, comments=None, dtype=float)
        if table.shape[1] == width and np.isfinite(table).all():
            return table
    except ValueError:
        pass
    for line, row in zip(lines, rows, strict=True):
        cells = [c.strip() for c in row.split(",")]
        if len(cells) != width:
            raise InputError(
                f"expected {width} comma-separated numbers ({QUATERNION_HEADER}), got {len(cells)}", csv, line
            )
        for name, cell in zip(QUATERNION_COLUMNS, cells, strict=True):
            try:
                value = float(cell)
            except ValueError:
                raise InputError(f"{name}: expected a number, got {cell!r}", csv, line) from None
            if not math.isfinite(value):
                raise InputError(f"{name}: expected a finite number, got {cell!r}", csv, line)
    raise InputError("unreadable rows", csv, lines[0])
