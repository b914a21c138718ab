"""``hexa-check robot``: show a robot description, export its URDF."""

from __future__ import annotations

from typing import TYPE_CHECKING

import click
import numpy as np

from hexa_check.cli.options import json_option, robot_option
from hexa_check.exit_codes import ExitCode

if TYPE_CHECKING:
    from hexa_check.robot.model import Robot


@click.group(
    epilog="""\b
Examples:
  hexa-check robot show --robot hexa            # the table; --json for every field in SI
  hexa-check robot show --robot my_robot.yaml
  hexa-check robot urdf --robot hexapod -o hexapod.urdf
  hexa-check robot mjcf -o hexa.xml             # the MuJoCo model simulate --backend mujoco uses"""
)
def robot() -> None:
    """Robot descriptions: built-in ones by name (hexa) or your own YAML file."""


@robot.command(epilog="Example:\n\n  hexa-check robot show --robot hexa --json")
@robot_option
@json_option
def show(robot_ref: str, as_json: bool) -> int:
    """Print the robot's geometry, limits and thresholds as a table (--json: every field, in SI units)."""
    from hexa_check.robot.loader import load_robot
    from hexa_check.robot.workspace import workspace_box

    model = load_robot(robot_ref)
    box = workspace_box(model)
    if as_json:
        from hexa_check.report.json_text import json_text

        out = model.as_json()
        out["workspace_box"] = {"lower_m": box.lower.tolist(), "upper_m": box.upper.tolist(), "attitude": "home"}
        click.echo(json_text(out), nl=False)
        return ExitCode.SAFE
    from rich.table import Table

    from hexa_check.cli.console import make_console
    from hexa_check.index.measure import singularity_index

    console = make_console()
    from rich.markup import escape

    from hexa_check.safe_text import cap, printable

    def shown(text: str) -> str:  # a file's text: no terminal controls, no markup, not a page long
        return escape(cap(printable(str(text)), 200))

    console.print(f"[bold]{shown(model.name)}[/]  {shown(model.description)}")
    console.print(f"file: {shown(model.file)}\nsource: {shown(model.source)}")
    if model.prismatic:
        return _show_ups(model, console, box)
    g = model.hexa
    table = Table(header_style="bold")
    for column in (
        "leg",
        "base joint A \\[m]",
        "drive axis u",
        "arm \\[m]",
        "rod \\[m]",
        "platform joint c \\[m]",
        "q limits \\[deg]",
    ):
        table.add_column(column, justify="right")
    for i in range(6):
        table.add_row(
            str(i + 1),
            _vec(g.base_joints[i]),
            _vec(g.drive_axes[i], 3),
            f"{g.arm_lengths[i]:.4g}",
            f"{g.rod_lengths[i]:.4g}",
            _vec(g.platform_joints[i]),
            f"{np.degrees(model.joint_limits[i, 0]):.0f}..{np.degrees(model.joint_limits[i, 1]):.0f}",
        )
    console.print(table)
    home_index = float(singularity_index(model, model.home_pose)[0])
    m, b = model.motion_limits, model.braking_limits
    console.print(
        f"elbow branch {int(g.elbow_branch):+d}   home {_vec(model.home_pose)} (I = {home_index:.4f} m)\n"
        f"{_supervision_text(model)}\n"
        f"motion limits: {np.degrees(m.velocity).max():.0f} deg/s, {np.degrees(m.acceleration).max():.0f} deg/s^2, "
        f"{np.degrees(m.jerk).max():.0f} deg/s^3\n"
        f"braking limits: {np.degrees(b.velocity).max():.0f} deg/s, {np.degrees(b.acceleration).max():.0f} deg/s^2, "
        f"{np.degrees(b.jerk).max():.0f} deg/s^3\n"
        f"passive cones: universal {np.degrees(model.universal_cone_half_angle):.0f} deg, "
        f"spherical {np.degrees(model.spherical_cone_half_angle):.0f} deg\n"
        f"reach through home at the home attitude (joints inside their limits; I not checked): {box.text()}"
    )
    return ExitCode.SAFE


def _supervision_text(model: Robot) -> str:
    """Thresholds, controller rate, stop models, reaction time and tool: what ``validate`` checks with."""
    tool = "none"
    if np.any(model.tool):
        tool = f"[{' '.join(f'{v * 1e3:g}' for v in model.tool[:3])} mm, "
        tool += f"{' '.join(f'{np.degrees(v):g}' for v in model.tool[3:])} deg]"
    return (
        f"thresholds: stop {model.stop_threshold_m} m, release {model.release_threshold_m} m   "
        f"controller {model.rate_hz:g} Hz, stops {'+'.join(model.stop_models)}, reaction "
        f"{model.reaction_s * 1e3:g} ms\ntool (TCP in the platform frame): {tool}"
    )


