"""The one JSON serialiser: every command's JSON (reports, ``--json``, ``schema``) is written here."""

from __future__ import annotations

import json
from typing import Any


def json_text(data: Any) -> str:
    """``data`` as JSON text: two-space indents, keys in their order, one final newline."""
    return json.dumps(data, indent=2) + "\n"
