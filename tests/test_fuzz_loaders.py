"""A bounded fuzz of the loaders in ``make test``; ``make fuzz`` runs longer (fuzz/fuzz_loaders.py).

Property: any trajectory file, robot file or joint log either loads or raises HexaCheckError,
never another exception. Example counts keep this file near 20 s.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from hexa_check.errors import HexaCheckError

FUZZ = Path(__file__).resolve().parents[1] / "fuzz" / "fuzz_loaders.py"
EXAMPLES = {"trajectory": 400, "robot": 200, "joint_log": 1500}  #: about 20 s in all on one free core


def _engine():  # type: ignore[no-untyped-def]
    spec = importlib.util.spec_from_file_location("fuzz_loaders", FUZZ)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


ENGINE = _engine()


@pytest.mark.parametrize("name", list(EXAMPLES))
def test_loader_fuzz(name: str, tmp_path: Path) -> None:
    ENGINE._COUNT["examples"] = 0
    ENGINE.property_test(name, EXAMPLES[name], tmp_path)()
    assert ENGINE._COUNT["examples"] >= EXAMPLES[name] // 2  # hypothesis ran (it may stop early on duplicates)


@pytest.mark.parametrize(
    ("name", "text"),
    [
        ("trajectory", ENGINE.TRAJECTORY_EXAMPLE),
        ("joint_log", ENGINE.JOINT_LOG_EXAMPLE),
        ("robot", ENGINE._robot_example()),
    ],
)
def test_seed_inputs_load(name: str, text: str, tmp_path: Path) -> None:
    """The inputs the fuzz starts from are valid: edits of them explore near-valid files."""
    loader, _, filename = ENGINE.TARGETS[name]
    path = tmp_path / filename
    path.write_text(text, encoding="utf-8")
    assert loader(path) is not None


def test_check_one_lets_other_exceptions_through(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The property can fail: a loader bug (here a planted ZeroDivisionError) escapes check_one."""

    def broken(path: Path) -> object:
        raise ZeroDivisionError("planted")

    _, strategy, filename = ENGINE.TARGETS["joint_log"]
    monkeypatch.setitem(ENGINE.TARGETS, "joint_log", (broken, strategy, filename))
    with pytest.raises(ZeroDivisionError):
        ENGINE.check_one("joint_log", "t,q1\n", tmp_path)

    def input_error(path: Path) -> object:
        raise HexaCheckError("file:1: bad")

    monkeypatch.setitem(ENGINE.TARGETS, "joint_log", (input_error, strategy, filename))
    ENGINE.check_one("joint_log", "t,q1\n", tmp_path)  # HexaCheckError is the allowed outcome
