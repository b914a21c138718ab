"""``hexa-check map`` and the slice map: I per cell against the literal 6x6 form, limit states,
contours, the PNG encoder, the three output formats (HTML in headless Chromium)."""

from __future__ import annotations

import io
import re
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from chromium_page import ARTIFACTS, browser, needs_chromium, visit  # noqa: F401  (browser is a fixture)

from hexa_check.cli.main import run
from hexa_check.index.literal import literal_index
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.report.map import INSIDE, OUTSIDE_LIMITS, UNREACHABLE, SliceMap, contour_segments, parse_axes, slice_map
from hexa_check.report.png import encode_png
from hexa_check.robot.loader import load_robot

EXAMPLE = [
    "--axes",
    "x,z",
    "--fix",
    "0,0,450,0,20,0",
    "--units",
    "mm,deg",
    "--range",
    "x=-100:100",
    "--range",
    "z=300:550",
]
WIDE = [
    "--axes",
    "x,z",
    "--fix",
    "0,0,450,0,20,0",
    "--units",
    "mm,deg",
    "--range",
    "x=-300:300",
    "--range",
    "z=200:700",
]


@pytest.fixture(scope="module")
def robot():  # type: ignore[no-untyped-def]
    return load_robot("hexa")


@pytest.fixture(scope="module")
def wide(robot) -> SliceMap:  # type: ignore[no-untyped-def]
    """x-z over +-300 mm and 200..700 mm: singular, outside-limit and unreachable cells."""
    return slice_map(robot, (0, 2), np.array([0, 0, 0.45, 0, np.radians(20), 0]), (-0.3, 0.3), (0.2, 0.7), (61, 51))


def test_cells_match_the_literal_index_and_the_limits(robot, wide: SliceMap) -> None:  # type: ignore[no-untyped-def]
    assert wide.index.shape == wide.category.shape == (51, 61)
    rng = np.random.default_rng(3)
    inside = np.argwhere(wide.category != UNREACHABLE)
    for row, col in inside[rng.choice(len(inside), 12, replace=False)]:
        pose = wide.fixed_pose.copy()
        pose[0], pose[2] = wide.u[col], wide.v[row]
        assert wide.index[row, col] == pytest.approx(literal_index(robot, pose), rel=1e-9, abs=1e-12)
        within = bool(leg_limits(robot, pose[None, :]).within_limits[0])
        assert wide.category[row, col] == (INSIDE if within else OUTSIDE_LIMITS)
    assert np.isnan(wide.index[wide.category == UNREACHABLE]).all()
    assert 0.05 < wide.fraction(UNREACHABLE) < 0.4 and 0.02 < wide.fraction(OUTSIDE_LIMITS) < 0.3
    assert 0.1 < wide.singular_fraction() < 0.5


def test_contour_points_lie_on_the_level() -> None:
    u = np.linspace(-1.0, 1.0, 81)
    v = np.linspace(-1.0, 1.0, 61)
    radius = np.hypot(*np.meshgrid(u, v))
    smap = SliceMap((0, 2), np.zeros(6), u, v, radius, np.zeros(radius.shape, dtype=np.int8), 0.5, 0.6)
    segments = contour_segments(smap, 0.5)
    ends = segments.reshape(-1, 2)
    cell = max(u[1] - u[0], v[1] - v[0])
    assert segments.shape[0] > 100
    np.testing.assert_allclose(
        np.hypot(ends[:, 0], ends[:, 1]), 0.5, atol=0.2 * cell
    )  # linear interpolation on a circle
    length = np.hypot(segments[:, 2] - segments[:, 0], segments[:, 3] - segments[:, 1]).sum()
    assert length == pytest.approx(2 * np.pi * 0.5, rel=0.01)
    # a corner on the contour (u = 0.5, v = 0) made unknown: the four cells touching it draw nothing
    assert (u[60], v[30]) == (pytest.approx(0.5), pytest.approx(0.0))
    smap.index[30, 60] = np.nan
    holed = contour_segments(smap, 0.5).reshape(-1, 2)
    near = (np.abs(holed[:, 0] - 0.5) < u[1] - u[0] - 1e-12) & (np.abs(holed[:, 1]) < v[1] - v[0] - 1e-12)
    assert not near.any()
    assert holed.shape[0] < ends.shape[0]


def test_png_encoder_round_trip() -> None:
    from PIL import Image

    rgb = np.random.default_rng(1).integers(0, 256, size=(7, 11, 3), dtype=np.uint8)
    image = Image.open(io.BytesIO(encode_png(rgb)))
    assert image.size == (11, 7) and image.mode == "RGB"
    np.testing.assert_array_equal(np.asarray(image), rgb)


