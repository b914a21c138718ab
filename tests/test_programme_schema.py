"""The JSON Schema against the loader for the joint, ptp, circular and ros segments and ``tool``:
what the loader accepts the schema accepts, and the loader's structural rejections the schema rejects."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from hexa_check.errors import InputError
from hexa_check.trajectory.loader import load_trajectory
from hexa_check.trajectory.schema import json_schema

ROOT = Path(__file__).parents[1]
HEAD = "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 420, 0, 0, 0]\nsegments:\n"


@pytest.fixture(scope="module")
def validator() -> Any:
    jsonschema = pytest.importorskip("jsonschema")
    return jsonschema.Draft202012Validator(json_schema())


@pytest.mark.parametrize("name", ["joint_move_singular.yaml", "circle_safe.yaml"])
def test_shipped_examples_pass_the_schema(validator: Any, name: str) -> None:
    path = ROOT / "trajectories" / name
    load_trajectory(path)
    assert not list(validator.iter_errors(yaml.safe_load(path.read_text())))


GOOD = [
    "  - joint: {to: [40, 40, 40, 40, 40, 40], speed: 0.5, name: j}\n",
    "  - joint: {to: [40, 40, 40, 40, 40, 40], angular_speed: 30, speed: 0.2}\n",
    "  - ptp: {to: [0, 10, 440, 0, 0, 5], duration: 1}\n",
    "  - circular: {via: [20, 20, 420, 0, 0, 0], to: [40, 0, 420, 0, 0, 10], speed: 50, angular_speed: 10}\n",
]
BAD = [
    "  - joint: {to: [40, 40, 40, 40, 40, 40], speed: 1.5}\n",
    "  - joint: {to: [40, 40, 40, 40, 40], speed: 0.5}\n",
    "  - joint: {to: [40, 40, 40, 40, 40, 40]}\n",
    "  - ptp: {to: [0, 10, 440, 0, 0, 5], duration: 1, speed: 0.5}\n",
    "  - circular: {to: [40, 0, 420, 0, 0, 0], speed: 50}\n",
    "  - circular: {via: [20, 20, 420, 0, 0, 0], to: [40, 0, 420, 0, 0, 0], sped: 50}\n",
    "  - ros: {fil: x.yaml}\n",
]


@pytest.mark.parametrize("segment", GOOD)
def test_schema_accepts_what_the_loader_accepts(validator: Any, segment: str, tmp_path: Path) -> None:
    path = tmp_path / "p.yaml"
    path.write_text(HEAD + segment)
    load_trajectory(path)
    assert not list(validator.iter_errors(yaml.safe_load(path.read_text())))
    with_tool = "tool: [0, 0, 50, 0, 0, 0]\n" + HEAD + segment
    path.write_text(with_tool)
    load_trajectory(path)
    assert not list(validator.iter_errors(yaml.safe_load(with_tool)))


@pytest.mark.parametrize("segment", BAD)
def test_schema_rejects_what_the_loader_rejects(validator: Any, segment: str, tmp_path: Path) -> None:
    path = tmp_path / "p.yaml"
    path.write_text(HEAD + segment)
    with pytest.raises(InputError):
        load_trajectory(path)
    assert list(validator.iter_errors(yaml.safe_load(path.read_text())))
