"""HTML report: an index page per run, one page per trajectory, shared assets once per folder.

Pages open from file:// with no network: the plots are drawn by ``hexa-check.js`` (written
here, no third-party code) from data embedded in each page as JSON.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from pathlib import Path

from hexa_check.results import TrajectoryResult

INDEX_NAME = "index.html"

#: called after each page with (pages done, pages in all, the page's file name)
ProgressHook = Callable[[int, int, str], None]


def page_names(results: Sequence[TrajectoryResult]) -> list[str]:
    """A distinct page file name per result, from its file's stem (``fig3_escape.html``); inputs
    whose stems clash get their parent folders in front (``d1_prog.html``, ``d2_prog.html``)."""
    from hexa_check.output_names import unique_stems

    stems = unique_stems([r.file for r in results])
    names: list[str] = []
    for result in results:
        stem = re.sub(r"[^A-Za-z0-9_.-]+", "_", stems[result.file]).strip("._") or "trajectory"
        name, n = f"{stem}.html", 2
        while name in names or name == INDEX_NAME:
            name, n = f"{stem}-{n}.html", n + 1
        names.append(name)
    return names


def write_html_report(
    results: Sequence[TrajectoryResult],
    out_dir: str | Path,
    progress: ProgressHook | None = None,
    rendered: Sequence[str | None] | None = None,
) -> Path:
    """Write the report of ``results`` into ``out_dir``; return the index page's path.

    Every file is written whole or not at all; the assets once per folder. ``rendered``
    holds pages already rendered (by :func:`hexa_check.report.html.page.render_page`, e.g. in a
    worker process that still had the per-sample arrays), None where to render here. Used
    by ``validate --html`` and meant for every command that produces TrajectoryResults.
    """
    from hexa_check.atomic import write_text_atomic
    from hexa_check.report.html.assets import write_assets
    from hexa_check.report.html.index_page import render_index
    from hexa_check.report.html.page import render_page
    from hexa_check.safe_text import clean_texts

    results = clean_texts(tuple(results))  # printable names: no encoding error after the assets are written
    folder = Path(out_dir)
    write_assets(folder)
    names = page_names(results)
    for n, (result, name) in enumerate(zip(results, names, strict=True)):
        page = rendered[n] if rendered is not None and n < len(rendered) else None
        write_text_atomic(folder / name, page if page is not None else render_page(result, folder))
        if progress is not None:
            progress(n + 1, len(results), name)
    return write_text_atomic(folder / INDEX_NAME, render_index(results, names))
