"""CI formats: SARIF 2.1.0, GitLab Code Quality, Markdown and the step summary, JUnit, the JSON report's
schema, FORCE_COLOR and --quiet."""

from __future__ import annotations

import json
import re
from pathlib import Path

import jsonschema
import pytest
from sarif_subset_schema import SARIF_SUBSET_SCHEMA

from hexa_check.cli.main import run
from hexa_check.findings import CAUSES
from hexa_check.report.gitlab import render_gitlab
from hexa_check.report.json_report import render_json
from hexa_check.report.junit import render_junit
from hexa_check.report.report_schema import report_schema
from hexa_check.report.sarif import FINGERPRINT_KEY, render_sarif
from hexa_check.validation import TrajectoryResult, ValidationOptions, validate_file

ROOT = Path(__file__).resolve().parents[1]
INPUTS = ("tests/data/golden_safe.yaml", "tests/data/golden_index.yaml", "tests/data/golden_error.yaml")
SHIPPED = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "trajectories").glob("*.yaml"))


@pytest.fixture(scope="module")
def results() -> list[TrajectoryResult]:
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(ROOT)
        return [validate_file(path) for path in INPUTS]


@pytest.fixture(scope="module")
def shipped(tmp_path_factory: pytest.TempPathFactory) -> list[TrajectoryResult]:
    """Every shipped programme validated, with proposals (written to a scratch folder)."""
    proposals = tmp_path_factory.mktemp("proposals")
    options = ValidationOptions(propose_dir=str(proposals), inputs=tuple(SHIPPED))
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(ROOT)
        return [validate_file(path, options) for path in SHIPPED]


def _in_root(render, results):  # type: ignore[no-untyped-def]
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(ROOT)
        return render(results)


# --- SARIF ---------------------------------------------------------------------------------------


def test_sarif_validates_against_the_specification_subset(results: list[TrajectoryResult]) -> None:
    log = json.loads(_in_root(render_sarif, results))
    jsonschema.Draft7Validator(SARIF_SUBSET_SCHEMA).validate(log)
    assert log["version"] == "2.1.0"


def test_sarif_rules_results_and_locations(results: list[TrajectoryResult]) -> None:
    run_ = json.loads(_in_root(render_sarif, results))["runs"][0]
    rules = run_["tool"]["driver"]["rules"]
    assert [r["id"] for r in rules] == [*CAUSES, "input-error", "policy-weakened"]  # one rule per cause
    assert len({r["id"] for r in rules}) == len(rules)
    found = run_["results"]
    assert [(r["ruleId"], r["level"]) for r in found] == [("index", "error"), ("input-error", "error")]
    for r in found:
        assert rules[r["ruleIndex"]]["id"] == r["ruleId"]
        location = r["locations"][0]["physicalLocation"]
        assert not location["artifactLocation"]["uri"].startswith(("/", "file:"))
    index, error = found
    assert index["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] == "tests/data/golden_index.yaml"
    assert index["locations"][0]["physicalLocation"]["region"] == {"startLine": 8}
    assert index["message"]["text"].startswith("index (tilt in): 0.273-0.484 s: I falls to 0.0232 m")
    assert error["message"]["text"] == "segments[0].linear: unknown key 'sped'; did you mean 'speed'?"
    assert error["locations"][0]["physicalLocation"]["region"] == {"startLine": 8}
    assert run_["invocations"] == [{"executionSuccessful": False}]


def test_fingerprints_are_stable_and_independent_of_how_the_path_was_given(results: list[TrajectoryResult]) -> None:
    """Same issues, files given by absolute path, rendered from the repository root: same fingerprints."""
    absolute = [validate_file(str(ROOT / path)) for path in INPUTS]

    def prints(rs: list[TrajectoryResult]) -> list[str]:
        log = json.loads(_in_root(render_sarif, rs))
        return [r["partialFingerprints"][FINGERPRINT_KEY] for r in log["runs"][0]["results"]]

    first = prints(results)
    assert first == prints(results) == prints(absolute)
    assert len(set(first)) == len(first) and all(re.fullmatch("[0-9a-f]{64}", p) for p in first)


def test_sarif_names_a_file_outside_the_source_root_by_an_absolute_uri(
    results: list[TrajectoryResult], tmp_path: Path
) -> None:
    """Run from another folder, the files lie outside the source root: their absolute paths were
    written as %SRCROOT%-relative URIs, which no viewer resolves (an audit's case)."""
    log = json.loads(render_sarif(results, root=str(tmp_path)))
    jsonschema.Draft7Validator(SARIF_SUBSET_SCHEMA).validate(log)
    for r in log["runs"][0]["results"]:
        location = r["locations"][0]["physicalLocation"]["artifactLocation"]
        assert location["uri"].startswith("file:///") and "uriBaseId" not in location
        assert Path(location["uri"].removeprefix("file://")).is_file()


def test_sarif_of_every_shipped_programme_validates(shipped: list[TrajectoryResult]) -> None:
    log = json.loads(_in_root(render_sarif, shipped))
    jsonschema.Draft7Validator(SARIF_SUBSET_SCHEMA).validate(log)
    found = log["runs"][0]["results"]
    assert len(found) == sum(len(r.findings) for r in shipped) > 0
    uris = {r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] for r in found}
    assert uris <= set(SHIPPED)


