"""What the certificate between samples holds: proven bounds per controller period of a path
(the programmed path: hexa_check.certification; a joint log's rows: hexa_check.log_certificate)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from hexa_check.kinematics.status import STATUS_OK

if TYPE_CHECKING:
    from hexa_check.sampling import SampledTrajectory

FloatArray = NDArray[np.float64]

CHUNK_PERIODS = 65_536  #: periods bounded at once (bounds the working memory)


@dataclass(frozen=True)
class PathCertificate:
    """Proven bounds per controller period of the path; arrays (N-1,) unless said otherwise."""

    index_bound: FloatArray  #: lowest I the period can reach [m] (-inf: not proven)
    cone_bound: FloatArray  #: lowest passive-cone margin [rad] (-inf: not proven)
    joint_bound: FloatArray  #: lowest active-joint margin [rad] (-inf: not proven)
    uncertified: NDArray[np.bool_]  #: (N,) samples at the ends of a period that clear but is not proven


def certificate_of(
    samples: SampledTrajectory,
    threshold_m: float,
    index_bound: FloatArray,
    cone_bound: FloatArray,
    joint_bound: FloatArray,
    excluded: NDArray[np.bool_] | None = None,
) -> PathCertificate:
    """The certificate of per-period bounds (N-1,): a period whose two end samples clear (reachable,
    within every limit, I >= ``threshold_m`` [m]) but whose bounds do not is uncertified, unless
    ``excluded`` (N-1,) (periods a finding of their own already covers)."""
    with np.errstate(invalid="ignore"):
        clear = (samples.index_status == STATUS_OK) & samples.limits.within_limits & (samples.index >= threshold_m)
        period_clear = clear[:-1] & clear[1:]
        weak = period_clear & ~((index_bound >= threshold_m) & (cone_bound >= 0) & (joint_bound >= 0))
    if excluded is not None:
        weak &= ~excluded
    uncertified = np.zeros(samples.times.size, dtype=np.bool_)
    uncertified[:-1] |= weak
    uncertified[1:] |= weak
    return PathCertificate(index_bound, cone_bound, joint_bound, uncertified)
