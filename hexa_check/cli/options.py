"""Options shared by several commands."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import click

robot_option = click.option(
    "--robot",
    "robot_ref",
    default="hexa",
    show_default=True,
    metavar="NAME|PATH",
    help="Built-in robot name or robot YAML file.",
)


def pose_units_option(what: str) -> Callable[[Any], Any]:
    """``--units LENGTH,ANGLE`` of the poses the command reads (``what``: e.g. "--pose and --poses")."""
    return click.option(
        "--units",
        "units_text",
        default="m,rad",
        show_default=True,
        metavar="LENGTH,ANGLE",
        help=f"Units of {what} values: m|mm|cm and rad|deg, e.g. mm,deg.",
    )


units_option = pose_units_option("--pose and --poses")
json_option = click.option("--json", "as_json", is_flag=True, help="Print JSON (SI units) instead of a table.")


def pose_option(help_text: str) -> Callable[[Any], Any]:
    """``--pose X Y Z ROLL PITCH YAW`` (six numbers; negative values work)."""
    return click.option(
        "--pose",
        nargs=6,
        type=float,
        default=None,
        metavar="X Y Z ROLL PITCH YAW",
        help=help_text,
    )
