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


def test_ci_examples_install_from_a_checked_out_copy_and_upload_every_format() -> None:
    """No placeholder URL in what a job runs: hexa-check is installed from a path (a submodule)."""
    github, gitlab = (yaml.safe_load(block) for block in _blocks("yaml")[1:])
    steps = github["jobs"]["hexa-check"]["steps"]
    runs = [line for step in steps if "run" in step for line in step["run"].splitlines()]
    script = gitlab["hexa-check"]["script"]
    installs = [line for line in [*runs, *script] if line.startswith("pip install")]
    assert installs == ["pip install ./tools/hexa-check", "pip install ./tools/hexa-check"]
    assert all("<" not in line for line in [*runs, *script])
    assert steps[0]["with"]["submodules"] is True
    assert gitlab["hexa-check"]["variables"]["GIT_SUBMODULE_STRATEGY"] == "recursive"
    assert any("--format sarif -o reports/validate.sarif" in line for line in runs)
    upload = next(step for step in steps if step.get("uses", "").startswith("github/codeql-action/upload-sarif"))
    assert upload["with"]["sarif_file"] == "reports/validate.sarif"
    assert gitlab["hexa-check"]["artifacts"]["reports"]["codequality"] == "gl-code-quality.json"
    assert any("--format gitlab -o gl-code-quality.json" in line for line in script)
    options = {opt for param in validate.params for opt in getattr(param, "opts", [])}
    for line in [*runs, *script]:
        if line.startswith("hexa-check validate"):
            used = {w for w in shlex.split(line.split("||")[0]) if w.startswith("-")}
            assert used <= options, used - options


def test_package_metadata_uses_an_spdx_licence() -> None:
    """``license = "MIT"`` (PEP 639): setuptools' ``project.license`` table form is deprecated."""
    try:
        import tomllib
    except ImportError:  # Python 3.10
        import tomli as tomllib  # type: ignore[no-redef]

    project = tomllib.loads((ROOT / "pyproject.toml").read_text("utf-8"))
    assert project["project"]["license"] == "MIT"
    assert project["build-system"]["requires"] == ["setuptools>=77"]
