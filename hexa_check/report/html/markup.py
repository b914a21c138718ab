"""The HTML shell every page shares, and small formatting helpers (SI in, display units out)."""

from __future__ import annotations

import re
from html import escape
from pathlib import Path

from hexa_check.report.html.assets import CSS_NAME, JS_NAME
from hexa_check.version import __version__

#: no network, ever: scripts and styles from the page's folder only, images inline
CSP = "; ".join(
    [
        "default-src 'none'",
        "script-src 'self'",
        "style-src 'self'",
        "img-src 'self' data:",
        "base-uri 'none'",
        "form-action 'none'",
    ]
)
#: the same for a standalone page that carries its script and style inside
CSP_INLINE = "; ".join(
    [
        "default-src 'none'",
        "script-src 'unsafe-inline'",
        "style-src 'unsafe-inline'",
        "img-src data:",
        "base-uri 'none'",
    ]
)

STATUS_LABEL = {"safe": "SAFE", "unsafe": "UNSAFE", "error": "ERROR"}


def badge(status: str) -> str:
    """A coloured status label."""
    return f'<span class="badge {escape(status)}">{STATUS_LABEL.get(status, escape(status.upper()))}</span>'


def mm(value_m: float | None, digits: int = 1) -> str:
    """Metres as millimetres text, '-' for None."""
    return "-" if value_m is None else f"{value_m * 1e3:.{digits}f}"


#: a length in metres inside a message: "0.0232 m" (not "mm", "m/s", "N m" or "m^2")
_METRES = re.compile(r"(?<![\w.])(-?\d+(?:\.(\d+))?) m(?![\w/^²³])")


def lengths_in_mm(text: str) -> str:
    """Every length a message gives in metres, in millimetres (one unit per page): "I = 0.0232 m" ->
    "I = 23.2 mm", with the digits that keep the same resolution."""

    def convert(match: re.Match[str]) -> str:
        decimals = max(0, len(match.group(2) or "") - 3)
        return f"{float(match.group(1)) * 1e3:.{decimals}f} mm"

    return _METRES.sub(convert, text)


def display_path(path: str, page_dir: str | Path | None = None) -> str:
    """``path`` as a page shows it, never a machine's absolute path: relative to the current folder
    when inside it, else relative to the page's folder ``page_dir`` (else the file's name)."""
    import os

    from hexa_check.report.issues import relative_path

    shown = relative_path(path)
    if not os.path.isabs(shown):
        return shown
    if page_dir is not None:
        try:
            return os.path.relpath(os.path.abspath(path), os.path.abspath(page_dir)).replace(os.sep, "/")
        except ValueError:
            pass
    return os.path.basename(path)


def relative_href(path: str, page_dir: str | Path | None) -> str | None:
    """A link from a page in ``page_dir`` to ``path``: relative, "/" separated, URL-quoted (None
    without ``page_dir``, or across drives). Never ``file://``: the folder may be moved (a CI artefact)."""
    import os
    from urllib.parse import quote

    if page_dir is None:
        return None
    try:
        rel = os.path.relpath(os.path.abspath(path), os.path.abspath(page_dir))
    except ValueError:
        return None
    return quote(rel.replace(os.sep, "/"))


def seconds(value_s: float | None, digits: int = 3) -> str:
    """Seconds as text, '-' for None."""
    return "-" if value_s is None else f"{value_s:.{digits}f}"


def shell(title: str, body: str, data_json: str | None = None, inline_assets: tuple[str, str] | None = None) -> str:
    """A whole page: ``body`` inside <main>, the shared CSS and JS from the folder (or inline,
    ``inline_assets`` = (css, js), for a standalone file), ``data_json`` embedded for the plots."""
    if inline_assets is None:
        head = f'<meta http-equiv="Content-Security-Policy" content="{CSP}">\n<link rel="stylesheet" href="{CSS_NAME}">'
        script = f'<script src="{JS_NAME}"></script>'
    else:
        css, js = inline_assets
        head = f'<meta http-equiv="Content-Security-Policy" content="{CSP_INLINE}">\n<style>\n{css}</style>'
        script = f"<script>\n{js}</script>"
    data = "" if data_json is None else f'<script type="application/json" id="hc-data">{data_json}</script>\n'
    return (
        "<!doctype html>\n"
        '<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"{head}\n<title>{escape(title)}</title>\n</head>\n<body>\n"
        f"<main>\n{body}\n</main>\n"
        f"<footer>hexa-check {escape(__version__)}: offline trajectory validator for "
        "parallel robots (Hexa, Gough-Stewart hexapods, linear Hexas)</footer>\n"
        f"{data}{script}\n</body>\n</html>\n"
    )
