"""The typed results (results.py, vocabulary.py) and the reporters that only read them (issue 12)."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from hexa_check.options import ValidationOptions
from hexa_check.pipeline import validate_file
from hexa_check.report.core import FORMATS, renderer, reporter
from hexa_check.report.html.page import render_page
from hexa_check.report.html.page_data import page_data, with_page_data
from hexa_check.report.terminal import render_terminal
from hexa_check.results import Cause, Finding, SafeTrip, Status, StopModel, TrajectoryResult
from hexa_check.vocabulary import CAUSES, STOP_MODELS

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def unsafe() -> TrajectoryResult:
    """golden_index: one index finding, with its escape."""
    result = validate_file(str(ROOT / "tests" / "data" / "golden_index.yaml"), ValidationOptions())
    assert result.status == "unsafe" and len(result.findings) == 1
    return result


def _finding(**changes: object) -> Finding:
    fields: dict[str, object] = {
        "cause": "index",
        "start_s": 0.1,
        "end_s": 0.2,
        "start_sample": 1,
        "end_sample": 2,
        "start_pose": np.zeros(6),
        "line": 7,
        "step_index": 0,
        "lines": (7,),
        "threshold_m": 0.029,
        "index_min": 0.02,
        "index_min_s": 0.15,
        "stop_index_min": None,
        "stop_index_min_from_s": None,
        "safe_trip": None,
        "message": "m",
    }
    fields.update(changes)
    return Finding(**fields)  # type: ignore[arg-type]


def test_the_words_are_their_strings() -> None:
    assert STOP_MODELS == ("independent", "phase", "path")
    assert CAUSES[:3] == ("unreachable", "joint_limit", "index")
    assert json.dumps([Status.SAFE, Cause.BRAKING, StopModel.PATH]) == '["safe", "braking", "path"]'
    assert f"{Status.UNSAFE}|{Cause.JOINT_LIMIT}" == "unsafe|joint_limit"


def test_a_plain_word_becomes_its_member_and_an_unknown_one_is_refused() -> None:
    assert _finding().cause is Cause.INDEX
    assert TrajectoryResult(file="f", status="error").status is Status.ERROR
    with pytest.raises(ValueError):
        _finding(cause="indx")
    with pytest.raises(ValueError):
        TrajectoryResult(file="f", status="sfe")


def test_the_safe_trip_keeps_the_old_names() -> None:
    pose = np.arange(6.0)
    found = _finding(safe_trip=SafeTrip(0.05, 0.02, 0.003, pose))
    assert (found.latest_safe_trip_s, found.latest_safe_stop_time_s, found.latest_safe_stop_distance_m) == (
        0.05,
        0.02,
        0.003,
    )
    assert found.latest_safe_stop_pose is pose
    none = _finding()
    assert (none.latest_safe_trip_s, none.latest_safe_stop_pose) == (None, None)


def test_every_format_is_a_reporter_returning_its_text(unsafe: TrajectoryResult) -> None:
    for fmt in FORMATS:
        text = reporter(fmt, plain=True).render([unsafe])
        assert text and isinstance(text, str)
        if fmt != "terminal":
            assert text == renderer(fmt)([unsafe])
    assert reporter("terminal", plain=True).render([unsafe]) == render_terminal([unsafe], plain=True)


def test_a_page_from_its_data_alone_is_the_page(unsafe: TrajectoryResult) -> None:
    """What a -j worker sends back (data, no samples) renders the same page as the full result."""
    light = replace(with_page_data(unsafe), sampled=None, braking=None)
    assert light.html_data is not None and len(light.html_data["maps"]) == 2
    assert light.html_data == page_data(unsafe)
    assert render_page(light) == render_page(unsafe)
    assert "maps" not in page_data(replace(unsafe, sampled=None, braking=None))  # (the data did come from it)


def test_an_error_result_has_no_page_data() -> None:
    error = TrajectoryResult(file="f.yaml", status="error", error="f.yaml:1: bad")
    assert with_page_data(error) is error
