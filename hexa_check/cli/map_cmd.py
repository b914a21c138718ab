"""``hexa-check map``: I over a slice of the workspace, as SVG, PNG or HTML."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING

import click

from hexa_check.cli.options import robot_option
from hexa_check.exit_codes import ExitCode

if TYPE_CHECKING:
    import numpy as np

    from hexa_check.report.map import SliceMap
    from hexa_check.robot.model import Robot
    from hexa_check.units import Units

DEFAULT_HALF_SPAN_M = 0.1  #: default range of a length axis around --fix: +-100 mm
DEFAULT_HALF_SPAN_DEG = 30.0  #: default range of an angle axis around --fix: +-30 deg
SUFFIXES = (".svg", ".png", ".html", ".htm")


@click.command(
    "map",
    epilog="""\b
Examples:
  hexa-check map --axes x,z --fix 0,0,450,0,20,0 --units mm,deg --range x=-100:100 --range z=300:550 -o map.svg
  hexa-check map --axes roll,pitch --fix 0,0,420,0,0,0 --units mm,deg -o map.png
  hexa-check map --axes x,y --fix 0,0,450,0,0,0 --units mm,deg --resolution 201 -o map.html

Red: I below the stop threshold; amber: below release; light grey: outside the joint
limits; dark grey: unreachable. Exit code 0 (2 on bad input).""",
)
@click.option("--axes", "axes_text", default="x,z", show_default=True, metavar="A,B", help="The two pose axes varied.")
@click.option(
    "--fix",
    "fix_text",
    default=None,
    metavar="X,Y,Z,ROLL,PITCH,YAW",
    help="Pose of the four fixed axes, in --units (default: the robot's home pose).",
)
@click.option(
    "--range",
    "ranges",
    multiple=True,
    metavar="AXIS=LO:HI",
    help="Range of a map axis in --units (default: +-100 mm or +-30 deg around --fix).",
)
@click.option(
    "--resolution", type=click.IntRange(min=8, max=1001), default=161, show_default=True, help="Poses per axis."
)
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write the map to FILE: .svg, .png or .html.")
@click.option(
    "--units",
    "units_text",
    default="m,rad",
    show_default=True,
    metavar="LENGTH,ANGLE",
    help="Units of --fix, --range and the axes drawn: m|mm|cm and rad|deg, e.g. mm,deg.",
)
@robot_option
def map_command(
    axes_text: str,
    fix_text: str | None,
    ranges: tuple[str, ...],
    resolution: int,
    output: str | None,
    units_text: str,
    robot_ref: str,
) -> int:
    """Map I over two pose axes (the other four fixed): singular regions and workspace reach."""
    import numpy as np

    from hexa_check.errors import InputError
    from hexa_check.report.map import parse_axes, slice_map
    from hexa_check.robot.loader import load_robot
    from hexa_check.robot.model import POSE_AXES
    from hexa_check.units import parse_units_option

    units = parse_units_option(units_text)
    robot = load_robot(robot_ref)
    axes = parse_axes(axes_text)
    suffix = Path(output).suffix.lower() if output else ""
    if output and suffix not in SUFFIXES:
        raise InputError(f"-o {output}: expected a .svg, .png or .html file")
    from hexa_check.units import command_line_pose

    fixed = (
        robot.home_pose.copy()
        if fix_text is None
        else np.array(command_line_pose(_numbers(fix_text, 6, "--fix"), units, "--fix"))
    )
    bounds = _bounds(ranges, axes, fixed, units)
    smap = slice_map(robot, axes, fixed, bounds[0], bounds[1], (resolution, resolution))
    if output:
        title = f"Singularity map of {robot.name}: I over {POSE_AXES[axes[0]]}-{POSE_AXES[axes[1]]}"
        _write(smap, units, title, robot.name, Path(output), suffix)
    click.echo(_summary(smap, robot, units) + (f"; written {output}" if output else ""))
    return ExitCode.SAFE


def _numbers(text: str, count: int, option: str) -> list[float]:
    """``count`` comma-separated numbers, or an InputError naming ``option``."""
    from hexa_check.errors import InputError

    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        values = []
    if len(values) != count:
        raise InputError(f"{option}: expected {count} comma-separated numbers, got {text!r}")
    if not all(math.isfinite(v) for v in values):
        raise InputError(f"{option}: expected finite numbers, got {text!r}")
    return values


def _scale(axis: int, units: Units) -> float:
    """Factor from --units to SI for pose ``axis``."""
    from hexa_check.report.map import ANGULAR

    return units.angle_to_rad if ANGULAR[axis] else units.length_to_m


def _bounds(
    ranges: tuple[str, ...], axes: tuple[int, int], fixed: np.ndarray, units: Units
) -> list[tuple[float, float]]:
    """(lo, hi) in SI of both map axes: from ``--range AXIS=LO:HI``, else around ``fixed``."""
    import math

    from hexa_check.errors import InputError
    from hexa_check.report.map import ANGULAR
    from hexa_check.robot.model import POSE_AXES
    from hexa_check.units import MAX_ANGLE_RAD, MAX_POSITION_M

    given: dict[int, tuple[float, float]] = {}
    names = ", ".join(POSE_AXES[a] for a in axes)
    for text in ranges:
        name, _, span = text.partition("=")
        lo, hi = _numbers(span.replace(":", ","), 2, f"--range {text}")
        axis = POSE_AXES.index(name.strip()) if name.strip() in POSE_AXES else -1
        if axis not in axes or hi <= lo:
            raise InputError(f"--range {text!r}: expected AXIS=LO:HI for a map axis ({names}), LO < HI")
        given[axis] = (lo * _scale(axis, units), hi * _scale(axis, units))
        bound = MAX_ANGLE_RAD if ANGULAR[axis] else MAX_POSITION_M
        if max(abs(v) for v in given[axis]) > bound:
            unit = units.angle if ANGULAR[axis] else units.length
            raise InputError(
                f"--range {text!r}: absurd for a pose; expected at most {bound / _scale(axis, units):g} {unit} "
                "in magnitude"
            )
    out = []
    for axis in axes:
        half = math.radians(DEFAULT_HALF_SPAN_DEG) if ANGULAR[axis] else DEFAULT_HALF_SPAN_M
        out.append(given.get(axis, (float(fixed[axis]) - half, float(fixed[axis]) + half)))
    return out


def _summary(smap: SliceMap, robot: Robot, units: Units) -> str:
    """One line: shares of singular, outside-limit and unreachable poses; the lowest I inside."""
    import numpy as np

    from hexa_check.report.map import INSIDE, OUTSIDE_LIMITS, UNREACHABLE

    inside_share = smap.fraction(INSIDE)
    of_inside = f" ({smap.singular_fraction() / inside_share:.1%} of those inside)" if inside_share > 0 else ""
    text = (
        f"{smap.u.size} x {smap.v.size} poses: {smap.singular_fraction():.1%} below the stop threshold "
        f"({robot.stop_threshold_m * 1e3:.1f} mm) inside the limits{of_inside}, {smap.fraction(OUTSIDE_LIMITS):.1%} "
        f"outside joint limits, {smap.fraction(UNREACHABLE):.1%} unreachable"
    )
    inside = np.where(smap.category == INSIDE, smap.index, np.nan)
    if np.isfinite(inside).any():
        row, col = np.unravel_index(int(np.nanargmin(inside)), inside.shape)
        (u_name, v_name), (a, b) = smap.axis_names, smap.axes
        u, v = smap.u[col] / _scale(a, units), smap.v[row] / _scale(b, units)
        text += (
            f"; lowest I inside the limits {inside[row, col] * 1e3:.2f} mm at {u_name} = {u:.4g}, {v_name} = {v:.4g}"
        )
    return text


def _write(smap: SliceMap, units: Units, title: str, robot: str, path: Path, suffix: str) -> None:
    """The map as SVG, PNG or HTML (by ``suffix``), written whole or not at all."""
    from hexa_check.atomic import write_bytes_atomic, write_text_atomic

    if suffix == ".svg":
        from hexa_check.report.map_svg import render_map_svg

        write_text_atomic(path, render_map_svg(smap, units, title))
    elif suffix == ".png":
        from hexa_check.report.map_png import render_map_png

        write_bytes_atomic(path, render_map_png(smap, units, title))
    else:
        from hexa_check.report.html.map_page import render_map_page

        write_text_atomic(path, render_map_page(smap, units, title, robot))
