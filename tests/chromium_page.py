"""Open report pages in headless Chromium (Debian's /usr/bin/chromium) through Playwright.

Records console errors, page errors and every request, so tests can assert "no errors, no
network". Never downloads a browser: without /usr/bin/chromium or Playwright the tests skip.
"""

from __future__ import annotations

import importlib.util
import shutil
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

CHROMIUM = "/usr/bin/chromium"
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
ARTIFACTS = Path(__file__).resolve().parent / "artifacts"


def chromium_missing() -> str | None:
    """Why the browser tests cannot run here, or None."""
    if not Path(CHROMIUM).is_file() and not shutil.which("chromium"):
        return f"Chromium not installed ({CHROMIUM}); `make setup` installs it (apt-get install chromium)"
    if importlib.util.find_spec("playwright") is None:
        return "Playwright for Python not installed (pip install -e '.[test]')"
    return None


needs_chromium = pytest.mark.skipif(chromium_missing() is not None, reason=chromium_missing() or "")


@dataclass
class Visit:
    """A loaded page and what happened while it loaded."""

    page: Any
    errors: list[str] = field(default_factory=list)
    requests: list[str] = field(default_factory=list)
    failed: list[str] = field(default_factory=list)

    def plots(self) -> dict[str, list[int]]:
        """data-points of every canvas, by data-plot kind."""
        found = self.page.eval_on_selector_all(
            "canvas[data-plot]", "els => els.map(e => [e.dataset.plot, Number(e.dataset.points)])"
        )
        out: dict[str, list[int]] = {}
        for kind, points in found:
            out.setdefault(kind, []).append(points)
        return out

    def hover_readout(self, selector: str, fx: float = 0.5, fy: float = 0.5) -> str:
        """Move the mouse to (fx, fy) of the first element matching ``selector``; the readout text."""
        element = self.page.locator(selector).first
        box = element.bounding_box()
        element.scroll_into_view_if_needed()
        box = element.bounding_box()
        self.page.mouse.move(box["x"] + box["width"] * fx, box["y"] + box["height"] * fy)
        return str(element.evaluate("c => c.parentNode.querySelector('.readout').textContent"))

    def hover_drawn(self, selector: str) -> str:
        """Hover the drawn (coloured) pixel nearest the centre of a canvas; the readout text."""
        element = self.page.locator(selector).first
        element.scroll_into_view_if_needed()
        spot = element.evaluate(FIND_DRAWN)
        assert spot is not None, f"nothing drawn in {selector}"
        box = element.bounding_box()
        self.page.mouse.move(box["x"] + spot[0], box["y"] + spot[1])
        return str(element.evaluate("c => c.parentNode.querySelector('.readout').textContent"))


#: (x, y) in CSS pixels of the saturated pixel nearest the canvas centre (not white, not grey)
FIND_DRAWN = """c => {
  const ratio = c.width / c.clientWidth, data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let best = null, bestD = Infinity;
  for (let y = 0; y < c.height; y += 2) for (let x = 0; x < c.width; x += 2) {
    const k = (y * c.width + x) * 4, r = data[k], g = data[k + 1], b = data[k + 2], a = data[k + 3];
    if (a < 200 || Math.max(r, g, b) - Math.min(r, g, b) < 60) continue;
    const d = (x - c.width / 2) ** 2 + (y - c.height / 2) ** 2;
    if (d < bestD) { bestD = d; best = [x / ratio, y / ratio]; }
  }
  return best;
}"""


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    """One headless Chromium per test module."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        instance = playwright.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield instance
        instance.close()


def visit(browser: Any, path: Path, width: int = 1200, height: int = 900) -> Visit:
    """Open ``path`` (file://) in a fresh page and wait until it has drawn."""
    page = browser.new_page(viewport={"width": width, "height": height})
    seen = Visit(page)
    page.on("console", lambda message: seen.errors.append(message.text) if message.type == "error" else None)
    page.on("pageerror", lambda error: seen.errors.append(str(error)))
    page.on("request", lambda request: seen.requests.append(request.url))
    page.on("requestfailed", lambda request: seen.failed.append(request.url))
    page.goto(path.resolve().as_uri())
    page.wait_for_load_state("load")
    return seen