@robot.command(epilog="Example:\n\n  hexa-check robot urdf -o hexa.urdf")
@robot_option
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write to FILE instead of stdout.")
def urdf(robot_ref: str, output: str | None) -> int:
    """Export the open-tree URDF; the five loop closures are listed in its header comment."""
    from hexa_check.robot.loader import load_robot
    from hexa_check.robot.urdf import urdf_text

    model = load_robot(robot_ref)
    text = urdf_text(model)
    _emit(text, output)
    return ExitCode.SAFE


@robot.command(epilog="Example:\n\n  hexa-check robot mjcf -o hexa.xml")
@robot_option
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write to FILE instead of stdout.")
@click.option(
    "--payload/--no-payload", default=True, show_default=True, help="Weld the file's payload to the platform."
)
def mjcf(robot_ref: str, output: str | None, payload: bool) -> int:
    """Export the MuJoCo model (MJCF): arm hinges, universal joints, free platform, six connect loops, servos."""
    from hexa_check.physics.mjcf import ModelOptions, mjcf_text
    from hexa_check.robot.loader import load_robot

    text = mjcf_text(load_robot(robot_ref), ModelOptions(payload=payload))
    _emit(text, output)
    return ExitCode.SAFE


def _emit(text: str, output: str | None) -> None:
    """Write an exported model to ``output`` (whole or not at all), or print it."""
    if output:
        from hexa_check.atomic import write_text_atomic

        write_text_atomic(output, text)
        click.echo(f"wrote {output}", err=True)
    else:
        click.echo(text, nl=False)


def _vec(v: np.ndarray, digits: int = 4) -> str:
    return "[" + " ".join(f"{x:.{digits}g}" for x in v) + "]"


def _show_ups(model, console, box) -> ExitCode:
    """``robot show`` of a robot with prismatic actuators (6-UPS, 6-PUS): legs, limits in length units."""
    from rich.table import Table

    from hexa_check.index.measure import singularity_index
    from hexa_check.kinematics.inverse import solve_legs
    from hexa_check.robot.model import PusGeometry

    g = model.geometry
    pus = isinstance(g, PusGeometry)
    table = Table(header_style="bold")
    columns = (
        ("leg", "rail point A \\[m]", "rail direction u", "rod \\[m]", "platform joint c \\[m]", "slider at home \\[m]",
         "slider limits \\[m]")
        if pus
        else ("leg", "base joint A \\[m]", "platform joint c \\[m]", "length at home \\[m]", "stroke \\[m]")
    )  # fmt: skip
    for column in columns:
        table.add_column(column, justify="right")
    home = solve_legs(model, model.home_pose).joints[0]
    for i in range(6):
        limits = f"{model.joint_limits[i, 0]:.4g}..{model.joint_limits[i, 1]:.4g}"
        if pus:
            row = (_vec(g.rail_points[i]), _vec(g.rail_directions[i], 3), f"{g.rod_lengths[i]:.4g}")
            table.add_row(str(i + 1), *row, _vec(g.platform_joints[i]), f"{home[i]:.4f}", limits)
        else:
            table.add_row(str(i + 1), _vec(g.base_joints[i]), _vec(g.platform_joints[i]), f"{home[i]:.4f}", limits)
    console.print(f"architecture {model.architecture}")
    console.print(table)
    home_index = float(singularity_index(model, model.home_pose)[0])
    m, b = model.motion_limits, model.braking_limits
    branch = f"slider branch {int(g.slider_branch):+d}   " if pus else ""
    cones = "rod directions at home" if pus else "base and platform normals"
    console.print(
        f"{branch}home {_vec(model.home_pose)} (I = {home_index:.4f} m)\n"
        f"{_supervision_text(model)}\n"
        f"motion limits: {m.velocity.max():g} m/s, {m.acceleration.max():g} m/s^2, {m.jerk.max():g} m/s^3\n"
        f"braking limits: {b.velocity.max():g} m/s, {b.acceleration.max():g} m/s^2, {b.jerk.max():g} m/s^3\n"
        f"passive cones (about the {cones}): universal "
        f"{np.degrees(model.universal_cone_half_angle):.0f} deg, "
        f"spherical {np.degrees(model.spherical_cone_half_angle):.0f} deg\n"
        f"reach through home at the home attitude (joints inside their limits; I not checked): {box.text()}"
    )
    return ExitCode.SAFE
