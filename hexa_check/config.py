"""Project configuration: ``hexa-check.toml`` or ``[tool.hexa-check]`` in ``pyproject.toml``.

Searched from the current directory upwards, up to the repository's root (``.git``): in each
folder ``hexa-check.toml`` first, then a ``pyproject.toml`` that has a ``[tool.hexa-check]``
table (one without it is passed over, as ruff does); the first found wins, none found is an
empty :class:`Config`; a config file that is there but cannot be read is an error. Keys (all optional)::

    robot = "robots/cell3.yaml"     # built-in name or robot file (relative: to the config file)
    rate = 2000                     # sampling rate [Hz], 1 .. 100000; a whole multiple of the robot's controller rate
    stop_model = "phase"            # independent | phase | path, checked in addition to the robot's stop models
    locks = ["z"]                   # escape locks, out of x y z roll pitch yaw (at most five)
    format = "junit"                # terminal | json | junit | github
    exhaustive = false              # follow every stop cycle by cycle
    stop_threshold = 0.030          # [m], may raise the robot's (below it: an error, see policy.py)
    release_threshold = 0.032       # [m], may raise the robot's; more than stop_threshold

Command-line options override the file: :func:`config_defaults_for_validate` gives the values
as click's ``default_map`` for ``hexa-check validate``. Every error is an
:class:`~hexa_check.errors.InputError` at the ``file:line`` of the key.
"""

from __future__ import annotations

import difflib
import math
import re
import sys
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

from hexa_check.errors import InputError
from hexa_check.vocabulary import FORMATS as FORMATS  # the one list
from hexa_check.vocabulary import STOP_MODELS as STOP_MODELS  # the one list

if TYPE_CHECKING:
    from hexa_check.robot.model import Robot

CONFIG_FILE = "hexa-check.toml"
PYPROJECT = "pyproject.toml"
TABLE = ("tool", "hexa-check")  #: the table in pyproject.toml

KEYS = ("robot", "rate", "stop_model", "locks", "format", "exhaustive", "stop_threshold", "release_threshold")
AXES = ("x", "y", "z", "roll", "pitch", "yaw")
BUILTIN_ROBOTS = ("hexa", "hexapod", "linear_hexa")  #: as robot.loader.BUILTIN_ROBOTS (tested; not imported here)
RATE_MIN_HZ, RATE_MAX_HZ = 1.0, 100_000.0
MAX_THRESHOLD_M = 1.0  #: an index threshold of a metre or more is a unit slip (millimetres written as metres)


@dataclass(frozen=True)
class Config:
    """A validated project configuration; None: not set (the command's or the robot's own default)."""

    file: str | None = None  #: the file it came from; None when no configuration was found
    robot: str | None = None  #: built-in name, or a robot file path resolved from the config's folder
    rate_hz: float | None = None  #: controller rate [Hz]
    stop_model: str | None = None  #: "independent", "phase" or "path"
    locks: tuple[str, ...] | None = None  #: escape locks
    format: str | None = None  #: report format
    exhaustive: bool | None = None  #: follow every stop cycle by cycle
    stop_threshold_m: float | None = None  #: [m]
    release_threshold_m: float | None = None  #: [m]
    lines: Mapping[str, int] = field(default_factory=lambda: MappingProxyType({}), repr=False, compare=False)

    def where(self, key: str) -> tuple[str | None, int | None]:
        """(file, line) of ``key`` in the configuration file, for error messages."""
        return self.file, self.lines.get(key)

    def __reduce__(self) -> tuple[Any, ...]:
        """Picklable (``--jobs`` sends the options to worker processes): the lines as a dict."""
        values = {f: getattr(self, f) for f in self.__dataclass_fields__ if f != "lines"}
        return (_rebuild, (values, dict(self.lines)))


def _rebuild(values: dict[str, Any], lines: dict[str, int]) -> Config:
    return Config(**values, lines=MappingProxyType(lines))


# --- finding and reading ----------------------------------------------------------------------


def find_config(start: str | Path | None = None) -> Path | None:
    """The configuration file that applies in ``start`` (default: the current directory): the
    search goes up to the repository's root (the first folder holding ``.git``) and no further,
    so a file above a checkout does not change the checks inside it. A ``hexa-check.toml`` (or a
    ``pyproject.toml``) that is there but is no readable file (a dangling link, a folder, a FIFO,
    no permission) is an error: passing over it would check the folder without the settings it
    asks for."""
    folder = Path(start or Path.cwd()).absolute()
    if folder.is_file():
        folder = folder.parent
    for candidate in (folder, *folder.parents):
        own = candidate / CONFIG_FILE
        if own.is_file():
            return own
        if own.exists() or own.is_symlink():
            raise InputError(
                "is not a readable file (a dangling link, a folder or a special file), expected a TOML file", own
            )
        pyproject = candidate / PYPROJECT
        if pyproject.is_file() and _has_table(pyproject):
            return pyproject
        if (candidate / ".git").exists():  # the repository's root: the search ends here
            return None
    return None


