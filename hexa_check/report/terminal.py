"""Terminal report: a verdict line per trajectory, a findings table, a summary line."""

from __future__ import annotations

import io
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from hexa_check.report.summary import summary_line
from hexa_check.results import CAUSE_TEXT, Status, TrajectoryResult

if TYPE_CHECKING:
    from rich.console import JustifyMethod

STATUS_STYLE = {
    Status.SAFE: ("SAFE", "bold green"),
    Status.UNSAFE: ("UNSAFE", "bold red"),
    Status.ERROR: ("ERROR", "bold magenta"),
}


def certified_text(result: TrajectoryResult) -> str:
    """One line on what the verdict rests on: the proven bound between samples and through stops."""
    margin = result.certified_margin_m
    if margin is None:
        return "certified: no (some period or stop has no proven bound)"
    lowest = margin + result.stop_threshold_m
    word = "yes" if result.certified else "no"
    return (
        f"certified: {word}, proven I >= {lowest * 1e3:.2f} mm between samples and through every stop "
        f"(margin {margin * 1e3:+.2f} mm)"
    )


def _mm(value: float | None) -> str:
    return "-" if value is None else f"{value * 1e3:.1f}"


def _m(value: float | None, digits: int = 4) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def _band(band: dict[str, Any]) -> str:
    lo, hi = band["index_from_m"], band["index_to_m"]
    if lo is None:
        return f"I < {hi:g}"
    if hi is None:
        return f"I >= {lo:g}"
    return f"{lo:g} <= I < {hi:g}"


def physics_lines(result: TrajectoryResult) -> list[str]:
    """The physics backend's figures as text lines (terminal and HTML)."""
    p: Any = result.physics
    limits = [v for v in p["torque_limits_nm"] if v is not None]
    unit = p.get("effort_unit", "N m")  # "N": forces of prismatic actuators
    word = "force" if unit == "N" else "torque"
    limit = f" (limit {min(limits):g} {unit})" if limits else " (no limit)"
    joints = p["joint_tracking_error_max_rad"] * 1e3  # [m] on prismatic actuators: shown in mm
    joint_text = f"actuators max {joints:.3f} mm" if unit == "N" else f"joints max {joints:.3f} mrad"
    lines = [
        f"physics ({result.backend}, {p['physics_timestep_s'] * 1e3:g} ms steps): tracking max "
        f"{p['tracking_error_max_m'] * 1e3:.3f} mm (tolerance {p['tracking_tolerance_m'] * 1e3:.2f} mm), {joint_text}, "
        f"loop closure max {p['loop_closure_error_max_m'] * 1e3:.4f} mm",
        f"{word} max [{unit}] " + " ".join(f"{v:.1f}" for v in p["torque_max_nm"]) + limit
        + f", saturated in {p['saturated_cycles']} cycles",
    ]  # fmt: skip
    stop = p.get("stop")
    if stop is not None:
        real, kin = stop["realised"], stop["kinematic"]
        text = (
            f"stop: realised {real['duration_s'] * 1e3:.0f} ms / {real['distance_m'] * 1e3:.2f} mm, "
            f"lowest I {_m(real['index_min'])} m"
        )
        if kin is not None:
            text += (
                f"; kinematic {kin['duration_s'] * 1e3:.0f} ms / {kin['distance_m'] * 1e3:.2f} mm, "
                f"lowest I {_m(kin['index_min'])} m"
            )
        lines.append(text)
    return lines


@dataclass(frozen=True)
class TerminalReporter:
    """The terminal report (:class:`hexa_check.report.core.Reporter`)."""

    plain: bool = True  #: no colour, 120 columns (for a file); else as stdout's console prints

    def render(self, results: Sequence[TrajectoryResult]) -> str:
        """The report's text."""
        return render_terminal(results, self.plain)


def render_terminal(results: Sequence[TrajectoryResult], plain: bool) -> str:
    """The report as text: with ``plain`` without colour, tables at 120 columns and no line wrapped
    (for a file: a ``file:line: ...`` line stays one line for grep), else as stdout's console
    would print it (colour and width of a terminal, plain text otherwise)."""
    from rich.console import Console

    from hexa_check.report.console import make_console

    if plain:
        buffer = io.StringIO()
        console = Console(file=buffer, no_color=True, width=120, highlight=False, soft_wrap=True)
        _print_report(console, results)
        return buffer.getvalue()
    console = make_console()
    with console.capture() as captured:
        _print_report(console, results)
    return str(captured.get())


