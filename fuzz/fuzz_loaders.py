"""Fuzz the three loaders: any input either loads or raises HexaCheckError, never anything else.

Targets: trajectory files (``load_trajectory``), robot files (``robot.loader.parse_robot`` on
``load_yaml``; not ``load_robot``, whose cache would answer repeated paths without parsing) and
joint logs (``read_joint_log``). Inputs come from hypothesis: documents built from the formats'
own keys with values of every type (NaN, infinities, huge and tiny numbers, texts, lists,
nesting), and valid files with random text edits (YAML and CSV punctuation, digits, line
breaks, deletions). ``make test`` runs a bounded share (tests/test_fuzz_loaders.py);
``make fuzz`` runs this script::

    python fuzz/fuzz_loaders.py 300          # five minutes, all three loaders
    python fuzz/fuzz_loaders.py 60 --only joint_log

A failing input is printed and written to ``fuzz/crashes/`` (exit 1).
"""

from __future__ import annotations

import argparse
import contextlib
import math
import sys
import tempfile
import time
import traceback
from collections.abc import Callable
from importlib import resources
from pathlib import Path
from typing import Any

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hexa_check.errors import HexaCheckError

TRAJECTORY_EXAMPLE = """\
version: 1
name: fuzz
robot: hexa
units: {length: mm, angle: deg}
rate: 500
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 5, 0], speed: 100, angular_speed: 30, free: {z: 5}, blend: 2}
  - dwell: {duration: 0.2, name: wait}
  - samples: {times: [0, 0.1], poses: [[10, 0, 420, 0, 5, 0], [12, 0, 421, 0, 5, 0]]}
  - linear: {to: [0, 0, 420, 0, 0, 0], duration: 0.5}
stop_model: phase
lock: [z]
margin: 1
"""
JOINT_LOG_EXAMPLE = """\
# units: deg
t[s],q1,q2,q3,q4,q5,q6
0.000,10,20,30,40,50,60
0.001,10.1,20,30,40,50,60
0.002,10.2,20,30,40,50,60
"""
TRAJECTORY_KEYS = ["version", "robot", "units", "start", "segments", "name", "description", "rate", "stop_model",
                   "lock", "margin", "linear", "dwell", "samples", "to", "speed", "duration", "angular_speed",
                   "free", "blend", "times", "poses", "file", "length", "angle", "x", "z", "roll"]  # fmt: skip
ROBOT_KEYS = ["version", "name", "units", "geometry", "paired_layout", "legs", "arm_length", "rod_length",
              "elbow_branch", "home", "limits", "active_joint", "universal_cone", "spherical_cone", "actuators",
              "motion", "braking", "velocity", "acceleration", "jerk", "controller", "rate_hz", "supervision",
              "stop_threshold", "release_threshold", "escape", "lock", "dynamics", "platform", "mass"]  # fmt: skip
PUNCTUATION = [
    *":-[]{},&*!|>'\"#%@?\n\t ",
    "\n  ",
    ": ",
    "- ",
    "<<",
    "...",
    "---",
    ".nan",
    ".inf",
    "~",
    "\ufeff",
    "\x00",
]
CSV_PUNCTUATION = [*",;# \n\t[]", "nan", "inf", "-", "e", "1e999", "\r", "deg", "rad", "ms", "\x00"]

Loader = Callable[[Path], object]
_COUNT = {"examples": 0}


# --- inputs -----------------------------------------------------------------------------------

NUMBERS = st.one_of(
    st.integers(-(10**20), 10**20),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, 1, -1, 2, 6, 1e-320, 1e308, -0.0, math.nan, math.inf]),
)
SCALARS = st.one_of(
    NUMBERS, st.booleans(), st.none(), st.text(max_size=12), st.sampled_from(["hexa", "mm", "deg", "m", "rad"])
)


def _values(keys: list[str]) -> st.SearchStrategy[Any]:
    return st.recursive(
        SCALARS,
        lambda children: st.one_of(
            st.lists(children, max_size=7),
            st.dictionaries(st.one_of(st.sampled_from(keys), st.text(max_size=8)), children, max_size=6),
        ),
        max_leaves=40,
    )


def _mutated(base: Any, keys: list[str]) -> st.SearchStrategy[Any]:
    """``base`` (a YAML document) with some leaves replaced, keys dropped or added."""

    @st.composite
    def build(draw: st.DrawFn) -> Any:
        def walk(node: Any, depth: int) -> Any:
            if draw(st.integers(0, 9)) == 0:
                return draw(_values(keys))
            if isinstance(node, dict):
                out = {k: walk(v, depth + 1) for k, v in node.items() if draw(st.integers(0, 11)) != 0}
                if draw(st.integers(0, 7)) == 0:
                    out[draw(st.sampled_from(keys))] = draw(_values(keys))
                return out
            if isinstance(node, list):
                items = [walk(v, depth + 1) for v in node if draw(st.integers(0, 11)) != 0]
                if draw(st.integers(0, 7)) == 0:
                    items.append(draw(_values(keys)))
                return items
            return node

        return walk(base, 0)

    return build()


@st.composite
def _edited(draw: st.DrawFn, text: str, alphabet: list[str]) -> str:
    """``text`` with up to 8 random insertions, deletions and replacements."""
    for _ in range(draw(st.integers(1, 8))):
        position = draw(st.integers(0, len(text)))
        action = draw(st.sampled_from(["insert", "delete", "replace", "duplicate"]))
        piece = draw(st.one_of(st.sampled_from(alphabet), st.text(max_size=3), st.sampled_from(list("0123456789.e-"))))
        if action == "insert":
            text = text[:position] + piece + text[position:]
        elif action == "delete":
            text = text[:position] + text[position + draw(st.integers(1, 12)) :]
        elif action == "replace":
            text = text[:position] + piece + text[position + len(piece) :]
        else:
            end = min(len(text), position + draw(st.integers(1, 40)))
            text = text[:end] + text[position:end] + text[end:]
    return text