# --- GitLab Code Quality -------------------------------------------------------------------------


def test_gitlab_code_quality_has_the_documented_fields(results: list[TrajectoryResult]) -> None:
    entries = json.loads(_in_root(render_gitlab, results))
    assert isinstance(entries, list) and len(entries) == 2
    for entry in entries:
        assert set(entry) == {"description", "check_name", "fingerprint", "severity", "location"}
        assert isinstance(entry["description"], str) and entry["description"]
        assert entry["severity"] in ("info", "minor", "major", "critical", "blocker")
        assert set(entry["location"]) == {"path", "lines"}
        assert isinstance(entry["location"]["lines"]["begin"], int) and entry["location"]["lines"]["begin"] >= 1
        assert not entry["location"]["path"].startswith("/")
    index, error = entries
    assert (index["check_name"], index["severity"]) == ("hexa-check/index", "critical")
    assert index["location"] == {"path": "tests/data/golden_index.yaml", "lines": {"begin": 8}}
    assert (error["check_name"], error["severity"]) == ("hexa-check/input-error", "blocker")
    assert len({e["fingerprint"] for e in entries}) == 2


# --- JUnit ---------------------------------------------------------------------------------------


def test_junit_parses_with_junitparser_and_carries_time_and_policy(results: list[TrajectoryResult]) -> None:
    junitparser = pytest.importorskip("junitparser")
    text = render_junit(results)
    assert text.endswith("</testsuites>\n")
    xml = junitparser.JUnitXml.fromstring(text)
    (suite,) = list(xml)
    cases = list(suite)
    assert [c.name for c in cases] == list(INPUTS)
    for case, result in zip(cases, results, strict=True):
        assert case.time == pytest.approx(sum(result.seconds.values()), abs=1e-3)
    assert cases[1].time > 0 and suite.time == pytest.approx(sum(c.time for c in cases), abs=3e-3)
    assert [type(r).__name__ for c in cases for r in c.result] == ["Failure", "Error"]
    properties = {p.name: p.value for p in suite.properties()} if suite.properties() else {}
    assert properties == {}  # the policy is each case's own (they may differ)
    root = __import__("xml.etree.ElementTree", fromlist=["ElementTree"]).fromstring(text)
    case_properties = {
        p.get("name"): p.get("value") for p in root.findall("./testsuite/testcase[1]/properties/property")
    }
    assert case_properties["stop_threshold_m"] == "0.029" and case_properties["rate_hz"] == "1000"
    assert case_properties["stop_models"] == "path+independent"


# --- JSON report and its schema ------------------------------------------------------------------


def test_report_schema_is_a_valid_schema_and_the_cli_prints_it(capsys: pytest.CaptureFixture[str]) -> None:
    jsonschema.Draft202012Validator.check_schema(report_schema())
    assert run(["schema", "--report"]) == 0
    assert json.loads(capsys.readouterr().out) == report_schema()


