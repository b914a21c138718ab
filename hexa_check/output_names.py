"""Output file names derived from input files: one per input, the same whatever the order of work.

``d1/prog.yaml`` and ``d2/prog.yaml`` both gave ``prog.proposed.yaml`` (one lost, and JSON named
the same file for both). :func:`unique_stems` names each input by its stem, prefixed with as many
parent folders as it takes to tell it from the other inputs of the run (``d1_prog``, ``d2_prog``),
so parallel workers agree without talking to each other.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path


def unique_stems(paths: Sequence[str]) -> dict[str, str]:
    """path -> a stem no other of ``paths`` has: the file stem, with parent folders where needed.

    Two spellings of one file (``a.yaml``, ``./a.yaml``) share their stem.
    """
    parts = {p: Path(os.path.normpath(os.path.abspath(p))).parts for p in dict.fromkeys(paths)}
    stems: dict[str, str] = {}
    for path, pieces in parts.items():
        stem = Path(path).stem
        clashing = [q for q, other in parts.items() if other != pieces and Path(q).stem == stem]
        depth = 0
        while clashing:
            depth += 1
            mine = pieces[-1 - depth : -1]
            clashing = [q for q in clashing if parts[q][-1 - depth : -1] == mine]
            if depth >= len(pieces) - 1:
                break
        folders = [piece.strip(os.sep) for piece in pieces[-1 - depth : -1]] if depth else []
        stems[path] = "_".join([*[f for f in folders if f], stem])
    return stems


def stem_for(path: str, inputs: Sequence[str]) -> str:
    """The unique stem of ``path`` among ``inputs`` (its own stem when it is not one of them)."""
    return unique_stems([*inputs, path]).get(path, Path(path).stem)
