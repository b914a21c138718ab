"""The Python API (hexa_check.api, re-exported by hexa_check) against the command line and the
underlying functions."""

from __future__ import annotations

import json
import runpy
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import hexa_check
from hexa_check.cli.main import run

ROOT = Path(__file__).resolve().parents[1]
INDEX = ROOT / "tests" / "data" / "golden_index.yaml"


def test_public_names() -> None:
    assert sorted(hexa_check.__all__) == sorted(
        ["__version__", "as_arrays", "as_dict", "escape_from", "load_robot", "load_trajectory", "sample",
         "simulate", "singularity_index", "validate"]
    )  # fmt: skip
    for name in hexa_check.__all__:
        assert getattr(hexa_check, name) is not None, name


def test_import_stays_light() -> None:
    code = "import sys, hexa_check; print(sorted(m for m in ('numpy', 'numba', 'pinocchio') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True).stdout
    assert out.strip() == "[]"


def test_validate_agrees_with_the_cli(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["validate", str(INDEX), "--format", "json", "--no-escape"]) == 1
    cli = json.loads(capsys.readouterr().out)["trajectories"][0]
    for given in (str(INDEX), INDEX, hexa_check.load_trajectory(INDEX)):
        result = hexa_check.validate(given, escapes=False)
        data = hexa_check.as_dict(result)
        assert result.status == "unsafe" and [f.cause for f in result.findings] == ["index"]
        assert data["index_min"] == cli["index_min"] and data["certified_margin_m"] == cli["certified_margin_m"]
        assert [(s["cause"], s["line"], s["start_s"], s["end_s"]) for s in data["segments"]] == [
            (s["cause"], s["line"], s["start_s"], s["end_s"]) for s in cli["segments"]
        ]
    robot = hexa_check.load_robot("hexa")  # a Robot object, not a name
    assert hexa_check.validate(INDEX, robot, escapes=False).index_min == cli["index_min"]


def test_bad_input_is_an_error_result_not_an_exception(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("version: 1\nsegments: 3\n")
    result = hexa_check.validate(bad)
    assert result.status == "error" and result.error is not None and result.error.startswith(f"{bad}:")
    from hexa_check.errors import InputError

    with pytest.raises(InputError):
        hexa_check.load_trajectory(bad)


def test_sample_and_arrays() -> None:
    samples = hexa_check.sample(INDEX)
    arrays = hexa_check.as_arrays(samples)
    n = arrays["times_s"].size
    assert {k: v.shape for k, v in arrays.items()} == {
        "times_s": (n,), "poses": (n, 6), "joints_rad": (n, 6), "index_m": (n,)
    }  # fmt: skip
    np.testing.assert_allclose(arrays["index_m"], hexa_check.singularity_index(samples.robot, arrays["poses"]))
    assert float(np.nanmin(arrays["index_m"])) == hexa_check.validate(INDEX, escapes=False).index_min
    assert np.allclose(np.diff(arrays["times_s"])[:-1], 1e-3)  # the built-in robot's 1 kHz (and the end)


def test_escape_from_reaches_the_release_threshold_with_locked_axes_still() -> None:
    pose = [0, 0, 0.41, np.radians(20), np.radians(20), 0]
    way_out = hexa_check.escape_from("hexa", pose, locks=("x", "y"))
    robot = hexa_check.load_robot("hexa")
    assert way_out.ok and way_out.final_index >= robot.release_threshold_m
    assert float(hexa_check.singularity_index(robot, way_out.final_pose)[0]) == pytest.approx(way_out.final_index)
    assert np.abs(np.asarray(way_out.poses)[:, :2] - pose[:2]).max() < 1e-12  # x and y locked


def test_simulate_trips_like_the_cli(capsys: pytest.CaptureFixture[str]) -> None:
    path = ROOT / "trajectories" / "fig3_escape.yaml"
    result = hexa_check.simulate(path)
    assert run(["simulate", str(path), "--format", "json"]) == 1
    cli = json.loads(capsys.readouterr().out)["trajectories"][0]
    assert [(e.state, e.t_s) for e in result.events] == [(e["state"], e["t_s"]) for e in cli["events"]]
    assert [e.state for e in result.events][:2] == ["run", "stop"]


def test_the_example_script_runs(capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    runpy.run_path(str(ROOT / "docs" / "api_example.py"), run_name="__main__")
    out = capsys.readouterr().out
    assert out.startswith("unsafe lowest I 29.88 mm at 0.423 s\n  line 12: braking ")
    assert "supervisor: run 0.000 s -> stop" in out