def _print_report(console: Any, results: Sequence[TrajectoryResult]) -> None:
    from rich.markup import escape
    from rich.table import Table

    for result in results:
        label, style = STATUS_STYLE[result.status]
        if result.status == Status.ERROR:
            console.print(f"[{style}]{label:6}[/] {escape(result.error or '')}")
            continue
        console.print(
            f"[{style}]{label:6}[/] [bold]{escape(result.file)}[/]  {result.duration_s:.2f} s, "
            f"{result.samples} samples at {result.rate_hz:g} Hz, "
            + (
                "lowest I not evaluable (no sample reachable)"
                if result.index_min is None
                else f"lowest I {_m(result.index_min)} m"
            )
            + (f" at {result.index_min_s:.3f} s" if result.index_min_s is not None else "")
            + f"  (stop {result.stop_threshold_m:.3f} m, {result.stop_model} stops)"
        )
        if result.certified is not None:
            console.print("  " + certified_text(result))
        if result.certificate_assumption is not None:
            console.print(f"  certificate assumes: {escape(result.certificate_assumption)}")
        if result.policy is not None:
            policy: Any = result.policy
            console.print(f"  policy: {escape(policy.summary())}")
            for warning in policy.warnings:
                console.print(f"  [bold yellow]warning[/]: {escape(warning)}")
        if result.events:
            console.print(
                "  supervisor: " + " -> ".join(f"{e.state} {e.t_s:.3f} s (I {_m(e.index)})" for e in result.events)
            )
        if result.backend != "kinematic" and result.physics:
            for text in physics_lines(result):
                console.print("  " + escape(text))
        if result.torques is not None:
            torques: Any = result.torques
            peaks, bands = torques["max_abs"], torques["by_index"]
            unit = torques.get("unit", "N m")
            words, symbol = ("forces", "F") if unit == "N" else ("torques", "tau")  # prismatic actuators: N
            band_text = ", ".join(f"{_band(b)}: {b['max_abs']:.1f}" for b in bands if b["max_abs"] is not None)
            console.print(
                f"  {words}: max |{symbol}| {max(p for p in peaks if p is not None):.1f} {unit}; "
                f"by I band {band_text} {unit}"
                if any(p is not None for p in peaks)
                else f"  {words}: not evaluable"
            )
        if not result.findings:
            continue
        table = Table(box=None, pad_edge=False, header_style="bold", show_edge=False)
        columns: tuple[tuple[str, JustifyMethod], ...] = (
            ("line", "right"),
            ("cause", "left"),
            ("from \\[s]", "right"),
            ("to \\[s]", "right"),
            ("min I \\[m]", "right"),
            ("stop min I \\[m]", "right"),
            ("latest safe trip \\[s]", "right"),
            ("stop \\[ms / mm]", "right"),
        )
        for column, justify in columns:
            table.add_column(column, justify=justify)
        for f in result.findings:
            stop = (
                "-"
                if f.latest_safe_stop_time_s is None
                else f"{f.latest_safe_stop_time_s * 1e3:.0f} / {_mm(f.latest_safe_stop_distance_m)}"
            )
            table.add_row(
                str(f.line) if f.file is None else f"{escape(os.path.basename(f.file))}:{f.line}",
                f"[red]{f.cause}[/]",
                f"{f.start_s:.3f}",
                f"{f.end_s:.3f}",
                _m(f.index_min),
                _m(f.stop_index_min),
                _m(f.latest_safe_trip_s, 3),
                stop,
            )
        console.print(table)
        for n, f in enumerate(result.findings):
            models = f.models_text
            where = escape(f.file or result.file)
            console.print(
                f"  {where}:{f.line}{escape(f.label)}: [bold]{f.cause}[/] ({CAUSE_TEXT[f.cause]}): {escape(f.message)}"
                + escape(models)
            )
            way_out = result.escapes[n] if n < len(result.escapes) else None
            if way_out is not None and not way_out.needed:
                console.print(
                    f"      no escape needed: the robot stops at I = {way_out.index[0]:.4f} m, at or above the "
                    f"release threshold ({result.release_threshold_m:.3f} m)"
                )
            elif way_out is not None:
                moved = ", ".join(
                    f"{axis} {value * (1e3 if i < 3 else 57.29577951308232):+.1f}{'mm' if i < 3 else 'deg'}"
                    for i, (axis, value) in enumerate(
                        zip(("x", "y", "z", "roll", "pitch", "yaw"), way_out.displacement, strict=False)
                    )
                    if abs(value) * (1e3 if i < 3 else 57.29577951308232) >= 0.05
                )
                verdict = "escape" if way_out.ok else "[red]no escape[/]"
                if not math.isfinite(way_out.final_index):
                    console.print(f"      {verdict}: {escape(way_out.message)}")
                else:
                    console.print(
                        f"      {verdict} {way_out.duration_s:.2f} s to I = {way_out.final_index:.4f} m: {moved or '-'}"
                    )
            proposal = result.proposals[n] if n < len(result.proposals) else None
            if proposal is not None:
                console.print(f"      proposal ({proposal.kind}): {escape(proposal.summary)}")
        if result.proposal_file:
            console.print(
                f"  adjusted trajectory: {escape(result.proposal_file)} (re-validated: {result.proposal_status})"
            )
    console.print(summary_line(results))
