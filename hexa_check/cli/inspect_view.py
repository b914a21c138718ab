"""Terminal form of ``inspect``: the index against both thresholds, close lambdas, near limits."""

from __future__ import annotations

import numpy as np

from hexa_check.cli.console import make_console
from hexa_check.pose_report import NEAR_LIMIT_RAD, PoseReport
from hexa_check.robot.model import POSE_AXES, Robot
from hexa_check.units import Units


def render_reports(reports: list[PoseReport], robot: Robot, units: Units) -> None:
    """Print one block per pose (a summary table when there are many)."""
    console = make_console()
    if len(reports) > 3:
        _summary_table(console, reports, units)
        return
    for report in reports:
        _one(console, report, robot, units)


def _fmt_pose(pose: np.ndarray, units: Units) -> str:
    k, r = 1.0 / units.length_to_m, 1.0 / units.angle_to_rad
    parts = [f"{axis} {pose[i] * (k if i < 3 else r):.4g}" for i, axis in enumerate(POSE_AXES)]
    return "  ".join(parts) + f"  \\[{units.length}, {units.angle}]"


def _verdict(report: PoseReport) -> tuple[str, str]:
    if report.index is None:
        return f"not evaluable: {report.status}", "bold red"
    if not report.within_limits:
        return "outside joint limits", "bold red"
    if report.index <= report.stop_threshold_m:
        return "below the stop threshold: the supervisor would stop here", "bold red"
    if report.index < report.release_threshold_m:
        return "between stop and release thresholds (hysteresis band)", "yellow"
    return "clear of both thresholds", "green"


def _one(console, report: PoseReport, robot: Robot, units: Units) -> None:
    from rich.table import Table

    console.print(f"[bold]Pose[/]  {_fmt_pose(report.pose, units)}")
    text, style = _verdict(report)
    if report.index is not None:
        margin = report.index - report.stop_threshold_m
        console.print(
            f"[bold]Index[/] I = [{style}]{report.index:.5f} m[/]   stop {report.stop_threshold_m:.3f} m "
            f"({margin:+.5f})   release {report.release_threshold_m:.3f} m   -> [{style}]{text}[/]"
        )
        lam = report.lambdas
        close = report.close_lambdas
        note = {1: "distinct", 2: "two smallest close: near gaining 2 DOF", 3: "all three close: near gaining 3 DOF"}[
            close
        ]
        console.print(f"[bold]lambda[/] {lam[0]:.4g}  {lam[1]:.4g}  {lam[2]:.4g} m^2   ({note})")
        twist = report.least_constrained_twist
        console.print(
            f"[bold]Least-constrained twist[/] omega \\[{twist[0]:+.3f} {twist[1]:+.3f} {twist[2]:+.3f}]"
            f"  v \\[{twist[3]:+.4f} {twist[4]:+.4f} {twist[5]:+.4f}] m"
        )
        grad = report.gradient
        if np.all(np.isfinite(grad)):
            parts = "  ".join(f"{axis} {grad[i]:+.4f}" for i, axis in enumerate(POSE_AXES))
            unit_dir = grad / (np.linalg.norm(grad) or 1.0)
            top = [POSE_AXES[i] for i in np.argsort(-np.abs(unit_dir))[:3] if abs(unit_dir[i]) > 0.2]
            console.print(
                f"[bold]Gradient[/] dI/dp  {parts}  \\[m/m, m/rad]; escape mostly along {', '.join(top) or '-'}"
            )
    else:
        console.print(f"[bold]Index[/] [{style}]{text}[/]")
    if not report.reachable and report.index is None:
        console.print()
        return
    table = Table(box=None, pad_edge=False, header_style="bold")
    scale, unit = robot.motion_limits.scale, robot.motion_limits.unit  # deg (6-RUS) or mm (6-UPS)
    for column in (
        "leg",
        f"q \\[{unit}]",
        f"limits \\[{unit}]",
        f"margin \\[{unit}]",
        "U-joint \\[deg]",
        "S-joint \\[deg]",
        "note",
    ):
        table.add_column(column, justify="right" if column != "note" else "left")
    lim = robot.joint_limits * scale
    for i in range(6):
        notes = []
        if report.joint_margin[i] < 0:
            notes.append("[red]active joint outside its range[/]")
        elif report.joint_margin[i] < NEAR_LIMIT_RAD:
            notes.append("[yellow]near active limit[/]")
        if report.universal_angle[i] > robot.universal_cone_half_angle:
            notes.append("[red]U-joint outside cone[/]")
        if report.spherical_angle[i] > robot.spherical_cone_half_angle:
            notes.append("[red]S-joint outside cone[/]")
        table.add_row(
            str(i + 1),
            f"{report.joints[i] * scale:.2f}",
            f"{lim[i, 0]:.0f}..{lim[i, 1]:.0f}",
            f"{report.joint_margin[i] * scale:.2f}",
            f"{np.degrees(report.universal_angle[i]):.1f}/{np.degrees(robot.universal_cone_half_angle):.0f}",
            f"{np.degrees(report.spherical_angle[i]):.1f}/{np.degrees(robot.spherical_cone_half_angle):.0f}",
            ", ".join(notes),
        )
    console.print(table)
    console.print()


def _summary_table(console, reports: list[PoseReport], units: Units) -> None:
    from rich.table import Table

    table = Table(header_style="bold")
    for column in ("#", "pose", "I \\[m]", "verdict"):
        table.add_column(column)
    for n, report in enumerate(reports, start=1):
        text, style = _verdict(report)
        index = f"{report.index:.5f}" if report.index is not None else "-"
        table.add_row(str(n), _fmt_pose(report.pose, units), f"[{style}]{index}[/]", f"[{style}]{text}[/]")
    console.print(table)
    unsafe = sum(not r.safe for r in reports)
    console.print(f"{len(reports)} poses, {unsafe} unsafe")