def test_every_shipped_programmes_json_validates(shipped: list[TrajectoryResult], results: list) -> None:  # type: ignore[type-arg]
    validator = jsonschema.Draft202012Validator(report_schema())
    report = json.loads(render_json([*shipped, *results]))
    errors = [f"{e.json_path}: {e.message}" for e in validator.iter_errors(report)]
    assert errors == []
    assert report["summary"] == {
        "trajectories": len(shipped) + 3,
        "safe": sum(r.status == "safe" for r in shipped) + 1,
        "unsafe": sum(r.status == "unsafe" for r in shipped) + 1,
        "error": 1,
        "findings": sum(len(r.findings) for r in shipped) + 1,
        "exit_code": 2,
    }
    assert any(t.get("proposal_file") for t in report["trajectories"])  # proposals are covered too


def test_error_entries_have_the_same_keys_as_the_others(results: list[TrajectoryResult]) -> None:
    safe, unsafe, error = json.loads(render_json(results))["trajectories"]
    assert list(error) == list(safe) == list(unsafe)
    assert (error["error"], error["line"], error["segments"]) == (results[2].error, 8, [])
    assert (safe["error"], safe["line"]) == (None, None)


def test_simulated_json_validates() -> None:
    from hexa_check.report.json_report import report_json
    from hexa_check.simulation import simulate_file

    result = simulate_file(str(ROOT / "trajectories" / "singular_crossing.yaml"), ValidationOptions())
    errors = list(jsonschema.Draft202012Validator(report_schema()).iter_errors(report_json([result])))
    assert errors == []


def test_broken_report_fails_the_schema(results: list[TrajectoryResult]) -> None:
    """The schema can fail: a report without summary, or a segment with an unknown cause."""
    validator = jsonschema.Draft202012Validator(report_schema())
    report = json.loads(render_json(results))
    del report["summary"]
    assert not validator.is_valid(report)
    report = json.loads(render_json(results))
    report["trajectories"][1]["segments"][0]["cause"] = "wobble"
    assert not validator.is_valid(report)


# --- Markdown, step summary, colour, quiet -------------------------------------------------------


def test_step_summary_is_appended(tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch) -> None:  # type: ignore[no-untyped-def]
    summary = tmp_path / "summary.md"
    summary.write_text("earlier step\n")
    monkeypatch.setenv("GITHUB_STEP_SUMMARY", str(summary))
    monkeypatch.chdir(ROOT)
    assert run(["validate", *INPUTS[:2], "--format", "github"]) == 1
    text = summary.read_text("utf-8")
    assert text.startswith("earlier step\n## hexa-check\n")
    assert "| ❌ unsafe | `tests/data/golden_index.yaml` | 0.77 | 770 | 23.15 | no | 1 |" in text
    assert "| `tests/data/golden_index.yaml:8` tilt in | index | 0.273 | 0.484 | 23.15 |" in text
    assert capsys.readouterr().out.startswith("::notice")  # the chosen format on stdout, unchanged


def test_markdown_cells_cannot_break_the_table() -> None:
    from hexa_check.report.markdown import cell

    assert cell("a|b\nc <x>") == "a\\|b c &lt;x&gt;"


