"""`simulate --log-dir` logs feed `replay` directly (one joint-log format written and read)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from hexa_check.cli.main import run
from hexa_check.errors import InputError
from hexa_check.joint_log import read_joint_log

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("name", ["pick_place_safe", "fig3_escape"])
def test_a_simulation_log_replays(name: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    run(["simulate", str(ROOT / "trajectories" / f"{name}.yaml"), "--log-dir", str(tmp_path), "--format", "json"])
    capsys.readouterr()
    csv = tmp_path / f"{name}.sim.csv"
    log = read_joint_log(csv)
    npz = np.load(tmp_path / f"{name}.sim.npz")
    np.testing.assert_allclose(log.times, npz["t"], atol=1e-6)  # CSV times have 6 decimals
    np.testing.assert_allclose(log.joints, npz["joints"], rtol=1e-8, atol=1e-12)  # 9 significant digits
    code = run(["replay", str(csv), "--format", "json"])
    report = json.loads(capsys.readouterr().out)["trajectories"][0]
    assert code in (0, 1) and report["status"] in ("safe", "unsafe")
    # the replayed index is the one the supervisor logged cycle by cycle (direct kinematics of the same joints)
    assert report["index_min"] == pytest.approx(float(np.nanmin(npz["index"])), abs=1e-6)


def test_a_simulation_log_is_in_radians(tmp_path: Path) -> None:
    path = tmp_path / "run.sim.csv"
    header = "t_s,state,index_m,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad," + ",".join(f"q{i}_rad" for i in range(1, 7))
    row = "0.000000,run,0.05,0,0,0.4,0,0,0," + ",".join(["0.5"] * 6)
    path.write_text(f"{header}\n{row}\n0.001000,run,0.05,0,0,0.4,0,0,0,{','.join(['0.5'] * 6)}\n")
    assert read_joint_log(path).joints.shape == (2, 6)
    with pytest.raises(InputError, match="in rad"):
        read_joint_log(path, "deg")
    path.write_text(f"{header}\n{row},7\n")
    with pytest.raises(InputError, match="expected 15 values as in the header, got 16"):
        read_joint_log(path)


def test_a_hexapods_simulation_log_names_its_lengths_in_metres(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The hexapod's leg lengths were written under q1_rad .. q6_rad (an audit's case)."""
    run(["simulate", str(ROOT / "trajectories" / "hexapod_safe.yaml"), "--log-dir", str(tmp_path), "--format", "json"])
    capsys.readouterr()
    csv = tmp_path / "hexapod_safe.sim.csv"
    header = csv.read_text().splitlines()[0].split(",")
    assert header[9:15] == [f"q{i}_m" for i in range(1, 7)]
    npz = np.load(tmp_path / "hexapod_safe.sim.npz")
    log = read_joint_log(csv, prismatic=True)
    np.testing.assert_allclose(log.joints, npz["joints"], rtol=1e-8, atol=1e-12)  # lengths [m], as logged
    code = run(["replay", str(csv), "--robot", "hexapod", "--format", "json"])
    report = json.loads(capsys.readouterr().out)["trajectories"][0]
    assert code == 0 and report["index_min"] == pytest.approx(float(np.nanmin(npz["index"])), abs=1e-6)
    assert run(["replay", str(csv)]) == 2  # the built-in hexa's actuators are revolute
    assert "joint columns in m, expected revolute (angles, rad)" in capsys.readouterr().err
