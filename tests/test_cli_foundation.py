"""The command line's foundation: ``inspect`` and ``robot show`` through ``run(argv)``, lazy imports.

Exit codes: 0 safe, 1 findings, 2 usage or input error (one stderr line, no traceback).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hexa_check.cli.main import run
from hexa_check.index.measure import index_detail
from hexa_check.kinematics.inverse import solve_legs
from hexa_check.robot.model import Robot

SAFE_POSE = ["0.01", "-0.02", "0.4", "-0.1", "0.05", "0"]  # SI, I ~ 0.05 m
PITCHED_POSE = ["0", "0", "0.4", "0", str(math.radians(30)), "0"]  # I ~ 0.018 m < 0.029 m
UNREACHABLE_POSE = ["0", "0", "0.9", "0", "0", "0"]
CLOSE = 1e-12
HEAVY = ("numpy", "numba", "pinocchio", "toppra", "scipy", "matplotlib")


def _inspect_json(capsys, *args: str) -> tuple[int, object]:
    code = run(["inspect", *args, "--json"])
    captured = capsys.readouterr()
    assert captured.err == ""
    return code, json.loads(captured.out)


def _one_error_line(capsys) -> str:
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    assert len(lines) == 1, captured.err
    assert "Traceback" not in captured.err + captured.out
    return lines[0]


# --- inspect ------------------------------------------------------------------------------------


def test_inspect_pose_with_negative_numbers(capsys, hexa: Robot) -> None:
    code, out = _inspect_json(capsys, "--pose", *SAFE_POSE)
    assert code == 0
    assert out["pose"] == [float(v) for v in SAFE_POSE]
    expected = index_detail(hexa, [float(v) for v in SAFE_POSE])
    assert out["index"] == pytest.approx(float(expected.index[0]), abs=CLOSE)
    assert out["safe"] is True


def test_inspect_json_fields_and_shapes(capsys, hexa: Robot) -> None:
    _, out = _inspect_json(capsys, "--pose", *SAFE_POSE)
    assert isinstance(out, dict)
    required = {
        "index", "lambda", "least_constrained_twist", "gradient", "joints", "elbows",
        "platform_joints", "reachable", "within_limits",
    }  # fmt: skip
    assert required <= set(out)
    assert isinstance(out["index"], float)
    assert np.shape(out["lambda"]) == (3,)
    assert np.shape(out["least_constrained_twist"]) == (6,)
    assert np.shape(out["gradient"]) == (6,)
    assert np.shape(out["joints"]) == (6,)
    assert np.shape(out["elbows"]) == (6, 3)
    assert np.shape(out["platform_joints"]) == (6, 3)
    assert out["reachable"] is True and out["within_limits"] is True
    legs = solve_legs(hexa, [float(v) for v in SAFE_POSE])
    np.testing.assert_allclose(out["joints"], legs.joints[0], rtol=0, atol=CLOSE)
    np.testing.assert_allclose(out["elbows"], legs.elbows[0], rtol=0, atol=CLOSE)
    assert out["index"] == pytest.approx(math.sqrt(out["lambda"][0]), abs=CLOSE)


def test_inspect_units_mm_deg_equal_si(capsys) -> None:
    mm_deg = ["10", "-20", "420", "5", "-8", "12"]
    si = ["0.01", "-0.02", "0.42", *(repr(math.radians(float(v))) for v in mm_deg[3:])]
    code_mm, out_mm = _inspect_json(capsys, "--pose", *mm_deg, "--units", "mm,deg")
    code_si, out_si = _inspect_json(capsys, "--pose", *si)
    assert code_mm == code_si == 0
    for key in ("pose", "index", "lambda", "least_constrained_twist", "gradient", "joints", "elbows"):
        np.testing.assert_allclose(out_mm[key], out_si[key], rtol=0, atol=CLOSE, err_msg=key)


def test_inspect_units_order_is_free(capsys) -> None:
    _, a = _inspect_json(capsys, "--pose", "10", "-20", "420", "5", "-8", "12", "--units", "mm,deg")
    _, b = _inspect_json(capsys, "--pose", "10", "-20", "420", "5", "-8", "12", "--units", "deg,mm")
    assert a == b


def test_inspect_poses_csv_with_header(capsys, tmp_path: Path) -> None:
    path = tmp_path / "poses.csv"
    path.write_text(
        "x,y,z,roll,pitch,yaw\n"
        "0, 0, 400, 0, 0, 0\n"
        "\n"
        "# a comment line\n"
        "10, -20, 420, 5, -8, 12\n"
        "0, 0, 400, 0, 30, 0  # below the stop threshold\n",
        encoding="utf-8",
    )
    code, out = _inspect_json(capsys, "--poses", str(path), "--units", "mm,deg")
    assert isinstance(out, list) and len(out) == 3
    assert [r["safe"] for r in out] == [True, True, False]
    assert out[0]["pose"] == pytest.approx([0, 0, 0.4, 0, 0, 0], abs=1e-15)
    assert out[2]["index"] < 0.029
    assert code == 1


def test_inspect_unreachable_pose(capsys) -> None:
    code, out = _inspect_json(capsys, "--pose", *UNREACHABLE_POSE)
    assert code == 1
    assert out["reachable"] is False
    assert out["within_limits"] is False
    assert out["index"] is None
    assert out["status"] == "unreachable"
    assert out["joints"] == [None] * 6


def test_inspect_safe_pose_exit_0(capsys) -> None:
    code = run(["inspect", "--pose", "0", "0", "0.4", "0", "0", "0"])
    out = capsys.readouterr().out
    assert code == 0
    assert "I = 0.05915 m" in out
    assert "clear of both thresholds" in out


def test_inspect_pose_below_stop_threshold_exit_1(capsys) -> None:
    code = run(["inspect", "--pose", *PITCHED_POSE])
    out = capsys.readouterr().out
    assert code == 1
    assert "below the stop threshold" in out
    code, report = _inspect_json(capsys, "--pose", *PITCHED_POSE)
    assert code == 1
    assert report["reachable"] is True and report["within_limits"] is True
    assert 0.0 < report["index"] < 0.029


def test_inspect_pose_and_poses_together_is_a_usage_error(capsys, tmp_path: Path) -> None:
    path = tmp_path / "poses.csv"
    path.write_text("0 0 0.4 0 0 0\n", encoding="utf-8")
    code = run(["inspect", "--pose", *SAFE_POSE, "--poses", str(path)])
    assert code == 2
    line = _one_error_line(capsys)
    assert "give exactly one of --pose" in line


def test_inspect_without_pose_is_a_usage_error(capsys) -> None:
    assert run(["inspect"]) == 2
    assert "give exactly one of --pose" in _one_error_line(capsys)


@pytest.mark.parametrize(
    ("content", "line", "fragment"),
    [
        ("x y z roll pitch yaw\n0 0 0.4 0 0 0\n0 0 zero 0 0 0\n", 3, "expected six numbers"),
        ("0 0 0.4 0 0 0\n0 0 0.4 0 0\n", 2, "expected six numbers (x y z roll pitch yaw), got 5"),
        ("0 0 0.4 0 0 0\n\n0 0 nan 0 0 0\n", 3, "expected finite numbers"),
        ("# only a comment\n", 1, "no poses"),
    ],
    ids=["text-field", "five-fields", "nan", "no-poses"],
)
def test_inspect_bad_pose_file(capsys, tmp_path: Path, content: str, line: int, fragment: str) -> None:
    path = tmp_path / "bad.csv"
    path.write_text(content, encoding="utf-8")
    assert run(["inspect", "--poses", str(path)]) == 2
    error = _one_error_line(capsys)
    assert error.startswith(f"{path}:{line}: "), error
    assert fragment in error


def test_inspect_bad_units_option(capsys) -> None:
    assert run(["inspect", "--pose", *SAFE_POSE, "--units", "inch,deg"]) == 2
    assert "--units 'inch,deg'" in _one_error_line(capsys)


# --- robot show ---------------------------------------------------------------------------------


def test_robot_show_json(capsys, hexa: Robot) -> None:
    code = run(["robot", "show", "--robot", "hexa", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    shapes = {
        "base_joints": (6, 3),
        "drive_axes": (6, 3),
        "arm_lengths": (6,),
        "rod_lengths": (6,),
        "platform_joints": (6, 3),
        "joint_limits": (6, 2),
    }
    for key, shape in shapes.items():
        assert np.shape(out[key]) == shape, key
    assert out["stop_threshold"] == 0.029
    assert out["release_threshold"] == 0.031
    assert out["rate_hz"] == 1000.0
    np.testing.assert_allclose(out["arm_lengths"], 0.3)
    np.testing.assert_allclose(out["joint_limits"], hexa.joint_limits, atol=1e-15)
    assert out["units"] == {"length": "m", "angle": "rad", "time": "s"}


def test_robot_show_text(capsys) -> None:
    assert run(["robot", "show"]) == 0
    out = capsys.readouterr().out
    assert "hexa" in out and "I = 0.0592 m" in out


def test_robot_show_unknown_robot(capsys) -> None:
    assert run(["robot", "show", "--robot", "nonexistent"]) == 2
    assert "unknown robot 'nonexistent'" in _one_error_line(capsys)


# --- start-up cost ------------------------------------------------------------------------------


def test_cli_main_imports_no_heavy_modules() -> None:
    code = (
        "import sys; import hexa_check.cli.main; "
        "print(sorted(m for m in ('numpy','numba','pinocchio','toppra','scipy','matplotlib') if m in sys.modules))"
    )  # the brief's one-liner, verbatim
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=False)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


def test_help_imports_no_heavy_modules() -> None:
    code = (
        "import sys\nfrom hexa_check.cli.main import run\ncode = run(['--help'])\n"
        f"print(code, sorted(m for m in {HEAVY!r} if m in sys.modules))"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=False)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip().splitlines()[-1] == "0 []"


def _as_program(args: list[str], env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    """``main()`` run as the program (no argv: the console script's call), with an atexit hook."""
    code = (
        "import atexit, sys\natexit.register(lambda: print('atexit ran', file=sys.stderr))\n"
        f"sys.argv = ['hexa-check', *{args!r}]\nfrom hexa_check.cli.main import main\nmain()"
    )
    full_env = {**os.environ, **(env or {})}
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=False, env=full_env
    )


def test_program_ends_without_teardown_and_keeps_output_and_code() -> None:
    # the command line's own exit skips the interpreter's teardown (0.3 s of numba's modules):
    # the atexit hook does not run, and the output (a pipe) and the exit code are whole
    result = _as_program(["inspect", "--pose", *PITCHED_POSE, "--json"])
    assert result.returncode == 1, result.stderr
    assert json.loads(result.stdout)["index"] < 0.029
    assert "atexit ran" not in result.stderr
    version = _as_program(["--version"])
    assert (version.returncode, version.stdout.strip()) == (0, "hexa-check, version 0.1.0")


def test_program_exits_as_usual_under_debug_and_with_an_argument_list() -> None:
    debug = _as_program(["--version"], env={"HEXA_CHECK_DEBUG": "1"})
    assert (debug.returncode, debug.stderr.strip()) == (0, "atexit ran")
    code = (
        "import atexit, sys\natexit.register(lambda: print('atexit ran', file=sys.stderr))\n"
        "from hexa_check.cli.main import main\nmain(['--version'])"
    )
    listed = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=False)
    assert (listed.returncode, listed.stderr.strip()) == (0, "atexit ran")
