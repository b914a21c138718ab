"""The CI integration files: the pre-commit hook definition and the examples in docs/ci.md."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import yaml

from hexa_check.cli.validate_cmd import validate
from hexa_check.config import read_config

ROOT = Path(__file__).resolve().parents[1]
HOOKS = ROOT / ".pre-commit-hooks.yaml"
CI_DOC = ROOT / "docs" / "ci.md"


def _blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", CI_DOC.read_text("utf-8"), flags=re.DOTALL)


def test_hook_definition() -> None:
    (hook,) = yaml.safe_load(HOOKS.read_text("utf-8"))
    assert hook["id"] == "hexa-check-validate"
    assert shlex.split(hook["entry"]) == ["hexa-check", "validate"]
    assert hook["language"] == "python" and hook["pass_filenames"] is True
    files, exclude = re.compile(hook["files"]), re.compile(hook["exclude"])

    def selected(path: str) -> bool:
        return bool(files.search(path)) and not exclude.search(path)

    for path in ("trajectories/a.yaml", "programmes/cell3/b.yml", "robots/x/programmes/c.yaml"):
        assert selected(path), path
    for path in ("robots/hexa.yaml", "trajectories/poses.csv", "notes/trajectories.yaml", "programmes/a.proposed.yaml",
                 "programmes/a.proposed-2.yaml", "hexa-check.toml", "programmes/readme.md"):  # fmt: skip
        assert not selected(path), path


def test_ci_examples_parse_and_use_real_options() -> None:
    yaml_blocks = _blocks("yaml")
    assert len(yaml_blocks) == 3  # pre-commit config, GitHub workflow, GitLab job
    documents = [yaml.safe_load(block) for block in yaml_blocks]
    github, gitlab = documents[1], documents[2]
    steps = github["jobs"]["hexa-check"]["steps"]
    commands = [step["run"] for step in steps if "run" in step and "hexa-check validate" in step["run"]]
    assert any("--format github" in c for c in commands)
    assert any(step.get("uses", "").startswith("actions/upload-artifact") for step in steps)
    job = gitlab["hexa-check"]
    assert job["artifacts"]["reports"]["junit"] == "report.xml"
    assert any("--format junit -o report.xml" in line for line in job["script"])
    options = {opt for param in validate.params for opt in getattr(param, "opts", [])}
    for command in [*commands, *job["script"]]:
        if "hexa-check validate" not in command:
            continue
        words = shlex.split(command.split("||")[0])
        used = {w for w in words if w.startswith("-")}
        assert used <= options, used - options


def test_ci_configuration_example_is_valid(tmp_path: Path) -> None:
    (toml,) = _blocks("toml")
    (tmp_path / "robots").mkdir()
    (tmp_path / "robots" / "cell3.yaml").write_text("version: 1\n")
    path = tmp_path / "hexa-check.toml"
    path.write_text(toml)
    config = read_config(path)
    assert (config.rate_hz, config.stop_model, config.locks) == (1000.0, "independent", ("z",))
    assert (config.stop_threshold_m, config.release_threshold_m) == (0.029, 0.031)


def test_exit_codes_stated() -> None:
    text = CI_DOC.read_text("utf-8")
    for phrase in ("exit **0**", "**1**", "**2**"):
        assert phrase in text