def load_config(start: str | Path | None = None) -> Config:
    """The configuration that applies in ``start`` (an empty :class:`Config` when there is none)."""
    path = find_config(start)
    return read_config(path) if path is not None else Config()


def read_config(path: str | Path) -> Config:
    """Read and validate one ``hexa-check.toml`` or ``pyproject.toml``."""
    path = Path(path)
    text = _read(path)
    document = _parse_toml(text, path)
    table: tuple[str, ...] = () if path.name != PYPROJECT else TABLE
    values: Any = document
    for name in table:
        values = values.get(name, {}) if isinstance(values, dict) else {}
    if not isinstance(values, dict):
        raise InputError(
            f"[{'.'.join(table)}]: expected a table of settings", path, _key_line(text, table[:-1], table[-1])
        )
    return parse_config(values, text, path, table)


def parse_config(values: Mapping[str, Any], text: str, path: str | Path, table: tuple[str, ...] = ()) -> Config:
    """Validate the settings ``values`` read from ``text`` (``table``: where they sit in the file)."""
    path = Path(path)
    lines = {key: _key_line(text, table, key) or _table_line(text, table) or 1 for key in values}

    def fail(key: str, message: str) -> InputError:
        return InputError(f"{key}: {message}", path, lines.get(key))

    for key in values:
        if key not in KEYS:
            hint = difflib.get_close_matches(key, KEYS, n=1)
            suggestion = f"did you mean {hint[0]!r}?" if hint else f"expected one of {', '.join(KEYS)}"
            raise fail(key, f"unknown setting; {suggestion}")
    settings: dict[str, Any] = {}
    if "robot" in values:
        settings["robot"] = _robot(values["robot"], path, fail)
    if "rate" in values:
        settings["rate_hz"] = _number(values["rate"], "rate", fail, RATE_MIN_HZ, RATE_MAX_HZ, "Hz")
    if "stop_model" in values:
        settings["stop_model"] = _choice(values["stop_model"], "stop_model", STOP_MODELS, fail)
    if "format" in values:
        settings["format"] = _choice(values["format"], "format", FORMATS, fail)
    if "exhaustive" in values:
        if not isinstance(values["exhaustive"], bool):
            raise fail("exhaustive", f"expected true or false, got {values['exhaustive']!r}")
        settings["exhaustive"] = values["exhaustive"]
    if "locks" in values:
        settings["locks"] = _locks(values["locks"], path, lines.get("locks"))
    for key in ("stop_threshold", "release_threshold"):
        if key in values:
            settings[f"{key}_m"] = _threshold(values[key], key, fail)
    stop, release = settings.get("stop_threshold_m"), settings.get("release_threshold_m")
    if stop is not None and release is not None and not release > stop:
        raise fail(
            "release_threshold", f"expected more than stop_threshold ({stop:g} m), got {release:g} m (hysteresis)"
        )
    return Config(file=str(path), lines=MappingProxyType(lines), **settings)


# --- using it ---------------------------------------------------------------------------------


def config_defaults_for_validate(config: Config) -> dict[str, Any]:
    """The settings as click's ``default_map`` of ``hexa-check validate`` (parameter names).

    Only keys that are set appear, so the command's own defaults stay for the rest and every
    option given on the command line wins. Thresholds are not options: :mod:`hexa_check.policy` reads
    them (and the rate and stop model, located) from the :class:`Config` itself.
    """
    mapping = {
        "fmt": config.format,
        "robot_ref": config.robot,
        "rate_hz": config.rate_hz,
        "stop_model": config.stop_model,
        "exhaustive": config.exhaustive,
        "locks": list(config.locks) if config.locks is not None else None,
    }
    return {key: value for key, value in mapping.items() if value is not None}


def apply_thresholds(robot: Robot, config: Config) -> Robot:
    """``robot`` with the configuration's stop and release thresholds [m] (hysteresis checked)."""
    stop = config.stop_threshold_m if config.stop_threshold_m is not None else robot.stop_threshold_m
    release = config.release_threshold_m if config.release_threshold_m is not None else robot.release_threshold_m
    if (stop, release) == (robot.stop_threshold_m, robot.release_threshold_m):
        return robot
    if not release > stop:
        key = "stop_threshold" if config.stop_threshold_m is not None else "release_threshold"
        file, line = config.where(key)
        raise InputError(
            f"{key}: release threshold {release:g} m must be more than the stop threshold {stop:g} m "
            f"(robot {robot.name!r} has {robot.stop_threshold_m:g} / {robot.release_threshold_m:g} m)",
            file,
            line,
        )
    return replace(robot, stop_threshold_m=stop, release_threshold_m=release)


# --- values -----------------------------------------------------------------------------------


