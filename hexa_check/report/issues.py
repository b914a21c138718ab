"""Findings, input errors and policy warnings as one flat list of located issues.

The code-scanning formats (SARIF, GitLab Code Quality) and the Markdown summary all show the same
thing: what is wrong, where (a file relative to the repository, a line), how bad, and a
fingerprint that stays the same from run to run so that a CI server can tell new issues from old.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Sequence
from dataclasses import dataclass

from hexa_check.results import CAUSE_TEXT, CAUSES, Cause, TrajectoryResult

INPUT_ERROR = "input-error"  #: rule of a file that could not be checked
POLICY_WEAKENED = "policy-weakened"  #: rule of a command-line option that made the check weaker

#: every rule id, and what it means (findings first, in CAUSES order)
RULES: dict[str, str] = {
    **{str(cause): CAUSE_TEXT[Cause(cause)] for cause in CAUSES},
    INPUT_ERROR: "the file could not be checked (bad input): fail closed",
    POLICY_WEAKENED: "an option made this run check less than the robot's own policy",
}


@dataclass(frozen=True)
class Issue:
    """One thing to show on a line of a file."""

    rule: str  #: a cause of CAUSES, INPUT_ERROR or POLICY_WEAKENED
    level: str  #: "error" (fails the gate) or "warning"
    path: str  #: the file, relative to the report's root when inside it, "/" separated
    line: int  #: 1-based line (1 when the file has no better one)
    message: str  #: one line
    fingerprint: str  #: sha256 hex of path, rule, line and occurrence: stable across runs
    trajectory: str  #: the trajectory file the issue belongs to (as given)


def relative_path(path: str, root: str | None = None) -> str:
    """``path`` relative to ``root`` (default: the current folder) when inside it, "/" separated;
    a path outside ``root`` absolute (relative to ``root`` it would name another file)."""
    base = os.path.abspath(root or os.curdir)
    full = os.path.abspath(path)
    inside = full == base or full.startswith(base.rstrip(os.sep) + os.sep)
    return (os.path.relpath(full, base) if inside else full).replace(os.sep, "/")


def without_location(message: str, file: str, line: int | None) -> str:
    """An error line ``file:line: text`` -> ``text`` (the location is given separately)."""
    for prefix in (f"{file}:{line}: ", f"{file}: "):
        if message.startswith(prefix):
            return message[len(prefix) :]
    return message


def report_issues(results: Sequence[TrajectoryResult], root: str | None = None) -> list[Issue]:
    """Every finding, input error and policy warning of ``results``, in report order."""
    raw: list[tuple[str, str, str, int, str, str]] = []
    for result in results:
        path = relative_path(result.file, root)
        if result.status == "error":
            where = result.error_file or result.file
            message = without_location(result.error or "error", where, result.error_line)
            at = path if result.error_file is None else relative_path(result.error_file, root)
            raw.append((INPUT_ERROR, "error", at, result.error_line or 1, message, result.file))
        if result.policy is not None:
            for warning in result.policy.warnings:
                raw.append((POLICY_WEAKENED, "warning", path, 1, warning, result.file))
        for f in result.findings:
            where = path if f.file is None else relative_path(f.file, root)
            models = f.models_text
            named = f" ({f.step_name})" if f.step_name else ""
            text = f"{f.cause}{named}: {f.start_s:.3f}-{f.end_s:.3f} s: {f.message}{models}"
            raw.append((f.cause, "error", where, f.line, text, result.file))
    seen: dict[tuple[str, str, int], int] = {}
    issues = []
    for rule, level, path, line, message, trajectory in raw:
        key = (path, rule, line)
        seen[key] = seen.get(key, 0) + 1
        digest = hashlib.sha256(f"{path}\0{rule}\0{line}\0{seen[key]}".encode()).hexdigest()
        issues.append(Issue(rule, level, path, line, message, digest, trajectory))
    return issues
