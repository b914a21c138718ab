"""HTML report: files and contents, decimation that keeps minima and findings, a real browser.

The browser tests open the pages from file:// in headless Chromium (tests/chromium_page.py) and
assert no console errors, no request other than file://, one canvas per plot, a hover readout;
screenshots go to tests/artifacts/ (git-ignored).
"""

from __future__ import annotations

import json
import re
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from chromium_page import ARTIFACTS, browser, needs_chromium, visit  # noqa: F401  (browser is a fixture)

from hexa_check.cli.main import run
from hexa_check.report.html import page_names, write_html_report
from hexa_check.report.html.downsample import display_indices, spatial_indices
from hexa_check.report.html.jsonable import packed
from hexa_check.report.html.page import render_page
from hexa_check.validation import TrajectoryResult, ValidationOptions, validate_file

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "trajectories").glob("*.yaml"))
DATA = re.compile(r'<script type="application/json" id="hc-data">(.*?)</script>', re.S)

#: the pick-and-place cycle of the shipped example (also the 10-minute benchmark's), mm/deg, 4.6 s
CYCLE = yaml.safe_load((ROOT / "trajectories" / "pick_place_safe.yaml").read_text())["segments"]
TILT = [  # into the singular region and back: one index finding each time
    {"linear": {"to": [0, 0, 430, 20, 20, 0], "speed": 50, "angular_speed": 30}},
    {"linear": {"to": [0, 0, 420, 0, 0, 0], "speed": 50, "angular_speed": 30}},
]


def unpack(node: dict[str, Any]) -> list[float | None]:
    """Independent decoder of jsonable.packed: steps, [step, count] runs, null gaps."""
    out: list[float | None] = []
    previous: int | None = None
    for step in node["p"]:
        if step is None:
            out.append(None)
            previous = None
            continue
        value, count = (step[0], step[1]) if isinstance(step, list) else (step, 1)
        for _ in range(count):
            previous = value if previous is None else previous + value
            out.append(previous * node["s"])
    return out


def embedded(html: str) -> dict[str, Any]:
    match = DATA.search(html)
    assert match, "no embedded data"
    return json.loads(match.group(1))


@pytest.fixture(scope="module")
def shipped(tmp_path_factory: pytest.TempPathFactory) -> tuple[list[TrajectoryResult], Path]:
    """The shipped examples, validated with proposals, and their report folder."""
    proposals = tmp_path_factory.mktemp("proposals")
    options = ValidationOptions(propose_dir=str(proposals), inputs=tuple(SHIPPED))
    results = [validate_file(str(ROOT / p), options) for p in SHIPPED]
    results = [replace(r, file=p) for r, p in zip(results, SHIPPED, strict=True)]  # relative names, as from the CLI
    folder = tmp_path_factory.mktemp("html")
    write_html_report(results, folder)
    return results, folder


@pytest.fixture(scope="module")
def long_result(tmp_path_factory: pytest.TempPathFactory) -> TrajectoryResult:
    """A 10-minute programme at 1 kHz (over 600k samples) with two dips below the stop threshold."""
    segments: list[dict[str, Any]] = []
    for k in range(130):
        segments += CYCLE + (TILT if k in (40, 90) else [])
    doc = {
        "version": 1,
        "name": "long",
        "robot": "hexa",
        "units": {"length": "mm", "angle": "deg"},
        "start": [0, 0, 420, 0, 0, 0],
        "segments": segments,
    }
    path = tmp_path_factory.mktemp("long") / "long.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    return validate_file(str(path), ValidationOptions(escapes=False))


# --- files --------------------------------------------------------------------------------------


