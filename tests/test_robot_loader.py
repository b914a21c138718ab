"""Robot files: the built-in hexa against docs/domain.md's numbers, and a table of bad files.

Every bad file must end in one :class:`InputError` naming the right line, and on the command
line in exit code 2 with one stderr line (``FILE:LINE: message``), no traceback.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import yaml

from hexa_check.cli.main import run
from hexa_check.errors import InputError
from hexa_check.index.literal import literal_index
from hexa_check.index.measure import index_detail, index_with_status
from hexa_check.kinematics import kernels
from hexa_check.kinematics.inverse import solve_legs
from hexa_check.robot.loader import load_robot
from hexa_check.robot.model import Robot

# --- the built-in robot -----------------------------------------------------------------------

BASE_PAIR_RADIUS = 0.2  # [m], docs/domain.md (SchapplM/robotics-toolbox 6-RUS Hexa example)
BASE_PAIR_SPACING = 0.1
PLATFORM_PAIR_RADIUS = 0.1  # [m], hexa.yaml
PLATFORM_PAIR_SPACING = 0.1
PLATFORM_ROTATION_DEG = 60.0
ARM = 0.3
ROD = 0.4
GEOMETRY_ATOL = 1e-12  # [m]


@pytest.fixture(scope="module")
def robot(hexa: Robot) -> Robot:
    return hexa


def _pairs(points: np.ndarray, spacing: float) -> list[tuple[int, int]]:
    """Indices of the point pairs whose distance is ``spacing`` (to GEOMETRY_ATOL)."""
    n = len(points)
    return [
        (i, j)
        for i in range(n)
        for j in range(i + 1, n)
        if abs(np.linalg.norm(points[i] - points[j]) - spacing) <= GEOMETRY_ATOL
    ]


def _angles_deg(centres: np.ndarray) -> list[float]:
    return sorted(round(math.degrees(math.atan2(c[1], c[0])) % 360.0, 9) for c in centres)


def test_builtin_base_pairs(robot: Robot) -> None:
    g = robot.geometry
    A, u = g.base_joints, g.drive_axes
    np.testing.assert_array_equal(A[:, 2], 0.0)
    for i, j in ((0, 1), (2, 3), (4, 5)):
        assert np.linalg.norm(A[i] - A[j]) == pytest.approx(BASE_PAIR_SPACING, abs=GEOMETRY_ATOL)
        assert np.linalg.norm(0.5 * (A[i] + A[j])) == pytest.approx(BASE_PAIR_RADIUS, abs=GEOMETRY_ATOL)
        np.testing.assert_allclose(u[i], u[j], atol=GEOMETRY_ATOL)
        # one collinear drive axis per pair: the joints lie on it
        assert np.linalg.norm(np.cross(A[j] - A[i], u[i])) <= GEOMETRY_ATOL
    centres = 0.5 * (A[0::2] + A[1::2])
    assert _angles_deg(centres) == [30.0, 150.0, 270.0]
    assert len(_pairs(A, BASE_PAIR_SPACING)) == 3


def test_builtin_arms_and_rods(robot: Robot) -> None:
    g = robot.geometry
    np.testing.assert_allclose(g.arm_lengths, ARM, rtol=0, atol=1e-15)
    np.testing.assert_allclose(g.rod_lengths, ROD, rtol=0, atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(g.drive_axes, axis=1), 1.0, atol=1e-15)
    np.testing.assert_allclose(np.sum(g.drive_axes * g.arm_zero, axis=1), 0.0, atol=1e-15)
    assert g.elbow_branch == -1.0


def test_builtin_platform_pairs_rotated_60_deg(robot: Robot) -> None:
    c = robot.geometry.platform_joints
    pairs = _pairs(c, PLATFORM_PAIR_SPACING)
    assert len(pairs) == 3
    assert sorted(k for pair in pairs for k in pair) == list(range(6))
    centres = np.array([0.5 * (c[i] + c[j]) for i, j in pairs])
    np.testing.assert_allclose(np.linalg.norm(centres, axis=1), PLATFORM_PAIR_RADIUS, atol=GEOMETRY_ATOL)
    base = _angles_deg(0.5 * (robot.geometry.base_joints[0::2] + robot.geometry.base_joints[1::2]))
    assert _angles_deg(centres) == sorted((a + PLATFORM_ROTATION_DEG) % 360.0 for a in base)
    # Pierrot's layout: the two legs of one drive pair go to two different platform pairs
    pair_of = {k: n for n, pair in enumerate(pairs) for k in pair}
    for i, j in ((0, 1), (2, 3), (4, 5)):
        assert pair_of[i] != pair_of[j]


def test_builtin_home_index_about_6_cm(robot: Robot) -> None:
    np.testing.assert_array_equal(robot.home_pose, [0.0, 0.0, 0.4, 0.0, 0.0, 0.0])
    index, status = index_with_status(robot, robot.home_pose)
    assert status[0] == kernels.STATUS_OK
    assert 0.055 <= index[0] <= 0.065


def test_builtin_index_grows_with_z_at_home(robot: Robot) -> None:
    d = index_detail(robot, robot.home_pose)
    assert d.gradient[0, 2] > 0.1  # [m/m]
    # reference: central difference of the literal form (lambda_1 = lambda_2 at home, see test_index)
    h = 1e-6
    step = np.array([0, 0, h, 0, 0, 0])
    above = literal_index(robot, robot.home_pose + step)
    below = literal_index(robot, robot.home_pose - step)
    assert (above - below) / (2 * h) == pytest.approx(d.gradient[0, 2], rel=1e-6)
    column = np.zeros((33, 6))
    column[:, 2] = np.linspace(0.28, 0.6, 33)
    assert np.all(np.diff(index_with_status(robot, column)[0]) > 0.0)


def test_builtin_has_a_reachable_region_below_the_stop_threshold(robot: Robot, sample_poses) -> None:
    pitched = np.array([0.0, 0.0, 0.4, 0.0, math.radians(30), 0.0])
    legs = solve_legs(robot, pitched)
    index, status = index_with_status(robot, pitched)
    assert status[0] == kernels.STATUS_OK and legs.within_limits[0]
    assert index[0] < robot.stop_threshold_m
    # and it is a sizeable part of the box (docs/domain.md): over a tenth of the poses inside limits
    poses = sample_poses(11, 4000)
    inside = solve_legs(robot, poses).within_limits
    below = index_with_status(robot, poses)[0] < robot.stop_threshold_m
    assert np.count_nonzero(below & inside) / np.count_nonzero(inside) > 0.1


def test_builtin_thresholds_and_rate(robot: Robot) -> None:
    assert robot.stop_threshold_m == 0.029
    assert robot.release_threshold_m == 0.031
    assert robot.rate_hz == 1000.0
    np.testing.assert_allclose(np.degrees(robot.joint_limits), [[-30.0, 100.0]] * 6, atol=1e-12)


def test_unknown_builtin_name() -> None:
    with pytest.raises(InputError, match=r"unknown robot 'hexx'"):
        load_robot("hexx")


# --- bad robot files ----------------------------------------------------------------------------

Case = Callable[[str, str], tuple["str | bytes", int, str]]


def _line_of(text: str, needle: str, occurrence: int = 1) -> int:
    """1-based line of the ``occurrence``-th line containing ``needle``."""
    hits = [n for n, line in enumerate(text.splitlines(), start=1) if needle in line]
    assert len(hits) >= occurrence, f"{needle!r} not in the file"
    return hits[occurrence - 1]


def _edit(text: str, needle: str, new: str | None, occurrence: int = 1) -> tuple[str, int]:
    """Replace (or with None delete) the ``occurrence``-th line containing ``needle``; keep its indent."""
    lines = text.splitlines()
    line = _line_of(text, needle, occurrence)
    old = lines[line - 1]
    indent = old[: len(old) - len(old.lstrip())]
    if new is None:
        del lines[line - 1]
    else:
        lines[line - 1] = indent + new
    return "\n".join(lines) + "\n", line


def _first_key_line(text: str) -> int:
    return next(n for n, line in enumerate(text.splitlines(), start=1) if line and not line.startswith("#"))


def _alias_bomb(levels: int = 9, width: int = 9) -> str:
    rows = ["a0: &a0 [" + ", ".join(['"lol"'] * width) + "]"]
    for k in range(1, levels):
        rows.append(f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * width) + "]")
    return "\n".join(rows) + "\n"


def _c_malformed(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "name: hexa", "name: hexa: again")
    return text, line, "malformed YAML: mapping values are not allowed"


def _c_unclosed(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "home: [", "home: [0, 0, 0.4, 0, 0, 0")
    return text, line + 1, "malformed YAML: did not find expected ','"  # noticed on the next line


def _c_unknown_key(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "elbow_branch:", "elbow_brnch: -1")
    return text, line, "robot: unknown key 'elbow_brnch'; did you mean 'elbow_branch'?"


def _c_unknown_nested_key(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "base_radius:", "base_radus: 0.2")
    return text, line, "paired_layout: unknown key 'base_radus'; did you mean 'base_radius'?"


def _c_missing_key(h: str, legs: str) -> tuple[str, int, str]:
    text, _ = _edit(h, "name: hexa", None)
    return text, _first_key_line(text), "robot: missing key 'name'"


def _c_missing_nested_key(h: str, legs: str) -> tuple[str, int, str]:
    text, _ = _edit(h, "rod_length:", None)
    return text, _line_of(text, "paired_layout:"), "geometry: missing key 'rod_length'"


def _c_nan_length(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "arm_length:", "arm_length: .nan")
    return text, line, "geometry.arm_length: expected a finite number"


def _c_negative_rod(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "rod_length:", "rod_length: -0.4")
    return text, line, "geometry.rod_length: expected a number > 0, got -0.4"


def _c_text_length(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "arm_length:", "arm_length: 0.3m")
    return text, line, "geometry.arm_length: expected a number, got the text '0.3m'"


def _c_zero_drive_axis(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(legs, "drive_axis:", "drive_axis: [0, 0, 0]", occurrence=3)
    return text, line, "legs[2].drive_axis: expected a non-zero direction"


def _c_arm_zero_not_perpendicular(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(legs, "arm_zero:", "arm_zero: [0.5, -1.0, 0.0]", occurrence=2)
    return text, line, "legs[1].arm_zero: expected a direction perpendicular to drive_axis"


def _c_five_legs(h: str, legs: str) -> tuple[str, int, str]:
    lines = legs.splitlines()
    last = _line_of(legs, "- base_joint:", 6)
    text = "\n".join(lines[: last - 1] + lines[last + 5 :]) + "\n"
    return text, _line_of(text, "legs:"), "geometry.legs: expected a list of 6 legs"


def _c_release_not_above_stop(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "release_threshold:", "release_threshold: 0.029")
    return text, line, "supervision.release_threshold: expected more than stop_threshold"


def _c_bad_units(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "units:", "units: {length: inch, angle: deg}")
    return text, line, "unknown length unit 'inch', expected one of m, mm, cm"


def _c_unreachable_home(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "home:", "home: [0, 0, 0.9, 0, 0, 0]")
    return text, line, "home: the home pose is not reachable"


def _c_home_outside_joint_limits(h: str, legs: str) -> tuple[str, int, str]:
    text, _ = _edit(h, "active_joint:", "active_joint: [-30, 30]")
    return text, _line_of(text, "home:"), "are outside limits.active_joint"


def _c_reversed_joint_limits(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "active_joint:", "active_joint: [100, -30]")
    return text, line, "limits.active_joint: expected min < max"


def _c_short_home(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "home:", "home: [0, 0, 0.4, 0, 0]")
    return text, line, "home: expected a list of 6 numbers, got 5 items"


def _c_version(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "version:", "version: 2")
    return text, line, "version: expected 1, got 2"


def _c_elbow_branch(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "elbow_branch:", "elbow_branch: 0")
    return text, line, "elbow_branch: expected 1 or -1"


def _c_zero_cone(h: str, legs: str) -> tuple[str, int, str]:
    text, line = _edit(h, "spherical_cone:", "spherical_cone: 0")
    return text, line, "limits.spherical_cone: expected a cone half-angle in (0, 180] deg"


def _c_binary(h: str, legs: str) -> tuple[bytes, int, str]:
    return b"\x7fELF\x02\x01\x01\x00\x00\x00garbage\xff\xfe", 1, "binary data, expected a text robot file"


def _c_not_utf8(h: str, legs: str) -> tuple[bytes, int, str]:
    text, line = _edit(h, "description:", "description: caf\udce9")
    return text.encode("utf-8", "surrogateescape"), line, "not UTF-8 text"


def _c_empty(h: str, legs: str) -> tuple[str, int, str]:
    return "", 1, "empty file, expected a YAML mapping"


def _c_only_comments(h: str, legs: str) -> tuple[str, int, str]:
    return "# a robot file\n# with nothing in it\n", 1, "empty document, expected a YAML mapping"


def _c_list_document(h: str, legs: str) -> tuple[str, int, str]:
    return "- version: 1\n- name: hexa\n", 1, "robot file: expected a mapping, got a list"


def _c_duplicate_key(h: str, legs: str) -> tuple[str, int, str]:
    first = _line_of(h, "name: hexa")
    text, line = _edit(h, "description:", "name: other")
    return text, line, f"duplicate key 'name' (first on line {first})"


def _c_alias_bomb(h: str, legs: str) -> tuple[str, int, str]:
    # 9 levels of 9: 9^9 = 387 million scalars once the aliases are expanded
    return _alias_bomb(), -1, "more than 5000000 YAML nodes once aliases are expanded"


BAD_FILES: dict[str, Case] = {
    "malformed-yaml": _c_malformed,
    "unclosed-bracket": _c_unclosed,
    "unknown-key": _c_unknown_key,
    "unknown-nested-key": _c_unknown_nested_key,
    "missing-key": _c_missing_key,
    "missing-nested-key": _c_missing_nested_key,
    "nan-length": _c_nan_length,
    "negative-rod": _c_negative_rod,
    "length-as-text": _c_text_length,
    "zero-drive-axis": _c_zero_drive_axis,
    "arm-zero-not-perpendicular": _c_arm_zero_not_perpendicular,
    "five-legs": _c_five_legs,
    "release-not-above-stop": _c_release_not_above_stop,
    "bad-units": _c_bad_units,
    "unreachable-home": _c_unreachable_home,
    "home-outside-joint-limits": _c_home_outside_joint_limits,
    "reversed-joint-limits": _c_reversed_joint_limits,
    "short-home": _c_short_home,
    "version": _c_version,
    "elbow-branch": _c_elbow_branch,
    "zero-cone": _c_zero_cone,
    "binary-garbage": _c_binary,
    "not-utf8": _c_not_utf8,
    "empty-file": _c_empty,
    "only-comments": _c_only_comments,
    "list-document": _c_list_document,
    "duplicate-key": _c_duplicate_key,
    "alias-bomb": _c_alias_bomb,
}
BOMB_LINES = range(1, 10)  # the bomb is 9 lines; the node count overflows inside it


@pytest.fixture(scope="module")
def legs_text(robot: Robot, hexa_text: str) -> str:
    """hexa.yaml with the geometry written out as six explicit legs (same robot)."""
    doc = yaml.safe_load(hexa_text)
    g = robot.geometry
    doc["geometry"] = {
        "legs": [
            {
                "base_joint": g.base_joints[i].tolist(),
                "drive_axis": g.drive_axes[i].tolist(),
                "arm_zero": g.arm_zero[i].tolist(),
                "arm_length": float(g.arm_lengths[i]),
                "rod_length": float(g.rod_lengths[i]),
                "platform_joint": g.platform_joints[i].tolist(),
            }
            for i in range(6)
        ]
    }
    return yaml.safe_dump(doc, sort_keys=False, default_flow_style=None)


def test_legs_text_is_a_good_robot(legs_text: str, robot: Robot, tmp_path: Path) -> None:
    path = tmp_path / "legs.yaml"
    path.write_text(legs_text, encoding="utf-8")
    other = load_robot(path)
    for name in ("base_joints", "drive_axes", "arm_zero", "platform_joints"):
        np.testing.assert_allclose(getattr(other.geometry, name), getattr(robot.geometry, name), rtol=0, atol=1e-15)
    poses = np.array([robot.home_pose, [0.03, -0.02, 0.42, 0.15, -0.2, 0.3]])
    index_other, index_robot = index_with_status(other, poses)[0], index_with_status(robot, poses)[0]
    np.testing.assert_allclose(index_other, index_robot, rtol=0, atol=1e-12)


def _write_case(tmp_path: Path, case: Case, hexa_text: str, legs_text: str) -> tuple[Path, int, str]:
    content, line, fragment = case(hexa_text, legs_text)
    path = tmp_path / "bad_robot.yaml"
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")
    return path, line, fragment


def _assert_line(name: str, got: int | None, expected: int) -> None:
    if name == "alias-bomb":
        assert got in BOMB_LINES
    else:
        assert got == expected


@pytest.mark.parametrize("name", list(BAD_FILES))
def test_bad_robot_file_raises_input_error(name: str, tmp_path: Path, hexa_text: str, legs_text: str) -> None:
    path, line, fragment = _write_case(tmp_path, BAD_FILES[name], hexa_text, legs_text)
    with pytest.raises(InputError) as info:
        load_robot(path)
    error = info.value
    assert error.file == str(path)
    _assert_line(name, error.line, line)
    assert fragment in error.message
    assert str(error) == f"{path}:{error.line}: {error.message}"


@pytest.mark.parametrize("name", list(BAD_FILES))
def test_bad_robot_file_on_the_command_line(name: str, tmp_path: Path, hexa_text: str, legs_text: str, capsys) -> None:
    path, line, fragment = _write_case(tmp_path, BAD_FILES[name], hexa_text, legs_text)
    code = run(["robot", "show", "--robot", str(path)])
    captured = capsys.readouterr()
    assert code == 2
    assert "Traceback" not in captured.err and "Traceback" not in captured.out
    lines = captured.err.splitlines()
    assert len(lines) == 1, captured.err
    prefix = f"{path}:"
    assert lines[0].startswith(prefix), lines[0]
    where, _, message = lines[0][len(prefix) :].partition(": ")
    _assert_line(name, int(where), line)
    assert fragment in message


def test_alias_bomb_is_rejected_quickly(tmp_path: Path) -> None:
    """A 500-byte file must not cost seconds and hundreds of MB before it is refused.

    A robot file has a few hundred YAML nodes; expanding 5 million aliased nodes first takes
    about 5 s and 400 MB here.
    """
    path = tmp_path / "bomb.yaml"
    path.write_text(_alias_bomb(), encoding="utf-8")
    start = time.perf_counter()
    with pytest.raises(InputError, match="YAML nodes"):
        load_robot(path)
    elapsed = time.perf_counter() - start
    assert elapsed < 1.0, f"the alias bomb took {elapsed:.1f} s to reject"


def test_robot_show_prints_a_files_name_without_terminal_controls(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A name with an escape sequence, a direction override and rich markup (an audit's case: they
    reached the terminal raw), and a 5000-character description."""
    text = (Path(__file__).parents[1] / "hexa_check" / "robot" / "builtin" / "hexa.yaml").read_text()
    text = text.replace("\nname: hexa\n", '\nname: "bad\\e[31mRED\\u202e[bold]x"\n', 1)
    text = text.replace("\ndescription: ", f"\ndescription: {'d' * 5000} ", 1)
    robot = tmp_path / "odd.yaml"
    robot.write_text(text)
    assert run(["robot", "show", "--robot", str(robot)]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert "\x1b" not in first and "\u202e" not in first
    assert first.startswith("bad\\x1b[31mRED\\u202e[bold]x  ")
    assert len(first) < 400 and "characters, cut" in first


@pytest.mark.parametrize("name", ["hexa", "hexapod", "linear_hexa"])
def test_robot_show_states_what_validate_checks_with(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    """Stop models, reaction time, tool and braking velocity are in the table as in --json (an audit
    found them only there), and each line once (the reach line was printed twice)."""
    assert run(["robot", "show", "--robot", name, "--json"]) == 0
    import json

    doc = json.loads(capsys.readouterr().out)
    assert run(["robot", "show", "--robot", name]) == 0
    out = capsys.readouterr().out
    stops = "+".join(doc["stop_models"])
    assert f"stops {stops}, reaction {doc['reaction_time_s'] * 1e3:g} ms" in out
    assert "tool (TCP in the platform frame): none" in out
    assert sum(line.startswith("reach through home") for line in out.splitlines()) == 1
    braking = next(line for line in out.splitlines() if line.startswith("braking limits:"))
    assert len(braking.split(",")) == 3  # velocity, acceleration, jerk
