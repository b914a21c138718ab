"""GitLab Code Quality report (JSON array): findings in the merge request's diff and widget."""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

from hexa_check.report.issues import INPUT_ERROR, report_issues
from hexa_check.results import TrajectoryResult


def _severity(rule: str, level: str) -> str:
    """GitLab's scale (info, minor, major, critical, blocker): a bad file blocks, a finding is critical."""
    if rule == INPUT_ERROR:
        return "blocker"
    return "critical" if level == "error" else "major"


def code_quality(results: Sequence[TrajectoryResult], root: str | None = None) -> list[dict[str, Any]]:
    """One Code Quality entry per issue; paths relative to ``root`` (default: the current folder)."""
    return [
        {
            "description": issue.message,
            "check_name": f"hexa-check/{issue.rule}",
            "fingerprint": issue.fingerprint,
            "severity": _severity(issue.rule, issue.level),
            "location": {"path": issue.path, "lines": {"begin": issue.line}},
        }
        for issue in report_issues(results, root)
    ]


def render_gitlab(results: Sequence[TrajectoryResult], root: str | None = None) -> str:
    """The Code Quality JSON text."""
    return json.dumps(code_quality(results, root), indent=2) + "\n"