def test_folder_holds_index_pages_and_assets_once(shipped: tuple[list[TrajectoryResult], Path]) -> None:
    results, folder = shipped
    names = sorted(p.name for p in folder.iterdir())
    assert names == sorted(["index.html", "hexa-check.js", "hexa-check.css", *page_names(results)])
    assert not any(p.name.endswith(".tmp") for p in folder.iterdir())
    js = (folder / "hexa-check.js").read_text("utf-8")
    for page in page_names(results):
        html = (folder / page).read_text("utf-8")
        assert (
            '<script src="hexa-check.js"></script>' in html and '<link rel="stylesheet" href="hexa-check.css">' in html
        )
        assert "function TimeChart" not in html  # the plotting code is shared, not copied per page
        assert not re.search(r"(src|href)=\"https?:", html), "no page refers to the network"
    assert "function TimeChart" in js and len(js) < 40_000


def test_index_page_lists_every_trajectory(shipped: tuple[list[TrajectoryResult], Path]) -> None:
    results, folder = shipped
    html = (folder / "index.html").read_text("utf-8")
    for page in page_names(results):
        assert f'href="{page}"' in html
    assert html.count('class="badge unsafe"') == sum(r.status == "unsafe" for r in results) == 6
    assert "19.87" in html  # fig3_escape's lowest I [mm]
    assert "10 trajectories: 4 safe, 6 unsafe (7 findings), 0 errors" in html


def test_page_shows_findings_escapes_and_proposals(shipped: tuple[list[TrajectoryResult], Path]) -> None:
    results, folder = shipped
    result = next(r for r in results if r.name == "fig3_escape")
    html = (folder / "fig3_escape.html").read_text("utf-8")
    finding = result.findings[0]
    assert f"trajectories/fig3_escape.yaml:{finding.line}</code>" in html
    assert f'data-t0="{finding.start_s}" data-t1="{finding.end_s}"' in html
    assert "proposal (reshape)" in html and "fig3_escape.proposed.yaml" in html
    assert "<dt>certified</dt><dd>no, proven I &gt;=" in html and "certified: certified" not in html
    assert "escape in 0.57 s" in html  # from the latest proven safe trip of both declared models (path+independent)
    data = embedded(html)
    assert data["spans"] == [[finding.start_s, finding.end_s, "index", finding.line]]
    assert data["thresholds"] == {"stop": pytest.approx(29.0), "release": pytest.approx(31.0)}
    assert [m["axes"] for m in data["maps"]] == [["x", "z"], ["roll", "pitch"]]
    escape = data["escapes"][0]
    way_out = result.escapes[0]
    assert unpack(escape["position"][2]["y"])[-1] == pytest.approx(way_out.displacement[2] * 1e3, abs=1e-3)  # type: ignore[attr-defined]
    assert unpack(escape["index"][0]["y"])[-1] == pytest.approx(way_out.final_index * 1e3, abs=1e-3)  # type: ignore[attr-defined]


def test_stop_minimum_split_into_followed_and_estimated(shipped: tuple[list[TrajectoryResult], Path]) -> None:
    results, folder = shipped
    result = next(r for r in results if r.name == "braking_fast_approach")
    series = embedded((folder / "braking_fast_approach.html").read_text("utf-8"))["index"]["series"]
    followed, estimate = (np.array(unpack(s["y"]), dtype=float) for s in series[1:])
    braking = result.braking
    assert np.isfinite(followed).sum() == int((braking.evaluated & np.isfinite(braking.index_min)).sum())  # type: ignore[attr-defined]
    assert np.isfinite(estimate).sum() == int((~braking.evaluated & np.isfinite(braking.index_min)).sum())  # type: ignore[attr-defined]
    assert series[2]["dash"] and "estimate" in series[2]["name"]


def test_error_result_gets_a_page_without_plots(tmp_path: Path) -> None:
    result = TrajectoryResult(file="bad.yaml", status="error", error="bad.yaml:3: unknown key 'spead'", error_line=3)
    index = write_html_report([result], tmp_path)
    page = (tmp_path / "bad.html").read_text("utf-8")
    assert "unknown key &#x27;spead&#x27;" in page and 'id="hc-data"' not in page
    assert "bad.html" in index.read_text("utf-8")


def test_page_names_are_distinct() -> None:
    results = [TrajectoryResult(file=f, status="safe") for f in ("a/x.yaml", "b/x.yaml", "index.yaml", "we ird.yaml")]
    assert page_names(results) == ["a_x.html", "b_x.html", "index-2.html", "we_ird.html"]  # folders tell x apart


