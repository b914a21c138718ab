"""The shared assets of a report folder: one JavaScript file and one stylesheet, written once."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from hexa_check.atomic import write_text_atomic

JS_NAME = "hexa-check.js"
CSS_NAME = "hexa-check.css"


def asset_text(name: str) -> str:
    """The text of a packaged asset (``hexa-check.js`` or ``hexa-check.css``)."""
    return resources.files("hexa_check.report.html").joinpath(name).read_text("utf-8")


def write_assets(out_dir: Path) -> list[Path]:
    """Write both assets into ``out_dir`` (skipped when an identical copy is already there)."""
    written = []
    for name in (JS_NAME, CSS_NAME):
        target = out_dir / name
        text = asset_text(name)
        if not (target.is_file() and target.read_text("utf-8") == text):
            write_text_atomic(target, text)
        written.append(target)
    return written


def inline_assets() -> tuple[str, str]:
    """(css, js) for a standalone page that carries its assets inside."""
    return asset_text(CSS_NAME), asset_text(JS_NAME)
