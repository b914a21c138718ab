"""Trajectory files: the versioned YAML format, its loader into a frozen SI model, its JSON Schema.

Modules: ``spec`` (keys, enums, bounds of format version 1), ``model`` (:class:`Step`,
:class:`Trajectory`, writing back to YAML), ``loader`` (top-level keys), ``segments`` (linear,
dwell, samples items), ``samples`` (inline and CSV samples), ``schema`` (JSON Schema)::

    from hexa_check.trajectory import load_trajectory
    traj = load_trajectory("pick.yaml")   # SI: m, rad, s
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "load_trajectory": "hexa_check.trajectory.loader",
    "parse_trajectory": "hexa_check.trajectory.loader",
    "Step": "hexa_check.trajectory.model",
    "Trajectory": "hexa_check.trajectory.model",
    "dump_trajectory_yaml": "hexa_check.trajectory.model",
    "json_schema": "hexa_check.trajectory.schema",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'hexa_check.trajectory' has no attribute {name!r}")
