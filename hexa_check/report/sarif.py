"""SARIF 2.1.0 (GitHub code scanning and other SARIF viewers): one rule per cause, one result per issue."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any
from urllib.parse import quote

from hexa_check.report.issues import RULES, report_issues
from hexa_check.results import TrajectoryResult
from hexa_check.version import __version__

SARIF_SCHEMA = "https://json.schemastore.org/sarif-2.1.0.json"
FINGERPRINT_KEY = "hexaCheckIssue/v1"  #: partialFingerprints key (path, rule, line, occurrence)


def _rule(rule_id: str, text: str) -> dict[str, Any]:
    level = "warning" if rule_id == "policy-weakened" else "error"
    return {
        "id": rule_id,
        "name": "".join(word.capitalize() for word in rule_id.replace("-", "_").split("_")),
        "shortDescription": {"text": text},
        "defaultConfiguration": {"level": level},
    }


def sarif_log(results: Sequence[TrajectoryResult], root: str | None = None) -> dict[str, Any]:
    """The SARIF log as a JSON-ready dict; paths relative to ``root`` (default: the current folder)."""
    rule_ids = list(RULES)
    sarif_results = []
    for issue in report_issues(results, root):
        sarif_results.append(
            {
                "ruleId": issue.rule,
                "ruleIndex": rule_ids.index(issue.rule),
                "level": issue.level,
                "message": {"text": issue.message},
                "locations": [
                    {
                        "physicalLocation": {
                            "artifactLocation": _artifact(issue.path),
                            "region": {"startLine": issue.line},
                        }
                    }
                ],
                "partialFingerprints": {FINGERPRINT_KEY: issue.fingerprint},
            }
        )
    return {
        "$schema": SARIF_SCHEMA,
        "version": "2.1.0",
        "runs": [
            {
                "tool": {
                    "driver": {
                        "name": "hexa-check",
                        "version": __version__,
                        "rules": [_rule(rule_id, text) for rule_id, text in RULES.items()],
                    }
                },
                "invocations": [{"executionSuccessful": not any(r.status == "error" for r in results)}],
                "results": sarif_results,
            }
        ],
    }


def render_sarif(results: Sequence[TrajectoryResult], root: str | None = None) -> str:
    """The SARIF 2.1.0 text."""
    return json.dumps(sarif_log(results, root), indent=2) + "\n"


def _artifact(path: str) -> dict[str, str]:
    """A SARIF artifactLocation: relative to the source root (%SRCROOT%, the folder the run started
    in), or an absolute ``file://`` URI for a file outside it (a relative URI would not resolve)."""
    if Path(path).is_absolute():
        return {"uri": Path(path).as_uri()}
    return {"uri": quote(path), "uriBaseId": "%SRCROOT%"}