# --- decimation ---------------------------------------------------------------------------------


def test_packed_round_trip() -> None:
    values = np.array([1.2344, 1.2361, np.nan, 2.0, 2.01, 2.02, 2.03, 2.04, 2.05, -1.0, np.nan, np.nan, 0.0])
    node = packed(values, 3)
    assert [1 for s in node["p"] if isinstance(s, list)] == [1]  # the run of +0.010 steps
    decoded = np.array(unpack(node), dtype=float)
    np.testing.assert_array_equal(np.isnan(decoded), np.isnan(values))
    np.testing.assert_allclose(decoded[~np.isnan(values)], np.round(values[~np.isnan(values)], 3), atol=1e-12)


def test_display_indices_keep_extremes_windows_and_gaps() -> None:
    rng = np.random.default_rng(7)
    n = 600_000
    values = np.cumsum(rng.normal(size=n))
    values[123_457] = values.min() - 5.0  # a one-sample dip
    values[300_000:300_010] = np.nan  # a gap
    window = (400_000, 401_999)
    kept = display_indices(values, 2000, [window])
    assert kept.size < 2000 + 2000 + 2 * 2000 + 100
    assert 123_457 in kept and {0, n - 1} <= set(kept.tolist())
    assert set(range(window[0], window[1] + 1)) <= set(kept.tolist())
    assert {299_999, 300_000, 300_009, 300_010} <= set(kept.tolist())
    # per bucket, the extremes survive: the decimated envelope equals the true one
    buckets = np.array_split(np.arange(n), 50)
    for rows in buckets:
        inside = kept[(kept >= rows[0]) & (kept <= rows[-1])]
        assert np.nanmin(values[inside]) == np.nanmin(values[rows])
        assert np.nanmax(values[inside]) == np.nanmax(values[rows])


def test_display_indices_cap_long_windows() -> None:
    values = np.sin(np.arange(300_000) * 1e-3)
    kept = display_indices(values, 1000, [(10_000, 209_999)], window_cap=5000)
    inside = kept[(kept >= 10_000) & (kept <= 209_999)]
    # the window's own share (the cap) plus what the decimation of the whole keeps there anyway
    assert 4000 < inside.size <= 5000 + 1000 + 4 and {10_000, 209_999} <= set(inside.tolist())


def test_spatial_indices_keep_the_lowest_per_cell() -> None:
    loop = np.tile(np.linspace(0, 1, 1000), 50)  # the same segment 50 times
    points = np.column_stack([loop, loop, np.zeros_like(loop)])
    priority = np.full(loop.size, 5.0)
    priority[31_250] = 1.0
    kept = spatial_indices(points, priority, 100, 5000)
    assert kept.size == 100 and kept[-1] == 31_250  # one per cell, the lowest drawn last


# --- 600k samples -------------------------------------------------------------------------------


def test_long_trajectory_page_stays_small_and_keeps_minimum_and_findings(long_result: TrajectoryResult) -> None:
    result = long_result
    assert result.samples > 600_000 and len(result.findings) == 2
    html = render_page(result)
    data_text = DATA.search(html).group(1)  # type: ignore[union-attr]
    assert len(data_text) < 2_000_000 and len(html) < 2_100_000
    data = json.loads(data_text)
    path_on_i = data["index"]["series"][0]
    t = np.array(unpack(data["index"]["t"]), dtype=float)  # one time base for the plot's series
    y = np.array(unpack(path_on_i["y"]), dtype=float)
    assert t.size < 30_000
    assert np.nanmin(y) == pytest.approx(result.index_min * 1e3, abs=5e-4)  # type: ignore[operator]
    at = np.flatnonzero(np.abs(t - result.index_min_s) < 1e-7)  # type: ignore[operator]
    assert at.size == 1 and y[at[0]] == pytest.approx(result.index_min * 1e3, abs=5e-4)  # type: ignore[operator]
    for f in result.findings:  # every sample of each finding's window is drawn
        inside = t[(t >= f.start_s - 1e-7) & (t <= f.end_s + 1e-7)]
        assert inside.size == f.end_sample - f.start_sample + 1
        assert inside[0] == pytest.approx(f.start_s, abs=1e-7) and inside[-1] == pytest.approx(f.end_s, abs=1e-7)
    path = data["path3d"]
    assert path["mode"] == "dots"
    assert np.nanmin(np.array(unpack(path["i"]), dtype=float)) == pytest.approx(result.index_min * 1e3, abs=5e-4)  # type: ignore[operator]


