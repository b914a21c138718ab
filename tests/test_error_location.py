"""An input error in a file the trajectory refers to (a samples CSV, a robot file) is located in
that file, in every report format: the line number is that file's (an audit found annotations
at the trajectory, at the other file's line)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hexa_check.cli.main import run

TRAJECTORY = (
    "version: 1\nrobot: {robot}\nunits: {{length: mm, angle: deg}}\nstart: [0, 0, 420, 0, 0, 0]\nsegments:\n{body}"
)
GOOD = TRAJECTORY.format(robot="hexa", body="  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 50}\n")


@pytest.fixture()
def bad_csv(tmp_path: Path) -> tuple[Path, Path]:
    csv = tmp_path / "poses.csv"
    csv.write_text("t,x,y,z,roll,pitch,yaw\n0,0,0,420,0,0,0\n0.1,nan,0,420,0,0,0\n")
    traj = tmp_path / "uses_csv.yaml"
    traj.write_text(TRAJECTORY.format(robot="hexa", body="  - samples: {file: poses.csv}\n"))
    (tmp_path / "good.yaml").write_text(GOOD)
    return traj, csv


def test_github_annotates_the_csv_at_its_own_line(
    bad_csv: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    traj, csv = bad_csv
    assert run(["validate", str(traj), str(tmp_path / "good.yaml"), "--format", "github"]) == 2
    out = capsys.readouterr().out
    (error,) = [line for line in out.splitlines() if line.startswith("::error")]
    assert error.startswith(f"::error file={csv},line=3,title=hexa-check input error::")


def test_json_names_the_file_of_the_errors_line(
    bad_csv: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    traj, csv = bad_csv
    report = tmp_path / "r.json"
    assert run(["validate", str(traj), str(tmp_path / "good.yaml"), "--format", "json", "-o", str(report)]) == 2
    first, second = json.loads(report.read_text())["trajectories"]
    assert (first["file"], first["status"], first["line"], first["line_file"]) == (str(traj), "error", 3, str(csv))
    assert "line_file" not in second


def test_an_error_in_the_robot_file_is_located_there(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    robot = tmp_path / "robot.yaml"
    builtin = Path(__file__).parents[1] / "hexa_check" / "robot" / "builtin" / "hexa.yaml"
    lines = builtin.read_text().splitlines()
    k = next(i for i, line in enumerate(lines) if line.strip().startswith("arm_length:"))
    lines[k] = lines[k].split(":")[0] + ": .nan"
    robot.write_text("\n".join(lines) + "\n")
    traj = tmp_path / "t.yaml"
    traj.write_text(TRAJECTORY.format(robot=robot, body="  - dwell: 0.1\n"))
    (tmp_path / "good.yaml").write_text(GOOD)
    assert run(["validate", str(traj), str(tmp_path / "good.yaml"), "--format", "sarif"]) == 2
    sarif = json.loads(capsys.readouterr().out)
    errors = [r for r in sarif["runs"][0]["results"] if r["level"] == "error"]
    (location,) = errors[0]["locations"]
    assert location["physicalLocation"]["artifactLocation"]["uri"].endswith("robot.yaml")
    assert location["physicalLocation"]["region"]["startLine"] == k + 1