def test_parse_axes() -> None:
    assert parse_axes("roll, pitch") == (3, 4)
    with pytest.raises(Exception, match="two different axes"):
        parse_axes("x,x")


def test_map_svg(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "map.svg"
    assert run(["map", *WIDE, "--resolution", "81", "-o", str(out)]) == 0
    summary = capsys.readouterr().out
    assert re.search(
        r"81 x 81 poses: \d+\.\d% below the stop threshold \(29\.0 mm\) inside the limits "
        r"\(\d+\.\d% of those inside\), "
        r"\d+\.\d% outside joint limits, \d+\.\d% unreachable",
        summary,
    )
    root = ET.fromstring(out.read_text("utf-8"))
    ns = "{http://www.w3.org/2000/svg}"
    images = root.findall(f"{ns}image")
    assert len(images) == 2 and images[0].get("href", "").startswith(
        "data:image/png;base64,"
    )  # the map raster, the colour bar
    contours = [p for p in root.findall(f"{ns}path") if p.get("fill") == "none"]
    assert len(contours) == 2  # I = release and I = stop
    texts = " ".join(t.text or "" for t in root.iter(f"{ns}text"))
    assert "x [mm]" in texts and "z [mm]" in texts and "outside joint limits" in texts and "unreachable" in texts
    assert out.stat().st_size < 80_000


def test_map_png(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from PIL import Image

    out = tmp_path / "map.png"
    assert run(["map", *EXAMPLE, "--resolution", "41", "-o", str(out)]) == 0
    capsys.readouterr()
    image = Image.open(out)
    assert image.size == (720, 520)
    pixels = np.asarray(image.convert("RGB")).reshape(-1, 3).astype(int)
    reds = ((pixels[:, 0] > 150) & (pixels[:, 1] < 120) & (pixels[:, 2] < 100)).mean()
    assert reds > 0.05  # the singular region is there, in red


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--axes", "x,q"], "expected two different axes"),
        (["--range", "y=0:1"], "for a map axis"),
        (["--range", "x=5:1"], "LO < HI"),
        (["--fix", "0,0,450"], "expected 6 comma-separated numbers"),
        (["-o", "map.txt"], "expected a .svg, .png or .html file"),
    ],
)
def test_map_bad_input_exits_2(args: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["map", "--units", "mm,deg", *args]) == 2
    assert message in capsys.readouterr().err


def test_map_defaults_to_home_pose(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["map", "--axes", "roll,pitch", "--resolution", "21"]) == 0
    assert "21 x 21 poses" in capsys.readouterr().out


@needs_chromium
def test_map_html_in_chromium(tmp_path: Path, capsys: pytest.CaptureFixture[str], browser: Any) -> None:  # noqa: F811
    out = tmp_path / "map.html"
    assert run(["map", *WIDE, "--resolution", "121", "-o", str(out)]) == 0
    capsys.readouterr()
    html = out.read_text("utf-8")
    assert "<script src=" not in html and "function MapPlot" in html  # one self-contained file
    seen = visit(browser, out, width=1000)
    assert seen.errors == [] and seen.requests == [out.resolve().as_uri()]
    assert seen.plots() == {"map": [121 * 121]}
    readout = seen.hover_readout("canvas[data-plot=map]", 0.3, 0.5)
    assert re.search(r"x -?\d+\.\d mm, z \d+\.\d mm  ·  (I \d+\.\d\d mm|unreachable)", readout)
    corner = seen.hover_readout("canvas[data-plot=map]", 0.07, 0.03)  # top left: above the workspace
    assert corner.endswith("unreachable")
    ARTIFACTS.mkdir(exist_ok=True)
    seen.page.screenshot(path=str(ARTIFACTS / "map.png"))
    seen.page.close()


def test_the_summary_gives_the_share_of_the_poses_inside_the_limits_too(
    robot,
    wide: SliceMap,  # type: ignore[no-untyped-def]
) -> None:
    """ "33.2 % below the stop threshold inside the limits" was a share of every cell, where 87.4 %
    of the cells inside the limits were below (an audit's case): the summary gives both."""
    from hexa_check.cli.map_cmd import _summary
    from hexa_check.units import Units

    text = _summary(wide, robot, Units("mm", "deg"))
    inside = wide.category == INSIDE
    below = inside & (wide.index < robot.stop_threshold_m)
    assert f"{below.mean():.1%} below the stop threshold" in text
    assert f"({below.sum() / inside.sum():.1%} of those inside)" in text
