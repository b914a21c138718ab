"""Numbers and JSON for the pages: rounded, NaN as null, safe inside a <script> element."""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np


def numbers(values: Any, digits: int) -> list[float | None]:
    """A flat list rounded to ``digits`` decimals, NaN and infinity as None (JSON null)."""
    array = np.round(np.asarray(values, dtype=float).ravel(), digits)
    out: list[Any] = array.tolist()
    if not np.isfinite(array).all():
        out = [v if math.isfinite(v) else None for v in out]
    return out


def script_json(data: Any) -> str:
    """Compact JSON that can sit inside ``<script type="application/json">`` (no ``</``)."""
    text = json.dumps(data, separators=(",", ":"), allow_nan=False, ensure_ascii=False)
    return text.replace("</", "<\\/").replace("\u2028", "\\u2028").replace("\u2029", "\\u2029")
