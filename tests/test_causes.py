"""Findings name what actually fails (issue 10, finding 4), and agree with ``inspect`` there.

References: ``inspect --json`` at the pose a message names (reach, limits, joint and cone
angles); the closed-form independent stop (``braking.closed_form``, the time-optimal per-axis
profile) for how far a joint travels in a stop; the stated value and limit of every ``limits``
message (the value must exceed the limit it names).
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from hexa_check.braking.closed_form import independent_stops
from hexa_check.cli.main import run
from hexa_check.validation import ValidationOptions, validate_file

HEAD = "version: 1\nrobot: {robot}\nunits: {{length: mm, angle: deg}}\nstart: {start}\nsegments:\n"


def _write(folder: Path, name: str, start: str, segments: list[str], robot: str = "hexa") -> Path:
    path = folder / f"{name}.yaml"
    path.write_text(HEAD.format(robot=robot, start=start) + "".join(f"  - {s}\n" for s in segments))
    return path


def _validate(path: Path):  # type: ignore[no-untyped-def]
    result = validate_file(str(path), ValidationOptions(escapes=False))
    assert result.status == "unsafe", result.error
    return result


def _inspect(pose: np.ndarray, capsys: pytest.CaptureFixture[str], robot: str = "hexa") -> dict[str, Any]:
    run(["inspect", "--pose", *[repr(float(v)) for v in pose], "--robot", robot, "--json"])
    out = json.loads(capsys.readouterr().out)
    return out[0] if isinstance(out, list) else out


def _at(result, text: str) -> int:  # type: ignore[no-untyped-def]
    """The sample at the time ``t = X s`` that ``text`` names first."""
    match = re.search(r"t = (\d+\.\d+) s", text)
    assert match, text
    return int(np.argmin(np.abs(result.sampled.times - float(match.group(1)))))


def test_a_move_that_leaves_its_cone_before_reach_is_a_joint_limit_finding(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Straight up to z = 900 mm: leg 1's universal joint leaves its 70 deg cone at z = 652 mm, the legs
    stop closing at 700 mm. 0.1.0 called the whole run ``unreachable`` from a reachable pose."""
    path = _write(tmp_path, "deep", "[0, 0, 400, 0, 0, 0]", ["linear: {to: [0, 0, 900, 0, 0, 0], speed: 200}"])
    result = _validate(path)
    (finding,) = result.findings
    assert finding.cause == "joint_limit"
    message = finding.message
    k = _at(result, message)
    pose = _inspect(result.sampled.poses[k], capsys)
    assert (pose["reachable"], pose["within_limits"]) == (True, False)
    before = _inspect(result.sampled.poses[k - 1], capsys)
    assert before["within_limits"]  # the sample named is the first outside
    match = re.search(r"\(leg (\d)\): universal joint (\d+\.\d+) deg from its cone axis \(70 deg cone", message)
    assert match, message
    leg, angle = int(match.group(1)), float(match.group(2))
    assert np.degrees(pose["universal_cone_angle"][leg - 1]) == pytest.approx(angle, abs=0.006)
    assert angle > 70.0
    # the unreachable part comes after, and inspect agrees there too
    after = re.search(r"from t = (\d+\.\d+) s the pose cannot be reached by every leg", message)
    assert after, message
    u = int(np.argmin(np.abs(result.sampled.times - float(after.group(1)))))
    assert u > k
    assert _inspect(result.sampled.poses[u], capsys)["reachable"] is False
    assert _inspect(result.sampled.poses[u - 1], capsys)["reachable"] is True


