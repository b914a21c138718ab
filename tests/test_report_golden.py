"""Golden files for every report format (coverage.py ``tests/goldtest.py`` style).

Three small inputs in tests/data (one safe, one index finding, one invalid file) are validated
once; each format's text (and the HTML page of the index finding) is scrubbed of volatile fields
(absolute paths, the tool version, JSON floats beyond 6 significant digits) and compared with
tests/golden/. Regenerate with

    HEXA_CHECK_UPDATE_GOLDEN=1 .venv/bin/pytest tests/test_report_golden.py
"""

from __future__ import annotations

import json
import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import pytest

from hexa_check import __version__
from hexa_check.report.github import render_github
from hexa_check.report.gitlab import render_gitlab
from hexa_check.report.json_report import render_json
from hexa_check.report.junit import render_junit
from hexa_check.report.markdown import render_markdown
from hexa_check.report.sarif import render_sarif
from hexa_check.report.terminal import render_terminal
from hexa_check.validation import TrajectoryResult, validate_file

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = Path(__file__).resolve().parent / "golden"
INPUTS = ("tests/data/golden_safe.yaml", "tests/data/golden_index.yaml", "tests/data/golden_error.yaml")
UPDATE = os.environ.get("HEXA_CHECK_UPDATE_GOLDEN") == "1"
VERSION = "<version>"
GITHUB_LINE = re.compile(r"^::error file=[^,]+,line=\d+,title=[^:]+::.+$")


@pytest.fixture(scope="module")
def results() -> list[TrajectoryResult]:
    """The three inputs validated from the repository root, so that paths are relative."""
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(ROOT)
        return [validate_file(path) for path in INPUTS]


def scrub_text(text: str) -> str:
    """Absolute paths -> relative, the tool version -> <version>."""
    text = text.replace(str(ROOT) + os.sep, "")
    return text.replace(f'"version": "{__version__}"', f'"version": "{VERSION}"')


def _round(value: Any) -> Any:
    if isinstance(value, float):
        return float(f"{value:.6g}")
    if isinstance(value, list):
        return [_round(v) for v in value]
    if isinstance(value, dict):
        return {k: _round(v) for k, v in value.items()}
    return value


def scrub_json(text: str) -> str:
    """Text scrub, then every float to 6 significant digits and the version field replaced."""
    report = _round(json.loads(scrub_text(text)))
    report["tool"]["version"] = VERSION
    return json.dumps(report, indent=2) + "\n"


def scrub_junit(text: str) -> str:
    """Text scrub, then the wall times (``time="1.234"``) -> ``time="<s>"``."""
    return re.sub(r'time="[0-9.]+"', 'time="<s>"', scrub_text(text))


def scrub_sarif(text: str) -> str:
    """Text scrub, then the tool version."""
    log = json.loads(scrub_text(text))
    log["runs"][0]["tool"]["driver"]["version"] = VERSION
    return json.dumps(log, indent=2) + "\n"


FORMATS: dict[str, tuple[Callable[[Sequence[TrajectoryResult]], str], Callable[[str], str]]] = {
    "validate.txt": (lambda results: render_terminal(results, plain=True), scrub_text),
    "validate.json": (render_json, scrub_json),
    "validate.junit.xml": (render_junit, scrub_junit),
    "validate.github.txt": (render_github, scrub_text),
    "validate.sarif": (render_sarif, scrub_sarif),
    "validate.gitlab.json": (render_gitlab, scrub_text),
    "validate.md": (render_markdown, scrub_text),
}


def check_golden(name: str, actual: str) -> None:
    """Compare ``actual`` with tests/golden/``name`` (or rewrite it with HEXA_CHECK_UPDATE_GOLDEN=1)."""
    path = GOLDEN / name
    if UPDATE:
        GOLDEN.mkdir(exist_ok=True)
        path.write_text(actual, encoding="utf-8")
    assert path.exists(), f"{path} missing: run with HEXA_CHECK_UPDATE_GOLDEN=1 to create it"
    expected = path.read_text(encoding="utf-8")
    assert actual == expected, f"{name} differs from the golden file (HEXA_CHECK_UPDATE_GOLDEN=1 regenerates it)"


def test_inputs_give_safe_unsafe_error(results: list[TrajectoryResult]) -> None:
    assert [r.status for r in results] == ["safe", "unsafe", "error"]
    assert [f.cause for f in results[1].findings] == ["index"]
    assert results[2].error_line == 8
    expected = "tests/data/golden_error.yaml:8: segments[0].linear: unknown key 'sped'; did you mean 'speed'?"
    assert results[2].error == expected


