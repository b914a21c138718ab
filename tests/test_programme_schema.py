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


@pytest.mark.parametrize(
    ("segment", "where", "schema_says", "loader_says"),
    [
        ("  - linaer: {to: [0, 0, 400, 0, 0, 0], speed: 5}\n", [0], "'linaer' was unexpected", "did you mean"),
        ("  - linear: {to: [0, 0, 400, 0, 0, 0], sped: 5}\n", [0, "linear"], "'sped' was unexpected", "did you mean"),
        ("  - ptp: {to: [0, 10, 440, 0, 0, 5], duration: 1, speed: 0.5}\n", [0, "ptp"], "does not allow 0.5", "speed"),
    ],
)
def test_the_schema_names_the_wrong_key_where_the_loader_does(
    validator: Any, segment: str, where: list[Any], schema_says: str, loader_says: str, tmp_path: Path
) -> None:
    """An editor reports the schema's best error: it names the misspelt or extra key at its own segment,
    not "not valid under any of the given schemas" (a oneOf over the segment kinds, or over the timing
    keys, made it that vague); the loader's message names it too, with "did you mean"."""
    import jsonschema

    path = tmp_path / "p.yaml"
    path.write_text(HEAD + segment)
    error = jsonschema.exceptions.best_match(validator.iter_errors(yaml.safe_load(path.read_text())))
    assert error is not None and list(error.absolute_path) == ["segments", *where]
    assert schema_says in error.message and "any of the given schemas" not in error.message
    with pytest.raises(InputError) as raised:
        load_trajectory(path)
    assert loader_says in str(raised.value)


def test_the_schema_says_joint_targets_are_lengths_on_prismatic_robots() -> None:
    to = json_schema()["$defs"]["joint"]["properties"]["to"]["description"]
    assert "6-UPS" in to and "6-PUS" in to and "length unit" in to
