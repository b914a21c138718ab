"""The compiled per-pose kernels of the Hexa, in one namespace (re-exports; the code lives by concept).

Plain loops over poses compiled with numba (``cache=True``: compiled once per machine, then
loaded from the cache folder :mod:`hexa_check.numba_cache` chooses). Inputs are arrays of SI poses,
shape (N, 6); outputs go into arrays the caller allocates. No per-sample Python objects; per-pose
values live in scalars (tuples), which keeps a pose at a few hundred nanoseconds. Where each part lives:

- :mod:`~hexa_check.kinematics.jit`: how a kernel is built (``kernel``, ``inline``, ``FAST``);
- :mod:`~hexa_check.kinematics.status`: the ``STATUS_*`` codes and the margins that decide them;
- :mod:`~hexa_check.kinematics.leg_ik`: leg IK in closed form and ``leg_kernel``;
- :mod:`~hexa_check.kinematics.gramian`: the rod wrenches' Gramian and its Schur complement;
- :mod:`~hexa_check.kinematics.eigen3`: symmetric 3x3 eigenvalues and eigenvectors;
- :mod:`~hexa_check.kinematics.index_kernels`: the index, its detail and gradient;
- :mod:`~hexa_check.kinematics.limit_kernels`: joint limits and passive-joint cones;
- :mod:`~hexa_check.kinematics.derivative_kernels`: dq/du and d2q/du2 along a path.

Status codes (one per pose) are the ``STATUS_*`` constants; anything but ``STATUS_OK`` means the
index cannot be trusted and the caller must fail closed. The underscore names are the helpers'
former names, kept for the modules that still import them from here.
"""

from __future__ import annotations

from hexa_check.kinematics.derivative_kernels import joint_derivatives_kernel
from hexa_check.kinematics.eigen3 import DOUBLE_ROOT_BAND, eigenvalues, eigenvector
from hexa_check.kinematics.gramian import accumulate, gramian, schur
from hexa_check.kinematics.index_kernels import index_detail_kernel, index_kernel
from hexa_check.kinematics.jit import FAST, inline, kernel
from hexa_check.kinematics.leg_ik import leg, leg_kernel, pose_finite, rotation_entries
from hexa_check.kinematics.limit_kernels import cone_cosines, limits_kernel
from hexa_check.kinematics.status import (
    LEG_SINGULAR_MARGIN,
    STATUS_LEG_SINGULAR,
    STATUS_NOT_FINITE,
    STATUS_OK,
    STATUS_TRANSLATIONAL,
    STATUS_UNREACHABLE,
    TRANSLATIONAL_MARGIN,
)

_FAST = FAST
_kernel = kernel
_inline = inline
_rotation = rotation_entries
_leg = leg
_pose_finite = pose_finite
_schur = schur
_accumulate = accumulate
_eigenvector = eigenvector
_eigenvalues = eigenvalues
_gramian = gramian
_cone_cosines = cone_cosines

__all__ = [
    "DOUBLE_ROOT_BAND",
    "FAST",
    "LEG_SINGULAR_MARGIN",
    "STATUS_LEG_SINGULAR",
    "STATUS_NOT_FINITE",
    "STATUS_OK",
    "STATUS_TRANSLATIONAL",
    "STATUS_UNREACHABLE",
    "TRANSLATIONAL_MARGIN",
    "accumulate",
    "cone_cosines",
    "eigenvalues",
    "eigenvector",
    "gramian",
    "index_detail_kernel",
    "index_kernel",
    "inline",
    "joint_derivatives_kernel",
    "kernel",
    "leg",
    "leg_kernel",
    "limits_kernel",
    "pose_finite",
    "rotation_entries",
    "schur",
]