@pytest.mark.parametrize("name", list(FORMATS))
def test_report_matches_golden(results: list[TrajectoryResult], name: str) -> None:
    render, scrub = FORMATS[name]
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(ROOT)  # (SARIF, GitLab and Markdown paths are relative to the current folder)
        actual = scrub(render(results))
    assert str(ROOT) not in actual
    if name == "validate.json":
        assert f'"version": "{VERSION}"' in actual
    check_golden(name, actual)


def scrub_html(text: str) -> str:
    """Text scrub, then the footer's version; wall times (``12.3 ms``/``1.2 s`` after "in ") -> ``<s>``."""
    text = scrub_text(text).replace(f"hexa-check {__version__}", f"hexa-check {VERSION}")
    return re.sub(r"(checked|rendered|written) in [0-9.]+ m?s", r"\1 in <s>", text)


def test_html_page_matches_golden(results: list[TrajectoryResult]) -> None:
    """The page of the programme with an index finding (summary, findings, escapes, traces, slices),
    rendered as ``validate --html reports`` would write it (links relative to the reports folder)."""
    from hexa_check.report.html.page import render_page
    from hexa_check.report.html.page_data import with_page_data

    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(ROOT)
        actual = scrub_html(render_page(with_page_data(results[1]), ROOT / "reports"))
    assert str(ROOT) not in actual and f"hexa-check {VERSION}" in actual
    assert 'href="../tests/data/golden_index.yaml"' in actual
    check_golden("validate.index.html", actual)


def test_scrubbers_remove_volatile_fields() -> None:
    raw = {"tool": {"name": "hexa-check", "version": __version__}, "file": f"{ROOT}{os.sep}a.yaml", "x": 0.123456789}
    expected = {"tool": {"name": "hexa-check", "version": VERSION}, "file": "a.yaml", "x": 0.123457}
    assert json.loads(scrub_json(json.dumps(raw))) == expected
    assert scrub_text(f"{ROOT}{os.sep}tests/data/x.yaml:3: bad") == "tests/data/x.yaml:3: bad"
    assert scrub_html(f"<footer>hexa-check {__version__}: checked in 1.25 s</footer>") == (
        f"<footer>hexa-check {VERSION}: checked in <s></footer>"
    )


def test_junit_parses_with_one_testcase_per_trajectory(results: list[TrajectoryResult]) -> None:
    root = ET.fromstring(render_junit(results))
    assert root.tag == "testsuites"
    assert (root.get("tests"), root.get("failures"), root.get("errors")) == ("3", "1", "1")
    cases = root.findall("./testsuite/testcase")
    assert [c.get("name") for c in cases] == list(INPUTS)
    assert [len(c.findall("failure")) for c in cases] == [0, 1, 0]
    assert [len(c.findall("error")) for c in cases] == [0, 0, 1]
    failure = cases[1].find("failure")
    assert failure is not None
    assert failure.get("message") == "1 unsafe segment(s); first at line 8: index"
    assert failure.text is not None and failure.text.startswith("tests/data/golden_index.yaml:8 (tilt in): index: ")


def test_github_lines_are_annotations(results: list[TrajectoryResult]) -> None:
    lines = render_github(results).splitlines()
    errors = [line for line in lines if line.startswith("::error")]
    notices = [line for line in lines if line.startswith("::notice")]
    assert len(errors) == 2  # the index finding and the bad file; nothing for the safe one
    assert len(notices) == 2  # the policy of each checked trajectory; none for the bad file
    assert len(lines) == 4
    for line in errors:
        assert GITHUB_LINE.match(line), line
    assert errors[0].startswith("::error file=tests/data/golden_index.yaml,line=8,title=hexa-check index::")
    assert errors[1].startswith("::error file=tests/data/golden_error.yaml,line=8,title=hexa-check input error::")
    assert notices[0].startswith("::notice file=tests/data/golden_safe.yaml,title=hexa-check policy::robot builtin:")


def test_json_report_shape(results: list[TrajectoryResult]) -> None:
    report = json.loads(render_json(results))
    assert report["format_version"] == 1
    assert report["units"] == {"length": "m", "angle": "rad", "time": "s"}
    safe, unsafe, error = report["trajectories"]
    assert (safe["segments"], safe["samples"]) == ([], results[0].samples)
    assert [s["cause"] for s in unsafe["segments"]] == ["index"]
    assert set(error) == set(safe) == set(unsafe)  # one shape: the error's fields are null
    assert {k for k, v in error.items() if v not in (None, [], 0, "")} == {"file", "status", "error", "line", "kind"}
