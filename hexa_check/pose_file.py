"""CSV files of poses: one pose per line, six numbers, an optional header line."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import InputError
from hexa_check.safe_text import token
from hexa_check.units import Units, bounded_pose
from hexa_check.yaml_source import read_text


def read_pose_csv(path: str | Path, units: Units) -> NDArray[np.float64]:
    """Poses (N, 6) in SI from a CSV in ``units``; blank lines and ``#`` comments are skipped."""
    rows: list[list[float]] = []
    text = read_text(path, "pose file")
    first_data = True
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        fields = [f.strip() for f in line.replace(";", ",").split(",")] if "," in line or ";" in line else line.split()
        try:
            values = [float(f) for f in fields]
        except ValueError:
            if first_data and not rows:
                first_data = False  # a header line
                continue
            raise InputError(
                f"expected six numbers (x y z roll pitch yaw in {units}), got {token(raw.strip())}", path, number
            ) from None
        first_data = False
        if len(values) != 6:
            raise InputError(f"expected six numbers (x y z roll pitch yaw), got {len(values)}", path, number)
        if not all(math.isfinite(v) for v in values):
            raise InputError("expected finite numbers, got NaN or infinity", path, number)
        rows.append(bounded_pose(units.pose_to_si(values), units, "pose", str(path), number))
    if not rows:
        raise InputError("no poses, expected one pose per line (x y z roll pitch yaw)", path, 1)
    return np.array(rows)
