"""Project configuration: where it is found, what it holds, errors at file:line, click wiring."""

from __future__ import annotations

from pathlib import Path

import click
import pytest

from hexa_check.config import (
    KEYS,
    Config,
    apply_thresholds,
    config_defaults_for_validate,
    find_config,
    load_config,
    read_config,
)
from hexa_check.errors import InputError
from hexa_check.robot.model import Robot

FULL = """\
# project settings
robot = "robots/cell.yaml"
rate = 2000
stop_model = "phase"
locks = ["z", "yaw"]
format = "junit"
exhaustive = true
stop_threshold = 0.030
release_threshold = 0.033
"""

PYPROJECT = """\
[project]
name = "cell-programmes"

[tool.ruff]
line-length = 100

[tool.hexa-check]
rate = 500
format = "github"

[tool.other]
rate = 1
"""


def _write(folder: Path, name: str, text: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


@pytest.fixture()
def project(tmp_path: Path) -> Path:
    """A project folder with a robot file next to its hexa-check.toml."""
    _write(tmp_path / "robots", "cell.yaml", "version: 1\n")
    _write(tmp_path, "hexa-check.toml", FULL)
    return tmp_path


# --- finding ------------------------------------------------------------------------------------


def test_full_file_in_si(project: Path) -> None:
    config = read_config(project / "hexa-check.toml")
    assert config == Config(
        file=str(project / "hexa-check.toml"),
        robot=str(project / "robots" / "cell.yaml"),
        rate_hz=2000.0,
        stop_model="phase",
        locks=("z", "yaw"),
        format="junit",
        exhaustive=True,
        stop_threshold_m=0.030,
        release_threshold_m=0.033,
    )
    assert dict(config.lines) == {key: line for line, key in enumerate(
        ["robot", "rate", "stop_model", "locks", "format", "exhaustive", "stop_threshold", "release_threshold"], start=2
    )}  # fmt: skip
    assert isinstance(config.rate_hz, float)


def test_found_from_a_subfolder(project: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    deep = project / "programmes" / "cell3"
    deep.mkdir(parents=True)
    monkeypatch.chdir(deep)
    assert find_config() == project / "hexa-check.toml"
    assert load_config().rate_hz == 2000.0
    assert find_config(deep / "some_file.yaml") == project / "hexa-check.toml"  # a file: its folder


def test_pyproject_table(tmp_path: Path) -> None:
    path = _write(tmp_path, "pyproject.toml", PYPROJECT)
    config = load_config(tmp_path)
    assert (config.file, config.rate_hz, config.format) == (str(path), 500.0, "github")
    assert config.lines == {"rate": 8, "format": 9}
    assert config.robot is None and config.locks is None


def test_pyproject_without_the_table_is_passed_over(tmp_path: Path) -> None:
    _write(tmp_path, "hexa-check.toml", 'format = "json"\n')
    inner = tmp_path / "sub"
    _write(inner, "pyproject.toml", '[project]\nname = "x"\n[tool.ruff]\nline-length = 90\n')
    assert find_config(inner) == tmp_path / "hexa-check.toml"
    assert load_config(inner).format == "json"


def test_own_file_wins_over_pyproject_in_one_folder(tmp_path: Path) -> None:
    _write(tmp_path, "pyproject.toml", PYPROJECT)
    _write(tmp_path, "hexa-check.toml", 'format = "json"\n')
    assert find_config(tmp_path) == tmp_path / "hexa-check.toml"


def test_dotted_keys_in_pyproject(tmp_path: Path) -> None:
    path = _write(tmp_path, "pyproject.toml", "[tool]\nhexa-check.rate = 250\nhexa-check.exhaustive = false\n")
    config = read_config(path)
    assert (config.rate_hz, config.exhaustive) == (250.0, False)
    assert config.lines == {"rate": 2, "exhaustive": 3}


def test_no_configuration(tmp_path: Path) -> None:
    empty = tmp_path / "nothing" / "here"
    empty.mkdir(parents=True)
    assert find_config(empty) is None  # nothing up to / (tmp_path lies outside the repository)
    assert load_config(empty) == Config()
    assert config_defaults_for_validate(Config()) == {}


def test_builtin_robot_name_stays(tmp_path: Path) -> None:
    assert read_config(_write(tmp_path, "hexa-check.toml", 'robot = "hexa"\n')).robot == "hexa"


# --- errors -------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "line", "fragment"),
    [
        ('rate = 500\nstop_modle = "phase"\n', 2, "stop_modle: unknown setting; did you mean 'stop_model'?"),
        ('lock = ["z"]\n', 1, "did you mean 'locks'?"),
        ('colour = "red"\n', 1, "expected one of robot, rate"),
        ('rate = "fast"\n', 1, "rate: expected a number [Hz], got 'fast'"),
        ("rate = 0\n", 1, "rate: expected 1 to 100000 Hz, got 0"),
        ("rate = 1e9\n", 1, "rate: expected 1 to 100000 Hz, got 1e+09"),
        ("rate = nan\n", 1, "rate: expected a finite number"),
        ("rate = true\n", 1, "rate: expected a number"),
        ("\n\nstop_threshold = inf\n", 3, "stop_threshold: expected a finite number of metres"),
        ("stop_threshold = 29\n", 1, "29 m looks like millimetres"),
        ("stop_threshold = -0.01\n", 1, "expected a positive number of metres"),
        (
            "stop_threshold = 0.03\nrelease_threshold = 0.03\n",
            2,
            "release_threshold: expected more than stop_threshold",
        ),
        (
            'format = "xml"\n',
            1,
            "format: expected one of terminal, json, junit, github, sarif, gitlab, markdown, got 'xml'",
        ),
        ('stop_model = "fastest"\n', 1, "stop_model: expected one of independent, phase, path"),
        ('exhaustive = "yes"\n', 1, "exhaustive: expected true or false"),
        ('locks = ["x", "y", "z", "roll", "pitch", "yaw"]\n', 1, "all six axes locked"),
        ('locks = ["z", "z"]\n', 1, "axis 'z' listed twice"),
        ('locks = ["height"]\n', 1, "unknown axis 'height'"),
        ('locks = ["rol"]\n', 1, "did you mean 'roll'?"),
        ("locks = 3\n", 1, "locks: expected a list of axes"),
        ('robot = "hexa2"\n', 1, "robot: unknown robot 'hexa2'"),
        ('robot = "missing.yaml"\n', 1, "robot: no such robot file 'missing.yaml'"),
        ("robot = 3\n", 1, "robot: expected a built-in robot name"),
        ("rate = 500\nrate = 600\n", 2, "malformed TOML"),
        ("rate = \n", 1, "malformed TOML"),
        ("[tool\n", 1, "malformed TOML"),
        ('# ok\n\nformat = "json"\n[validate]\nrate = 3\n', 4, "validate: unknown setting"),
    ],
)
def test_bad_setting_names_its_line(tmp_path: Path, text: str, line: int, fragment: str) -> None:
    path = _write(tmp_path, "hexa-check.toml", text)
    with pytest.raises(InputError) as info:
        read_config(path)
    error = info.value
    assert (error.file, error.line) == (str(path), line), str(error)
    assert fragment in error.message, str(error)
    assert str(error).count("\n") == 0


def test_bad_setting_in_pyproject_names_its_line(tmp_path: Path) -> None:
    path = _write(tmp_path, "pyproject.toml", PYPROJECT.replace('format = "github"', 'formats = "github"'))
    with pytest.raises(InputError, match=r"did you mean 'format'\?") as info:
        load_config(tmp_path)
    assert (info.value.file, info.value.line) == (str(path), 9)


def test_tool_table_that_is_not_a_table(tmp_path: Path) -> None:
    path = _write(tmp_path, "pyproject.toml", "[tool]\nhexa-check = 3\n")
    with pytest.raises(InputError, match="expected a table of settings") as info:
        read_config(path)
    assert info.value.line == 2


def test_unreadable_configuration(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such configuration file"):
        read_config(tmp_path / "hexa-check.toml")
    (tmp_path / "dir.toml").mkdir()
    with pytest.raises(InputError, match="is a directory"):
        read_config(tmp_path / "dir.toml")
    latin = tmp_path / "latin.toml"
    latin.write_bytes(b"rate = 5\n# caf\xe9\n")
    with pytest.raises(InputError, match="not UTF-8") as info:
        read_config(latin)
    assert info.value.line == 2


# --- using it -----------------------------------------------------------------------------------


def test_defaults_use_validate_parameter_names(project: Path) -> None:
    from hexa_check.cli.validate_cmd import validate

    defaults = config_defaults_for_validate(read_config(project / "hexa-check.toml"))
    assert defaults == {
        "fmt": "junit",
        "robot_ref": str(project / "robots" / "cell.yaml"),
        "rate_hz": 2000.0,
        "stop_model": "phase",
        "exhaustive": True,
        "locks": ["z", "yaw"],
    }
    assert set(defaults) <= {p.name for p in validate.params}
    assert set(KEYS) - {"stop_threshold", "release_threshold"} == {
        "robot", "rate", "stop_model", "locks", "format", "exhaustive",
    }  # fmt: skip


def test_click_default_map_wiring_and_command_line_override(project: Path) -> None:
    """What the lead's two-line wiring does: config as defaults, options given on the line win."""
    from hexa_check.cli.validate_cmd import validate

    defaults = config_defaults_for_validate(read_config(project / "hexa-check.toml"))
    with click.Context(validate, default_map=defaults) as ctx:
        params = validate.make_context("validate", ["a.yaml"], parent=None, default_map=ctx.default_map).params
    assert (params["fmt"], params["rate_hz"], params["stop_model"], params["exhaustive"]) == (
        "junit",
        2000.0,
        "phase",
        True,
    )
    assert params["locks"] == ("z", "yaw")
    assert params["robot_ref"] == str(project / "robots" / "cell.yaml")
    given = [
        "a.yaml",
        "--format",
        "json",
        "--rate",
        "250",
        "--stop-model",
        "independent",
        "--lock",
        "x",
        "--robot",
        "hexa",
    ]
    params = validate.make_context("validate", given, default_map=defaults).params
    assert (params["fmt"], params["rate_hz"], params["stop_model"], params["locks"], params["robot_ref"]) == (
        "json", 250.0, "independent", ("x",), "hexa",
    )  # fmt: skip
    plain = validate.make_context("validate", ["a.yaml"]).params
    assert (plain["fmt"], plain["rate_hz"], plain["exhaustive"]) == ("terminal", None, False)
    screened = validate.make_context("validate", ["a.yaml", "--screened"], default_map=defaults).params
    assert screened["exhaustive"] is False  # the command line turns the configuration's `exhaustive = true` off


def test_group_level_default_map(project: Path) -> None:
    """The wiring in cli/main.py: ``cli.main(..., default_map={"validate": defaults})``."""
    from hexa_check.cli.main import cli

    defaults = {"validate": config_defaults_for_validate(read_config(project / "hexa-check.toml"))}
    ctx = cli.make_context("hexa-check", ["validate", "a.yaml"], default_map=defaults)
    sub = cli.get_command(ctx, "validate")
    assert sub is not None
    params = sub.make_context("validate", ["a.yaml"], parent=ctx).params
    assert (params["fmt"], params["rate_hz"]) == ("junit", 2000.0)


def test_thresholds_override_the_robot(project: Path, hexa: Robot) -> None:
    config = read_config(project / "hexa-check.toml")
    robot = apply_thresholds(hexa, config)
    assert (robot.stop_threshold_m, robot.release_threshold_m) == (0.030, 0.033)
    assert (hexa.stop_threshold_m, hexa.release_threshold_m) == (0.029, 0.031)  # the robot itself is frozen
    assert apply_thresholds(hexa, Config()) is hexa
    only_stop = Config(file="cfg.toml", stop_threshold_m=0.027, lines={"stop_threshold": 4})
    assert apply_thresholds(hexa, only_stop).release_threshold_m == 0.031


def test_threshold_against_the_robot_keeps_hysteresis(hexa: Robot) -> None:
    config = Config(file="hexa-check.toml", stop_threshold_m=0.035, lines={"stop_threshold": 7})
    with pytest.raises(InputError) as info:
        apply_thresholds(hexa, config)
    assert str(info.value).startswith("hexa-check.toml:7: stop_threshold: release threshold 0.031 m must be more")


def test_the_search_ends_at_the_repository_root(tmp_path: Path) -> None:
    """A hexa-check.toml above a checkout changed the verdicts inside it (an audit's case)."""
    _write(tmp_path, "hexa-check.toml", "rate = 3000\n")
    repo = tmp_path / "repo"
    (repo / ".git").mkdir(parents=True)
    inner = repo / "programmes"
    inner.mkdir()
    assert find_config(inner) is None and load_config(inner) == Config()
    own = _write(repo, "hexa-check.toml", "rate = 2000\n")
    assert find_config(inner) == own  # the repository's own is found


@pytest.mark.parametrize("kind", ["dangling link", "folder"])
def test_a_config_that_cannot_be_read_is_an_error(kind: str, tmp_path: Path) -> None:
    """It was passed over, and the search went on upwards (or found nothing): a broken
    hexa-check.toml with stricter settings turned an unsafe programme safe (an audit's case)."""
    _write(tmp_path, "hexa-check.toml", "rate = 3000\n")
    inner = tmp_path / "inner"
    inner.mkdir()
    broken = inner / "hexa-check.toml"
    if kind == "folder":
        broken.mkdir()
    else:
        broken.symlink_to(inner / "nothing.toml")
    with pytest.raises(InputError, match="is not a readable file") as error:
        find_config(inner)
    assert str(error.value).startswith(f"{broken}: ")


def test_help_and_version_work_beside_a_broken_config(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from hexa_check.cli.main import run

    (tmp_path / "hexa-check.toml").symlink_to(tmp_path / "nothing.toml")
    monkeypatch.chdir(tmp_path)
    assert run(["--help"]) == 0 and run(["validate", "--help"]) == 0 and run(["--version"]) == 0
    capsys.readouterr()
    assert run(["validate", "x.yaml"]) == 2
    assert "hexa-check.toml: is not a readable file" in capsys.readouterr().err


def test_the_configuration_knows_every_built_in_robot(tmp_path: Path) -> None:
    """Only ``hexa`` was accepted, where ``--robot`` takes all three (an audit's case)."""
    from hexa_check.config import BUILTIN_ROBOTS
    from hexa_check.robot import loader

    assert BUILTIN_ROBOTS == loader.BUILTIN_ROBOTS
    for name in BUILTIN_ROBOTS:
        _write(tmp_path, "hexa-check.toml", f'robot = "{name}"\n')
        assert load_config(tmp_path).robot == name
