"""Terminal form of an escape: outcome, duration, per-axis displacement (as the paper's Fig. 3)."""

from __future__ import annotations

import numpy as np

from hexa_check.cli.console import make_console
from hexa_check.escape import EscapeResult
from hexa_check.robot.model import POSE_AXES
from hexa_check.units import Units


def render_escape(result: EscapeResult, units: Units) -> None:
    """Print the escape summary and a displacement table."""
    from rich.markup import escape
    from rich.table import Table

    console = make_console()
    style = "bold green" if result.ok else "bold red"
    console.print(f"[{style}]{'ESCAPE' if result.ok else 'NO ESCAPE'}[/]  {escape(result.message)}")
    locks = ", ".join(result.locks) or "none"
    console.print(
        f"duration {result.duration_s:.2f} s   I {result.index[0]:.4f} -> {result.final_index:.4f} m "
        f"(release {result.release_threshold_m:.3f} m)   locked: {locks}"
    )
    table = Table(header_style="bold")
    table.add_column("axis")
    table.add_column(f"start \\[{units.length}/{units.angle}]", justify="right")
    table.add_column("final", justify="right")
    table.add_column("displacement", justify="right")
    table.add_column("share", justify="right")
    k, r = 1.0 / units.length_to_m, 1.0 / units.angle_to_rad
    scale = np.array([k, k, k, r, r, r])
    moved = np.abs(result.displacement * scale)
    total = moved.sum() or 1.0
    for i, axis in enumerate(POSE_AXES):
        bar = "#" * round(20 * moved[i] / total)
        table.add_row(
            axis,
            f"{result.poses[0, i] * scale[i]:.3f}",
            f"{result.final_pose[i] * scale[i]:.3f}",
            f"{result.displacement[i] * scale[i]:+.3f}",
            f"{bar:<20}",
        )
    console.print(table)