def test_an_active_joint_past_100_deg_names_the_joint_and_its_angle(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _write(tmp_path, "far", "[0, 0, 450, 0, 0, 0]", ["linear: {to: [300, -290, 600, 0, 0, 0], speed: 50}"])
    result = _validate(path)
    finding = result.findings[0]
    assert finding.cause == "joint_limit"
    match = re.search(
        r"\(leg (\d)\): active joint at (\d+\.\d+) deg \(limit 100 deg, (\d+\.\d+) deg beyond\)", finding.message
    )
    assert match, finding.message
    leg, angle, beyond = int(match.group(1)), float(match.group(2)), float(match.group(3))
    pose = _inspect(result.sampled.poses[_at(result, finding.message)], capsys)
    assert (pose["reachable"], pose["within_limits"]) == (True, False)
    assert np.degrees(pose["joints"][leg - 1]) == pytest.approx(angle, abs=0.006)
    assert angle - 100.0 == pytest.approx(beyond, abs=0.011)


def test_a_braking_finding_caused_by_a_joint_limit_names_the_joint(
    tmp_path: Path, hexa_doc: dict[str, Any], write_robot: Any
) -> None:
    """Brakes weaker than the drives (600 deg/s^2): a fast move that ends 1 deg inside leg 5's range
    stops beyond it. 0.1.0 said "a stop ... reaches I = 0.06 m", an index that is fine."""
    hexa_doc["actuators"]["braking"] = {"velocity": 180, "acceleration": 600, "jerk": 20000}
    # the per-axis stop only: brakes below the motion acceleration leave no path stop at the move's
    # start (the path model refuses it: fail closed), a finding of its own
    hexa_doc["controller"]["stops"] = ["independent"]
    robot = write_robot(tmp_path, hexa_doc, "soft_brakes.yaml")
    path = _write(
        tmp_path,
        "soft",
        "[0, 0, 450, 0, 0, 0]",
        ["linear: {to: [190.4, -182.9, 529.8, 0, 0, 0], speed: 300}", "dwell: 0.2"],
        robot=robot.name,
    )
    result = _validate(path)
    (finding,) = result.findings
    assert finding.cause == "braking"
    assert "reaches I" not in finding.message
    match = re.search(
        r"a stop from t = (\d+\.\d+) s leaves the joint limits \d+ ms into it: "
        r"leg (\d) active joint at (\d+\.\d+) deg \(limit 100 deg",
        finding.message,
    )
    assert match, finding.message
    k, leg, angle = _at(result, finding.message), int(match.group(2)), float(match.group(3))
    # reference: the closed-form per-axis stop from that sample's actuator state
    samples = result.sampled
    lim = samples.robot.braking_limits
    _, _, _, high = independent_stops(
        samples.joint_velocity[k : k + 1], samples.joint_acceleration[k : k + 1], lim.acceleration, lim.jerk
    )
    furthest = np.degrees(samples.joints[k, leg - 1] + high[0, leg - 1])
    assert furthest > 100.0
    assert angle == pytest.approx(furthest, abs=0.02)  # cycle by cycle vs the exact peak


def test_a_path_stop_that_cannot_be_built_says_so_not_a_joint_limit(
    tmp_path: Path, hexa_doc: dict[str, Any], write_robot: Any
) -> None:
    """Brakes weaker than the drives: from the move's start no path stop keeps the braking limits
    (the path model refuses it, fail closed). It said "a stop ... leaves the joint limits"
    with every joint far inside its range (an audit's case)."""
    from hexa_check.braking.path_stop import path_stops

    hexa_doc["actuators"]["braking"] = {"velocity": 180, "acceleration": 600, "jerk": 20000}
    hexa_doc["controller"]["stops"] = ["path"]
    robot = write_robot(tmp_path, hexa_doc, "soft_brakes.yaml")
    path = _write(
        tmp_path, "soft", "[0, 0, 450, 0, 0, 0]", ["linear: {to: [100, 0, 450, 0, 0, 0], speed: 300}"], robot=robot.name
    )
    result = _validate(path)
    finding = next(f for f in result.findings if f.cause == "braking")
    match = re.search(r"no path stop from t = (\d+\.\d+) s is proven within the braking limits", finding.message)
    assert match and "joint limits" not in finding.message, finding.message
    samples = result.sampled
    k = int(np.argmin(np.abs(samples.times - float(match.group(1)))))
    begins = k + 1  # the stop begins one controller period after the trip (the default reaction time)
    assert np.isnan(path_stops(samples, np.array([begins])).duration[begins])  # the reference: refused there
    margin = np.degrees(samples.limits.take(np.array([begins])).joint_margin[0])
    assert margin.min() > 5.0  # every joint far inside its range


LIMITS_VALUE = re.compile(r"at (\d+) (deg/s(?:\^[23])?)\b.*?\(limit (\d+) (deg/s(?:\^[23])?)")


@pytest.mark.parametrize(
    ("target", "speed", "quantity"),
    [
        ("[194.7, -187.0, 531.6, 0, 0, 0]", 500, "jerk"),  # 0.1.0: "leg 5 at 139 deg/s (limit 180 deg/s)"
        ("[190.4, -182.9, 529.8, 0, 0, 0]", 400, "jerk"),  # 0.1.0: "leg 5 at 107 deg/s (limit 180 deg/s)"
        ("[0, 0, 600, 0, 0, 0]", 2000, "deg/s "),  # velocity-bound
    ],
)
def test_a_limits_message_names_a_quantity_beyond_its_limit(
    tmp_path: Path, target: str, speed: int, quantity: str
) -> None:
    path = _write(tmp_path, "fast", "[0, 0, 450, 0, 0, 0]", [f"linear: {{to: {target}, speed: {speed}}}"])
    limits = [f for f in _validate(path).findings if f.cause == "limits"]
    assert limits
    for finding in limits:
        match = LIMITS_VALUE.search(finding.message)
        assert match, finding.message
        value, unit, limit, limit_unit = match.groups()
        assert unit == limit_unit
        assert float(value) > float(limit), finding.message
        assert quantity in finding.message
        assert "or more acceleration than it has" not in finding.message