def _robot(value: Any, path: Path, fail: Any) -> str:
    if not isinstance(value, str) or not value.strip():
        raise fail(
            "robot", f"expected a built-in robot name ({', '.join(BUILTIN_ROBOTS)}) or a robot file path, got {value!r}"
        )
    if value in BUILTIN_ROBOTS:
        return value
    if not value.endswith((".yaml", ".yml")):
        raise fail(
            "robot", f"unknown robot {value!r}; expected a built-in name ({', '.join(BUILTIN_ROBOTS)}) or a .yaml file"
        )
    robot = Path(value).expanduser()
    if not robot.is_absolute():
        robot = path.parent / robot
    if not robot.is_file():
        raise fail("robot", f"no such robot file {value!r} (looked for {robot})")
    return str(robot)


def _number(value: Any, key: str, fail: Any, low: float, high: float, unit: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise fail(key, f"expected a number [{unit}], got {value!r}")
    number = float(value)
    if not math.isfinite(number):
        raise fail(key, f"expected a finite number [{unit}], got {value!r}")
    if not low <= number <= high:
        raise fail(key, f"expected {low:g} to {high:g} {unit}, got {number:g}")
    return number


def _threshold(value: Any, key: str, fail: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(float(value)):
        raise fail(key, f"expected a finite number of metres, e.g. 0.029, got {value!r}")
    number = float(value)
    if number <= 0.0:
        raise fail(key, f"expected a positive number of metres, got {number:g}")
    if number >= MAX_THRESHOLD_M:
        raise fail(key, f"{number:g} m looks like millimetres; expected metres, e.g. 0.029")
    return number


def _choice(value: Any, key: str, choices: tuple[str, ...], fail: Any) -> str:
    if not isinstance(value, str) or value not in choices:
        raise fail(key, f"expected one of {', '.join(choices)}, got {value!r}")
    return value


def _locks(value: Any, path: Path, line: int | None) -> tuple[str, ...]:
    from hexa_check.locks import parse_locks

    return parse_locks(value, str(path), line, key="locks")


# --- TOML text: reading, parsing, where a key stands -----------------------------------------


def _read(path: Path) -> str:
    from hexa_check.input_files import read_bounded

    limit = 1 << 20  # a configuration is a few lines
    raw = read_bounded(path, "configuration file", limit, "configuration is {size} MiB, expected at most 1 MiB")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError("not UTF-8 text, expected a TOML file", path, raw[: exc.start].count(b"\n") + 1) from None


def _toml() -> Any:
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover - Python 3.10
        import tomli as tomllib
    return tomllib


_AT_LINE = re.compile(r"\s*\(at line (\d+), column \d+\)\s*$|\s*\(at end of document\)\s*$")


def _parse_toml(text: str, path: Path) -> dict[str, Any]:
    tomllib = _toml()
    try:
        document: dict[str, Any] = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        message = str(exc)
        match = _AT_LINE.search(message)
        line = int(match.group(1)) if match and match.group(1) else text.count("\n") + 1
        problem = _AT_LINE.sub("", message) or "malformed TOML"
        raise InputError(f"malformed TOML: {problem}; expected a TOML file", path, line) from None
    return document


def _has_table(pyproject: Path) -> bool:
    """Whether ``pyproject`` declares ``[tool.hexa-check]`` (a cheap text check, no parsing); one
    that cannot be read is an error (it may hold the settings)."""
    try:
        text = pyproject.read_text("utf-8", errors="replace")
    except OSError as exc:
        raise InputError(f"cannot read it ({exc.strerror}), expected a readable pyproject.toml", pyproject) from None
    return _table_line(text, TABLE) is not None or _key_line(text, (), "tool.hexa-check") is not None


_HEADER = re.compile(r"^\s*\[\s*([^\[\]]+?)\s*\]\s*(?:#.*)?$")
_KEY = re.compile(r"^\s*((?:[A-Za-z0-9_-]+|\"[^\"]*\"|'[^']*')(?:\s*\.\s*(?:[A-Za-z0-9_-]+|\"[^\"]*\"|'[^']*'))*)\s*=")


def _dotted(text: str) -> tuple[str, ...]:
    parts = re.findall(r"\"[^\"]*\"|'[^']*'|[A-Za-z0-9_-]+", text)
    return tuple(p[1:-1] if p[:1] in "\"'" else p for p in parts)


def _table_line(text: str, table: tuple[str, ...]) -> int | None:
    """The line of the ``[table]`` header (None for the top level or when absent)."""
    if not table:
        return None
    for number, line in enumerate(text.splitlines(), start=1):
        match = _HEADER.match(line)
        if match and not line.lstrip().startswith("[[") and _dotted(match.group(1)) == table:
            return number
    return None


def _key_line(text: str, table: tuple[str, ...], key: str) -> int | None:
    """The 1-based line where ``key`` of ``table`` is set (``key = ...``, a dotted key, or ``[table.key]``)."""
    wanted = (*table, *_dotted(key))
    current: tuple[str, ...] = ()
    for number, line in enumerate(text.splitlines(), start=1):
        header = _HEADER.match(line)
        if header:
            current = _dotted(header.group(1))
            if current[: len(wanted)] == wanted:
                return number
            continue
        match = _KEY.match(line)
        if match and (current + _dotted(match.group(1)))[: len(wanted)] == wanted:
            return number
    return None