def test_force_color_colours_a_pipe(capsys: pytest.CaptureFixture[str], monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.chdir(ROOT)
    monkeypatch.delenv("NO_COLOR", raising=False)
    monkeypatch.delenv("FORCE_COLOR", raising=False)
    run(["validate", INPUTS[0]])
    assert "\x1b[" not in capsys.readouterr().out
    monkeypatch.setenv("FORCE_COLOR", "1")
    run(["validate", INPUTS[0]])
    assert "\x1b[1;32mSAFE" in capsys.readouterr().out
    monkeypatch.setenv("NO_COLOR", "1")  # NO_COLOR wins
    run(["validate", INPUTS[0]])
    assert "\x1b[" not in capsys.readouterr().out


def test_quiet_prints_only_findings_and_the_summary(capsys: pytest.CaptureFixture[str], monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.chdir(ROOT)
    monkeypatch.delenv("GITHUB_STEP_SUMMARY", raising=False)
    assert run(["validate", *INPUTS, "--quiet"]) == 2
    out, err = capsys.readouterr()
    lines = out.splitlines()
    assert len(lines) == 3 and err == ""
    assert lines[0].startswith("tests/data/golden_index.yaml:8 (tilt in): index: 0.273-0.484 s: I falls to 0.0232 m")
    assert lines[1] == "tests/data/golden_error.yaml:8: segments[0].linear: unknown key 'sped'; did you mean 'speed'?"
    assert lines[2] == "3 trajectories: 1 safe, 1 unsafe (1 finding), 1 error"
    assert run(["validate", INPUTS[1], "-q", "--format", "json"]) == 1
    out, err = capsys.readouterr()
    assert json.loads(out)["summary"]["findings"] == 1 and err == ""  # machine formats unchanged, stderr silent


def test_quiet_into_a_file_writes_the_short_report_and_no_line_is_wrapped(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch
) -> None:  # type: ignore[no-untyped-def]
    """``-q -o`` wrote the full report, and a report into a file wrapped its lines at 120 columns,
    cutting the ``file:line`` lines CI greps (an audit's cases)."""
    monkeypatch.chdir(ROOT)
    monkeypatch.delenv("GITHUB_STEP_SUMMARY", raising=False)
    quiet, full = tmp_path / "q.txt", tmp_path / "full.txt"
    assert run(["validate", *INPUTS[:2], "-q", "-o", str(quiet)]) == 1
    assert run(["validate", *INPUTS[:2], "-o", str(full)]) == 1
    capsys.readouterr()
    lines = quiet.read_text().splitlines()
    assert len(lines) == 2 and lines[0].startswith("tests/data/golden_index.yaml:8 (tilt in): index: 0.273-0.484 s")
    assert lines[1] == "2 trajectories: 1 safe, 1 unsafe (1 finding), 0 errors"
    report = full.read_text().splitlines()
    finding = [line for line in report if "golden_index.yaml:8 (tilt in): index (" in line]
    assert len(finding) == 1 and finding[0].rstrip().endswith("(stop 22 ms, 0.0 mm)")


def test_formats_are_offered_by_the_cli_and_the_configuration() -> None:
    from hexa_check.config import FORMATS as CONFIG_FORMATS
    from hexa_check.report.core import FORMATS

    assert {"sarif", "gitlab", "markdown"} <= set(FORMATS) == set(CONFIG_FORMATS)


def test_step_names_show_wherever_a_line_is_shown(results: list[TrajectoryResult]) -> None:
    """The move's `name:` (the schema says "used in reports") next to its line in every format."""
    from hexa_check.report.github import render_github
    from hexa_check.report.markdown import render_markdown
    from hexa_check.report.terminal import render_terminal

    (finding,) = results[1].findings
    assert finding.step_name == "tilt in"  # tests/data/golden_index.yaml line 8: name: tilt in
    assert "golden_index.yaml:8 (tilt in): index" in render_terminal(results, plain=True).replace("\n", " ")
    assert "title=hexa-check index::tilt in: 0.273" in render_github(results)
    assert "golden_index.yaml:8 (tilt in): index" in render_junit(results)
    assert json.loads(render_json(results))["trajectories"][1]["segments"][0]["step_name"] == "tilt in"
    assert "`tests/data/golden_index.yaml:8` tilt in |" in _in_root(render_markdown, results)
    assert "index (tilt in):" in json.loads(_in_root(render_gitlab, results))[0]["description"]


@pytest.mark.parametrize("fmt", ["github", "junit", "markdown", "terminal", "sarif", "gitlab"])
def test_every_format_names_the_stop_models_that_fail(fmt: str, capsys: pytest.CaptureFixture[str]) -> None:
    """The terminal said "[independent stops]" after a braking finding; GitHub, JUnit and
    Markdown did not (an audit's case)."""
    fast = str(ROOT / "trajectories" / "braking_fast_approach.yaml")
    assert run(["validate", fast, "--no-escape", "--format", fmt]) == 1
    assert "[independent stops]" in capsys.readouterr().out


def test_a_policy_warning_is_in_the_quiet_output_and_the_html_page(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Every other format carried it; ``-q`` and the HTML page did not (an audit's case)."""
    fast = str(ROOT / "trajectories" / "braking_fast_approach.yaml")
    assert run(["validate", fast, "--no-escape", "-q", "--stop-threshold", "0.02", "--html", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert f"{fast}: warning: --stop-threshold 0.02 m is below robot builtin:hexa's stop threshold" in out
    page = (tmp_path / "braking_fast_approach.html").read_text()
    assert "<dt>policy warning</dt>" in page and "--stop-threshold 0.02 m is below robot builtin:hexa" in page
