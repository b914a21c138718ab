"""How a map is shown: axis labels and display units, ticks, the colour scale's range."""

from __future__ import annotations

import math

import numpy as np

from hexa_check.report.map import ANGULAR, SliceMap
from hexa_check.units import Units

INDEX_TOP_M = 0.08  #: I at the dark end of the colour scale [m] (larger values saturate)


def axis_scale(axis: int, units: Units) -> tuple[float, str]:
    """Factor from SI to the display unit of pose ``axis``, and that unit's name."""
    if ANGULAR[axis]:
        return 1.0 / units.angle_to_rad, units.angle
    return 1.0 / units.length_to_m, units.length


def axis_label(smap: SliceMap, which: int, units: Units) -> str:
    """e.g. ``"z [mm]"`` for the vertical axis (``which`` = 1) of an x-z map."""
    axis = smap.axes[which]
    return f"{smap.axis_names[which]} [{axis_scale(axis, units)[1]}]"


def nice_ticks(lo: float, hi: float, count: int = 6) -> list[float]:
    """Round tick values covering [lo, hi] with about ``count`` ticks."""
    if not (math.isfinite(lo) and math.isfinite(hi)) or hi <= lo:
        return [lo]
    raw = (hi - lo) / max(count - 1, 1)
    power = 10 ** math.floor(math.log10(raw))
    step = next(m * power for m in (1, 2, 2.5, 5, 10) if m * power >= raw)
    first = math.ceil(lo / step - 1e-9) * step
    ticks = list(np.arange(first, hi + step * 1e-6, step))
    return [round(t, 10) for t in ticks]


def fixed_text(smap: SliceMap, units: Units) -> str:
    """The four fixed axes, e.g. ``"y = 0 mm, roll = 0 deg, pitch = 20 deg, yaw = 0 deg"``."""
    from hexa_check.robot.model import POSE_AXES

    parts = []
    for axis, name in enumerate(POSE_AXES):
        if axis in smap.axes:
            continue
        factor, unit = axis_scale(axis, units)
        parts.append(f"{name} = {smap.fixed_pose[axis] * factor:.4g} {unit}")
    return ", ".join(parts)
