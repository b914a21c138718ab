"""What the certificate between samples holds: proven bounds per controller period of a path
(the programmed path: hexa_check.certification; a joint log's rows: hexa_check.log_certificate)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

CHUNK_PERIODS = 65_536  #: periods bounded at once (bounds the working memory)


@dataclass(frozen=True)
class PathCertificate:
    """Proven bounds per controller period of the path; arrays (N-1,) unless said otherwise."""

    index_bound: FloatArray  #: lowest I the period can reach [m] (-inf: not proven)
    cone_bound: FloatArray  #: lowest passive-cone margin [rad] (-inf: not proven)
    joint_bound: FloatArray  #: lowest active-joint margin [rad] (-inf: not proven)
    uncertified: NDArray[np.bool_]  #: (N,) samples at the ends of a period that clear but is not proven
