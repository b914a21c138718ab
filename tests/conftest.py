"""Shared fixtures: the built-in robot, its YAML document, random pose boxes, robot files on disk."""

from __future__ import annotations

import copy
from collections.abc import Callable
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from hexa_check.robot.loader import load_robot
from hexa_check.robot.model import Robot

#: The sampling box of the brief: x, y [m], z [m], roll, pitch, yaw [rad].
POSE_BOX = ((-0.12, 0.12), (-0.12, 0.12), (0.28, 0.58), (-0.45, 0.45), (-0.45, 0.45), (-0.45, 0.45))

PoseSampler = Callable[[int, int], np.ndarray]
RobotWriter = Callable[[Path, dict[str, Any], str], Path]


@pytest.fixture(scope="session")
def hexa() -> Robot:
    """The built-in robot, loaded once per test session."""
    return load_robot("hexa")


@pytest.fixture(scope="session")
def hexa_text() -> str:
    """The text of the built-in robot file (robot/builtin/hexa.yaml)."""
    return resources.files("hexa_check.robot.builtin").joinpath("hexa.yaml").read_text("utf-8")


@pytest.fixture()
def hexa_doc(hexa_text: str) -> dict[str, Any]:
    """A fresh, mutable copy of the built-in robot document."""
    return copy.deepcopy(yaml.safe_load(hexa_text))


@pytest.fixture(scope="session")
def sample_poses() -> PoseSampler:
    """``sample_poses(seed, n)``: n uniform poses (n, 6) in POSE_BOX [m, rad], fixed seed."""

    def sample(seed: int, n: int) -> np.ndarray:
        rng = np.random.default_rng(seed)
        lo = np.array([b[0] for b in POSE_BOX])
        hi = np.array([b[1] for b in POSE_BOX])
        return lo + (hi - lo) * rng.random((n, 6))

    return sample


@pytest.fixture(scope="session")
def write_robot() -> RobotWriter:
    """``write_robot(folder, doc, name)``: dump a robot document as YAML, return the path."""

    def write(folder: Path, doc: dict[str, Any], name: str = "robot.yaml") -> Path:
        path = Path(folder) / name
        path.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
        return path

    return write
