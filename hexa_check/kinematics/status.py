"""Per-pose status codes of the compiled kernels, and the margins that decide them.

Anything but ``STATUS_OK`` means the index cannot be trusted and the caller must fail closed.
"""

from __future__ import annotations

# Ordered by severity: the status of a pose is the worst of its legs' (max).
STATUS_OK = 0
STATUS_LEG_SINGULAR = 1  #: |K| = sqrt(P^2 + Q^2) within LEG_SINGULAR_MARGIN: inverse singularity
STATUS_TRANSLATIONAL = 2  #: all rods parallel to a plane: C = sum s s^T singular (I reported 0)
STATUS_UNREACHABLE = 3  #: |K| > sqrt(P^2 + Q^2) for some leg
STATUS_NOT_FINITE = 4  #: the pose itself holds NaN or infinity

LEG_SINGULAR_MARGIN = 1e-9  #: on 1 - |K| / sqrt(P^2 + Q^2)
TRANSLATIONAL_MARGIN = 1e-9  #: on det(C) / (trace(C) / 3)^3
