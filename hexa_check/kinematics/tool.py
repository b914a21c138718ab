"""Tool frame: the TCP pose and the platform pose, T_tcp = T_platform T_tool.

A tool [x, y, z, roll, pitch, yaw] [m, rad] is the TCP's pose in the platform frame. Programme
poses are TCP poses; the robot's kinematics, index and limits work on platform poses:
R_platform = R_tcp R_tool^T, p_platform = p_tcp - R_platform t_tool (and the reverse). Angles come
back within pi of the input's (so that poses along a path stay continuous).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hexa_check.kinematics.rotation import matrix_to_rpy, rpy_to_matrix

FloatArray = NDArray[np.float64]


def is_identity(tool: ArrayLike | None) -> bool:
    """True when ``tool`` is None or all zeros (the TCP is the platform frame)."""
    return tool is None or not np.any(np.asarray(tool, dtype=float))


def _compose(poses: FloatArray, R_offset: FloatArray, t_offset: FloatArray) -> FloatArray:
    """Poses (N, 6) times the offset (R_offset, t_offset): position p + R t, rotation R R_offset."""
    poses = np.asarray(poses, dtype=float)
    R = rpy_to_matrix(poses[:, 3:])
    out = np.empty_like(poses)
    out[:, :3] = poses[:, :3] + R @ t_offset
    rpy = matrix_to_rpy(R @ R_offset)
    out[:, 3:] = poses[:, 3:] + (rpy - poses[:, 3:] + np.pi) % (2 * np.pi) - np.pi
    return out


def tcp_to_platform(tcp_poses: ArrayLike, tool: ArrayLike) -> FloatArray:
    """Platform poses (N, 6) [m, rad] of TCP poses (N, 6) with the tool offset [m, rad] (6,)."""
    tool = np.asarray(tool, dtype=float)
    R_inv = rpy_to_matrix(tool[3:]).T
    return _compose(np.asarray(tcp_poses, dtype=float), R_inv, -(R_inv @ tool[:3]))


def platform_to_tcp(platform_poses: ArrayLike, tool: ArrayLike) -> FloatArray:
    """TCP poses (N, 6) [m, rad] of platform poses (N, 6) with the tool offset [m, rad] (6,)."""
    tool = np.asarray(tool, dtype=float)
    return _compose(np.asarray(platform_poses, dtype=float), rpy_to_matrix(tool[3:]), tool[:3])