# --- command line ---------------------------------------------------------------------------


def test_validate_html_option_with_progress(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("HEXA_CHECK_PROGRESS", "1")
    folder = tmp_path / "report"
    code = run(
        [
            "validate",
            *(str(ROOT / "trajectories" / f"{n}.yaml") for n in ("braking_fast_approach", "fig3_escape")),
            "--html",
            str(folder),
            "--no-escape",
            "--format",
            "json",
        ]
    )
    captured = capsys.readouterr()
    assert code == 1
    assert "validating" in captured.err and "writing HTML" in captured.err
    assert f"HTML report: {folder / 'index.html'}" in captured.err
    assert json.loads(captured.out)["trajectories"][0]["status"] == "unsafe"  # stdout stays the report
    assert {p.name for p in folder.iterdir()} == {
        "index.html",
        "hexa-check.js",
        "hexa-check.css",
        "braking_fast_approach.html",
        "fig3_escape.html",
    }


def test_no_progress_when_not_a_terminal(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("HEXA_CHECK_PROGRESS", raising=False)
    code = run(["validate", str(ROOT / "trajectories" / "pick_place_safe.yaml"), "--format", "json"])
    assert code == 0 and "validating" not in capsys.readouterr().err


def test_parallel_jobs_render_pages_in_the_workers(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = run(
        [
            "validate",
            *(str(ROOT / "trajectories" / f"{n}.yaml") for n in ("fig3_escape", "pick_place_safe")),
            "--html",
            str(tmp_path),
            "-j",
            "2",
            "--no-escape",
            "--format",
            "json",
        ]
    )
    capsys.readouterr()
    assert code == 1
    for name in ("fig3_escape.html", "pick_place_safe.html"):
        data = embedded((tmp_path / name).read_text("utf-8"))
        assert {"index", "joints", "path3d", "maps"} <= set(data)  # the per-sample plots survived the process pool


# --- in the browser ---------------------------------------------------------------------------


@needs_chromium
def test_report_pages_in_chromium(shipped: tuple[list[TrajectoryResult], Path], browser: Any) -> None:  # noqa: F811
    results, folder = shipped
    index = visit(browser, folder / "index.html")
    assert index.errors == [] and index.failed == []
    index.page.click("text=fig3_escape")
    index.page.wait_for_selector("canvas[data-plot=index]")
    assert index.page.url.endswith("/fig3_escape.html")
    index.page.close()
    for result, name in zip(results, page_names(results), strict=True):
        seen = visit(browser, folder / name)
        drawn = [e for e in result.escapes if e is not None and e.times.size and e.needed]  # type: ignore[attr-defined]
        expected = {"index": 1, "joints": 1, "path3d": 1, "map": 2, "escape": 3 * len(drawn)}
        plots = seen.plots()
        assert {k: len(v) for k, v in plots.items() if v} == {k: v for k, v in expected.items() if v}, name
        assert all(points > 0 for counts in plots.values() for points in counts)
        assert seen.errors == [], name
        assert seen.requests and all(url.startswith("file://") for url in seen.requests), seen.requests
        assert seen.failed == []
        if name == "fig3_escape.html":
            width = seen.page.eval_on_selector("canvas[data-plot=index]", "c => c.clientWidth")
            shown = float(re.search(r"t = (\d+\.\d+) s", seen.hover_readout("canvas[data-plot=index]", 0.5)).group(1))  # type: ignore[union-attr]
            assert shown == pytest.approx(
                (width / 2 - 58) / (width - 58 - 14) * result.duration_s, abs=2 * result.duration_s / width
            )
            readout = seen.hover_readout("canvas[data-plot=index]", 0.75)
            assert "I on the path" in readout and "finding 1: index (line 12)" in readout
            assert "q1" in seen.hover_readout("canvas[data-plot=joints]", 0.3)
            assert re.search(
                r"x -?\d+\.\d mm, z \d+\.\d mm  ·  I \d+\.\d\d mm",
                seen.hover_readout("canvas[data-plot=map]", 0.3, 0.4),
            )
            assert "Δz" in seen.hover_readout("canvas[data-plot=escape]", 0.6)
            seen.page.click("#finding-1")  # zooms the time plots to the finding without errors
            ARTIFACTS.mkdir(exist_ok=True)
            seen.page.screenshot(path=str(ARTIFACTS / "report-fig3_escape.png"), full_page=True)
            assert seen.errors == []
        seen.page.close()


@needs_chromium
def test_long_page_in_chromium(long_result: TrajectoryResult, tmp_path: Path, browser: Any) -> None:  # noqa: F811
    write_html_report([long_result], tmp_path)
    seen = visit(browser, tmp_path / "long.html")
    plots = seen.plots()
    assert set(plots) == {"index", "joints", "path3d", "map"} and seen.errors == []
    assert "I on the path" in seen.hover_readout("canvas[data-plot=index]", 0.5)
    assert re.search(r"t = \d+\.\d+ s  ·  x .* mm  ·  I \d+\.\d\d mm", seen.hover_drawn("canvas[data-plot=path3d]"))
    ARTIFACTS.mkdir(exist_ok=True)
    seen.page.screenshot(path=str(ARTIFACTS / "report-long.png"))
    seen.page.close()


# --- issue 15: portable links, one unit, error rows, braking slices, badge colours ---------------


def _hrefs(html: str) -> list[str]:
    return re.findall(r'<a class="file" href="([^"]+)"', html)


def test_links_are_relative_and_resolve_and_no_page_holds_a_machine_path(
    shipped: tuple[list[TrajectoryResult], Path],
) -> None:
    results, folder = shipped
    from urllib.parse import unquote

    linked = 0
    for name in ["index.html", *page_names(results)]:
        html = (folder / name).read_text("utf-8")
        assert "file://" not in html, name
        text = re.sub(r'href="[^"]*"', "", html)  # (a relative link from a temporary folder climbs through "..")
        assert str(ROOT) not in text and str(folder) not in text and str(folder.parent) not in text, name
        for href in _hrefs(html):
            assert not href.startswith("/") and ":" not in href.split("/")[0], href
            assert (folder / unquote(href)).resolve().is_file(), (name, href)  # the link opens the file
            linked += 1
    assert linked >= 2 * len(results)  # each page's file, its findings' lines and the proposals


def test_error_rows_show_dashes_not_zeros(tmp_path: Path) -> None:
    from hexa_check.report.html.index_page import render_index

    error = TrajectoryResult(file="bad.yaml", status="error", error="bad.yaml:3: unknown key 'spead'", error_line=3)
    html = render_index([error], ["bad.html"])
    row = re.search(r'<tr class="error">(.*?)</tr>', html, re.S)
    assert row is not None
    cells = re.findall(r"<td>(.*?)</td>", row.group(1), re.S)
    assert cells[2:7] == ["–", "–", "–", "–", "–"]  # duration, samples, lowest I, findings, proposal


def test_one_length_unit_per_page(shipped: tuple[list[TrajectoryResult], Path]) -> None:
    from hexa_check.report.html.markup import lengths_in_mm

    assert lengths_in_mm("I falls to 0.0232 m at t = 0.384 s (stop threshold 0.029 m)") == (
        "I falls to 23.2 mm at t = 0.384 s (stop threshold 29 mm)"
    )
    assert lengths_in_mm("x 5 mm, 1.8 N m, 0.5 m/s, 3 m^2") == "x 5 mm, 1.8 N m, 0.5 m/s, 3 m^2"
    results, folder = shipped
    for name in page_names(results):
        html = (folder / name).read_text("utf-8")
        body = re.sub(r"<script.*?</script>", "", html, flags=re.S)
        assert not re.search(r"\d m\b(?![/^])", body), (name, re.findall(r".{40}\d m\b.{10}", body)[:3])
        assert "wall time" not in body  # it included the JIT compilation: left out


def test_braking_slices_go_through_the_critical_stops_worst_pose(shipped: tuple[list[TrajectoryResult], Path]) -> None:
    from hexa_check.index.measure import singularity_index

    results, folder = shipped
    result = next(r for r in results if r.name == "braking_fast_approach")
    (finding,) = result.findings
    assert finding.cause == "braking" and finding.stop_index_min is not None
    data = embedded((folder / "braking_fast_approach.html").read_text("utf-8"))
    for smap in data["maps"]:
        assert f"worst pose of the stop from t = {finding.stop_index_min_from_s:.3f} s" in smap["title"]
        pose = {axis: value for axis, value, _ in smap["fixed"]}
        pose.update(zip(smap["axes"], smap["centre"], strict=True))
        shown = np.array([pose[a] for a in ("x", "y", "z", "roll", "pitch", "yaw")])  # [mm, deg]
        si = shown * np.array([1e-3] * 3 + [np.pi / 180] * 3)
        index = float(singularity_index(result.sampled.robot, si)[0])  # type: ignore[union-attr]
        # the braking check's lowest I of that stop (rounding of the shown pose: 0.001 mm, 0.001 deg)
        assert index == pytest.approx(finding.stop_index_min, abs=2e-5)
        assert index < result.stop_threshold_m < result.index_min  # type: ignore[operator]  (not the path's lowest)
    assert data["index"]["trips"] == [
        [finding.latest_safe_trip_s, f"latest safe trip {finding.latest_safe_trip_s:.3f} s (line {finding.line})"]
    ]
    other = embedded((folder / "fig3_escape.html").read_text("utf-8"))  # an index finding: through the path's lowest I
    assert all("slice through the lowest I" in m["title"] for m in other["maps"]) and other["index"]["trips"] == []


@needs_chromium
def test_badges_and_braking_page_in_chromium(
    shipped: tuple[list[TrajectoryResult], Path],
    browser: Any,  # noqa: F811
    tmp_path: Path,
) -> None:
    results, _ = shipped
    error = TrajectoryResult(file="bad.yaml", status="error", error="bad.yaml:3: unknown key 'spead'", error_line=3)
    braking = next(r for r in results if r.name == "braking_fast_approach")
    write_html_report([braking, error], tmp_path)
    index = visit(browser, tmp_path / "index.html")
    colours = index.page.eval_on_selector_all(
        ".badge", "els => els.map(e => [e.textContent, getComputedStyle(e).color, getComputedStyle(e).backgroundColor])"
    )
    assert colours == [
        ["UNSAFE", "rgb(255, 255, 255)", "rgb(192, 57, 43)"],
        ["SAFE", "rgb(255, 255, 255)", "rgb(30, 132, 73)"],  # the proposal, re-validated
        ["ERROR", "rgb(255, 255, 255)", "rgb(142, 68, 173)"],  # was purple on purple
    ]
    assert index.errors == [] and index.failed == []
    ARTIFACTS.mkdir(exist_ok=True)
    index.page.screenshot(path=str(ARTIFACTS / "report-index-error.png"), full_page=True)
    index.page.close()
    seen = visit(browser, tmp_path / "braking_fast_approach.html")
    titles = seen.page.eval_on_selector_all("figure h3", "els => els.map(e => e.textContent)")
    assert sum("worst pose of the stop from t = 0.348 s" in t for t in titles) == 2
    assert len(seen.plots()["map"]) == 2 and seen.errors == [] and seen.failed == []
    seen.page.screenshot(path=str(ARTIFACTS / "report-braking.png"), full_page=True)
    seen.page.close()