def _dump(document: Any) -> str:
    try:
        return yaml.safe_dump(document, sort_keys=False, allow_unicode=True)
    except (yaml.YAMLError, ValueError, TypeError, RecursionError):
        return "version: 1\n"


def _robot_example() -> str:
    return resources.files("hexa_check.robot.builtin").joinpath("hexa.yaml").read_text("utf-8")


def trajectory_texts() -> st.SearchStrategy[str]:
    """Trajectory file texts: mutated documents, edited valid text, free documents."""
    base = yaml.safe_load(TRAJECTORY_EXAMPLE)
    return st.one_of(
        _mutated(base, TRAJECTORY_KEYS).map(_dump),
        _edited(TRAJECTORY_EXAMPLE, PUNCTUATION),
        _values(TRAJECTORY_KEYS).map(_dump),
    )


def robot_texts() -> st.SearchStrategy[str]:
    """Robot file texts: the built-in robot mutated or edited."""
    text = _robot_example()
    return st.one_of(_mutated(yaml.safe_load(text), ROBOT_KEYS).map(_dump), _edited(text, PUNCTUATION))


def joint_log_texts() -> st.SearchStrategy[str]:
    """Joint log texts: random headers, units and rows, and edited valid logs."""
    cell = st.one_of(NUMBERS.map(str), st.text(alphabet="0123456789.e-+nai", max_size=6))
    header = st.sampled_from(
        ["t,q1,q2,q3,q4,q5,q6", "t[s],q1[deg],q2[deg],q3[deg],q4[deg],q5[deg],q6[deg]", "time q1 q2 q3 q4 q5 q6",
         "t[ms];q1[rad];q2[rad];q3[rad];q4[rad];q5[rad];q6[rad]", "t,q1,q2", "x,y"]
    )  # fmt: skip
    comment = st.sampled_from(["", "# units: deg\n", "# units: rad\n", "# units: grad\n", "# a log\n"])
    rows = st.lists(st.lists(cell, min_size=5, max_size=8).map(",".join), max_size=6)
    built = st.tuples(comment, header, rows).map(lambda p: p[0] + p[1] + "\n" + "\n".join(p[2]) + "\n")
    return st.one_of(built, _edited(JOINT_LOG_EXAMPLE, CSV_PUNCTUATION))


# --- targets ----------------------------------------------------------------------------------


def load_trajectory_file(path: Path) -> object:
    from hexa_check.trajectory import load_trajectory

    return load_trajectory(path)


def load_robot_file(path: Path) -> object:
    from hexa_check.robot.loader import parse_robot
    from hexa_check.yaml_source import load_yaml

    return parse_robot(load_yaml(path, "robot file"), str(path))


def load_joint_log_file(path: Path) -> object:
    from hexa_check.joint_log import read_joint_log

    return read_joint_log(path)


TARGETS: dict[str, tuple[Loader, Callable[[], st.SearchStrategy[str]], str]] = {
    "trajectory": (load_trajectory_file, trajectory_texts, "programme.yaml"),
    "robot": (load_robot_file, robot_texts, "robot.yaml"),
    "joint_log": (load_joint_log_file, joint_log_texts, "log.csv"),
}


def check_one(name: str, text: str, folder: Path) -> None:
    """The property: ``text`` loads, or the loader raises HexaCheckError (else the exception escapes)."""
    loader, _, filename = TARGETS[name]
    path = folder / filename
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    _COUNT["examples"] += 1
    with contextlib.suppress(HexaCheckError):  # the expected outcome for a bad input
        loader(path)


def property_test(name: str, max_examples: int, folder: Path) -> Callable[[], None]:
    """A hypothesis test of target ``name`` writing its inputs into ``folder``."""
    strategy = TARGETS[name][1]()

    @settings(
        max_examples=max_examples,
        deadline=None,
        database=None,
        suppress_health_check=list(HealthCheck),
        print_blob=True,
    )
    @given(text=strategy)
    def run(text: str) -> None:
        check_one(name, text, folder)

    return run


# --- the script -------------------------------------------------------------------------------


def fuzz(duration_s: float, only: list[str] | None = None, batch: int = 200) -> dict[str, float]:
    """Fuzz each target for its share of ``duration_s``; examples per second per target."""
    names = only or list(TARGETS)
    rates = {}
    with tempfile.TemporaryDirectory(prefix="hexa-fuzz-") as tmp:
        for name in names:
            _COUNT["examples"] = 0
            start = time.perf_counter()
            while time.perf_counter() - start < duration_s / len(names):
                property_test(name, batch, Path(tmp))()
            seconds = time.perf_counter() - start
            rates[name] = _COUNT["examples"] / seconds
            count = _COUNT["examples"]
            print(f"{name:10} {count:8d} inputs in {seconds:6.1f} s ({rates[name]:.0f}/s): no other exception")
    return rates


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("duration", type=float, nargs="?", default=120.0, help="total seconds (default 120)")
    parser.add_argument("--only", nargs="+", choices=list(TARGETS), help="fuzz these loaders only")
    args = parser.parse_args(argv)
    try:
        fuzz(args.duration, args.only)
    except Exception:  # hypothesis re-raises the shrunk failing input's exception
        crashes = Path(__file__).parent / "crashes"
        crashes.mkdir(exist_ok=True)
        report = traceback.format_exc()
        (crashes / f"crash-{int(time.time())}.txt").write_text(report, encoding="utf-8")
        print(report, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
