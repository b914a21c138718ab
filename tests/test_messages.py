"""Input messages a new user meets first: repeated keys, tabs, a unit written as text (issue 15)."""

from __future__ import annotations

from pathlib import Path

import pytest

from hexa_check.errors import InputError
from hexa_check.trajectory import load_trajectory

HEAD = "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 450, 0, 0, 0]\nsegments:\n"


@pytest.mark.parametrize(
    ("text", "line", "message"),
    [
        (
            HEAD + "  - linear: {to: [0, 0, 440, 0, 0, 0], qqqq: 50}\n",
            6,
            "segments[0].linear: unknown key 'qqqq'; expected one of to, speed, duration, angular_speed, free, name, "
            "blend",  # each key once (was "to, to, speed, ...")
        ),
        (HEAD + "\t- dwell: 1\n", 6, "tabs are not allowed in YAML indentation, expected spaces"),
        (
            HEAD + "  - linear:\n\t  to: [0, 0, 440, 0, 0, 0]\n",
            7,
            "tabs are not allowed in YAML indentation, expected spaces",
        ),
        (
            HEAD.replace("units: {length: mm, angle: deg}", "units: mm"),
            3,
            "units: expected a mapping of both units, e.g. units: {length: mm, angle: deg}, got the text 'mm'",
        ),
        (
            HEAD.replace("units: {length: mm, angle: deg}", "units: m, rad"),
            3,
            "units: expected a mapping of both units, e.g. units: {length: m, angle: rad}, got the text 'm, rad'",
        ),
    ],
)
def test_message(tmp_path: Path, text: str, line: int, message: str) -> None:
    path = tmp_path / "prog.yaml"
    path.write_text(text)
    with pytest.raises(InputError) as info:
        load_trajectory(path)
    assert str(info.value) == f"{path}:{line}: {message}"


def test_editor_schema_lines_load_and_validate(tmp_path: Path) -> None:
    """The `# yaml-language-server: $schema=...` line and a `$schema` key: the loader accepts both and
    the JSON Schema validates both; every stop model the schema allows, the loader allows too."""
    import jsonschema
    import yaml

    from hexa_check.trajectory import spec
    from hexa_check.trajectory.schema import json_schema

    validator = jsonschema.Draft202012Validator(json_schema())
    for first, model in zip(
        ("# yaml-language-server: $schema=./trajectory.schema.json\n", "$schema: ./trajectory.schema.json\n", ""),
        spec.STOP_MODELS,
        strict=True,
    ):
        text = first + HEAD + "  - dwell: 1\n" + f"stop_model: {model}\n"
        path = tmp_path / f"{model}.yaml"
        path.write_text(text)
        load_trajectory(path)
        assert list(validator.iter_errors(yaml.safe_load(text))) == []
    path.write_text("$schema: [1]\n" + HEAD + "  - dwell: 1\n")
    with pytest.raises(InputError, match=r"\$schema: expected the schema's path or URL as text"):
        load_trajectory(path)
