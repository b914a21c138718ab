"""Trajectory files: the shipped example, a table of bad documents (line + message), samples
inline and from CSV, the YAML round trip, and the JSON Schema against the loader."""

from __future__ import annotations

import hashlib
import math
import textwrap
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from hexa_check.errors import InputError
from hexa_check.trajectory import spec
from hexa_check.trajectory.loader import load_trajectory
from hexa_check.trajectory.model import Trajectory, dump_trajectory_yaml
from hexa_check.trajectory.schema import json_schema

EXAMPLE = """\
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 500, 0, 0, 0]
segments:
  - linear: {to: [0, 0, 500, 0, 20, 0], duration: 2.0}
  - dwell: 0.5
  - linear: {to: [40, 0, 520, 0, 0, 0], speed: 100}
"""

# Lines 1-5; the segments of a bad document start on line 6.
HEAD = """\
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 500, 0, 0, 0]
segments:
"""

RICH = """\
version: 1
name: rich
description: every key of the format
robot: hexa
units: {length: mm, angle: deg}
rate: 500
start: [1, -2, 480, 0.5, -1, 3]
segments:
  - linear: {to: [0, 0, 500, 0, 20, 0], duration: 2.0, name: tilt, free: {x: 1.5, roll: 2}, blend: 3}
  - dwell: {duration: 0.5, name: wait}
  - linear: {to: [40, 0, 520, 0, 0, 0], speed: 100, angular_speed: 10}
  - linear: {to: [40, 0, 520, 0, 0, 7], angular_speed: 15}
  - samples: {times: [0.25, 0.5], poses: [[40, 0, 520, 0, 0, 7], [41, 0.3, 520, 0, 0.1, 7]]}
  - samples: {file: moves.csv, name: from csv}
  - linear: {to: [0, 0, 500, 0, 0, 0], speed: 50}
stop_model: phase
lock: [z, yaw]
margin: 2.5
"""

CSV = """\
# t in s, poses in mm and deg
t,x,y,z,roll,pitch,yaw
0.0, 41, 0.3, 520, 0, 0.1, 7
0.1, 42, 0.3, 519, 0, 0.1, 7

0.3, 43, 0.3, 518, 0.2, 0.1, 7
"""


def write(folder: Path, text: str, name: str = "traj.yaml") -> Path:
    path = folder / name
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


def test_example_is_accepted_and_converted_to_si(tmp_path: Path) -> None:
    traj = load_trajectory(write(tmp_path, EXAMPLE))
    assert traj.name == "traj"
    assert (traj.robot_ref, traj.robot_path, traj.robot_line) == ("hexa", "hexa", 2)
    assert (traj.units.length, traj.units.angle) == ("mm", "deg")
    assert traj.start.tolist() == [0.0, 0.0, 0.5, 0.0, 0.0, 0.0]
    assert traj.start_line == 4
    assert [s.kind for s in traj.steps] == ["linear", "dwell", "linear"]
    assert [s.line for s in traj.steps] == [6, 7, 8]
    assert [s.index for s in traj.steps] == [0, 1, 2]
    first, dwell, last = traj.steps
    assert first.target is not None and first.target[4] == 0.3490658503988659
    assert first.duration_s == 2.0 and first.speed_mps is None
    assert dwell.duration_s == 0.5 and dwell.target is None
    assert last.speed_mps == 0.1 and last.duration_s is None
    assert last.target is not None and np.allclose(last.target, [0.04, 0, 0.52, 0, 0, 0], rtol=0, atol=1e-15)
    assert traj.rate_hz is None and traj.stop_model is None and traj.locks == () and traj.margin_m is None
    assert dict(traj.lines) == {"version": 1, "robot": 2, "units": 3, "start": 4, "segments": 5}


def test_arrays_and_mappings_are_read_only(tmp_path: Path) -> None:
    write(tmp_path, CSV, "moves.csv")
    traj = load_trajectory(write(tmp_path, RICH))
    with pytest.raises(ValueError):
        traj.start[0] = 1.0
    with pytest.raises(TypeError):
        traj.steps[0].free["x"] = 1.0  # type: ignore[index]
    with pytest.raises(ValueError):
        traj.steps[4].poses[0, 0] = 1.0  # type: ignore[index]
    with pytest.raises(AttributeError):
        traj.name = "other"  # type: ignore[misc]


def test_rich_document_in_si(tmp_path: Path) -> None:
    write(tmp_path, CSV, "moves.csv")
    traj = load_trajectory(write(tmp_path, RICH))
    deg = math.pi / 180
    assert (traj.name, traj.description, traj.rate_hz) == ("rich", "every key of the format", 500.0)
    assert (traj.stop_model, traj.locks) == ("phase", ("z", "yaw"))
    assert traj.margin_m == pytest.approx(2.5e-3, abs=1e-15)
    tilt, wait, both, turn, inline, csv, back = traj.steps
    assert tilt.name == "tilt" and tilt.blend_m == pytest.approx(3e-3, abs=1e-15)
    assert dict(tilt.free) == pytest.approx({"x": 1.5e-3, "roll": 2 * deg}, abs=1e-15)
    assert wait.name == "wait" and wait.duration_s == 0.5
    assert both.speed_mps == pytest.approx(0.1) and both.angular_speed_rps == pytest.approx(10 * deg)
    assert turn.angular_speed_rps == pytest.approx(15 * deg) and turn.speed_mps is None
    assert inline.times_s is not None and inline.times_s.tolist() == [0.25, 0.5]
    assert inline.poses is not None and inline.poses.shape == (2, 6) and inline.duration_s == 0.5
    assert inline.source is None
    assert csv.name == "from csv" and csv.source == str(tmp_path / "moves.csv")
    assert csv.times_s is not None and csv.times_s.tolist() == [0.0, 0.1, 0.3]
    assert csv.poses is not None and csv.poses[2] == pytest.approx(
        [0.043, 0.0003, 0.518, 0.2 * deg, 0.1 * deg, 7 * deg]
    )
    assert back.speed_mps == pytest.approx(0.05)


def test_robot_path_is_resolved_from_the_trajectory_folder(tmp_path: Path) -> None:
    (tmp_path / "cells").mkdir()
    (tmp_path / "robots").mkdir()
    (tmp_path / "robots" / "mine.yaml").write_text("version: 1\n", encoding="utf-8")
    text = EXAMPLE.replace("robot: hexa", "robot: ../robots/mine.yaml")
    traj = load_trajectory(write(tmp_path / "cells", text))
    assert traj.robot_ref == "../robots/mine.yaml"
    assert Path(traj.robot_path).resolve() == (tmp_path / "robots" / "mine.yaml").resolve()


def test_loading_never_modifies_the_input(tmp_path: Path) -> None:
    write(tmp_path, CSV, "moves.csv")
    paths = [write(tmp_path, RICH), tmp_path / "moves.csv"]
    before = [hashlib.sha256(p.read_bytes()).hexdigest() for p in paths]
    mtimes = [p.stat().st_mtime_ns for p in paths]
    load_trajectory(paths[0])
    assert [hashlib.sha256(p.read_bytes()).hexdigest() for p in paths] == before
    assert [p.stat().st_mtime_ns for p in paths] == mtimes
    assert sorted(p.name for p in tmp_path.iterdir()) == ["moves.csv", "traj.yaml"]


# --- bad documents: (id, text, line, message fragment, schema also rejects it) -----------------

SEG = HEAD + "  - "  # a one-line segment on line 6
LIN = SEG + "linear: {to: [1, 0, 500, 0, 0, 0], "  # a one-line linear move on line 6, timing to follow
POSE0 = "[0, 0, 500, 0, 0, 0]"
THREE = "[[0, 0, 500, 0, 0, 0], [1, 0, 500, 0, 0, 0], [2, 0, 500, 0, 0, 0]]"
START_AT_510 = (
    "  - samples:\n      times: [0, 1]\n      poses:\n        - [0, 0, 510, 0, 0, 0]\n        - [0, 0, 520, 0, 0, 0]\n"
)
IN_METRES = EXAMPLE.replace("500", "0.5").replace("520", "0.52").replace("[40,", "[0.04,")

# fmt: off
BAD = [
    ("version", EXAMPLE.replace("version: 1", "version: 2"), 1, "version: expected 1", True),
    ("version-bool", EXAMPLE.replace("version: 1", "version: true"), 1, "got True", True),
    ("typo-key", EXAMPLE.replace("segments:", "segmnets:"), 5, "did you mean 'segments'?", True),
    ("missing-start", EXAMPLE.replace(f"start: {POSE0}\n", ""), 1, "missing key 'start'", True),
    ("length-unit", EXAMPLE.replace("length: mm", "length: inch"), 3, "units.length: unknown length unit 'inch'", True),
    ("angle-unit", EXAMPLE.replace("angle: deg", "angle: grad"), 3, "units.angle: unknown angle unit 'grad'", True),
    ("length-list", EXAMPLE.replace("length: mm", "length: [mm]"), 3, "units.length: expected one of m, mm, cm", True),
    ("no-angle", EXAMPLE.replace(", angle: deg", ""), 3, "units: missing key 'angle'", True),
    ("start-5", EXAMPLE.replace(POSE0, "[0, 0, 500, 0, 0]"), 4, "expected a list of 6 numbers, got 5", True),
    ("start-text", EXAMPLE.replace(POSE0, '"0, 0, 500, 0, 0, 0"'), 4, "got the text", True),
    ("start-nan", EXAMPLE.replace(POSE0, "[0, .nan, 500, 0, 0, 0]"), 4, "start[1]: expected a finite", False),
    ("rate-0", EXAMPLE + "rate: 0\n", 9, "rate [Hz]: expected a number >= 1, got 0", True),
    ("rate-1e9", EXAMPLE + "rate: 1.0e+9\n", 9, "rate [Hz]: expected a number <= 100000", True),
    ("empty-segments", HEAD.replace("segments:\n", "segments: []\n"), 5, "non-empty list", True),
    ("dwell-0", SEG + "dwell: 0\n", 6, "segments[0].dwell [s]: expected a number > 0", True),
    ("dwell-year", SEG + "dwell: 31536000\n", 6, "expected a number <= 86400", True),
    ("dwell-inf", SEG + "dwell: .inf\n", 6, "expected a finite number", True),
    ("dwell-key", SEG + "dwell: {duration: 1, nmae: x}\n", 6, "did you mean 'name'?", True),
    ("speed-neg", LIN + "speed: -100}\n", 6, "speed [mm/s]: expected a number > 0", True),
    ("duration-0", LIN + "duration: 0}\n", 6, "duration [s]: expected a number > 0", True),
    ("speed-and-duration", HEAD + "  - linear:\n      to: [1, 0, 500, 0, 0, 0]\n      duration: 1\n"
     "      speed: 5\n", 9, "both duration and speed", True),
    ("duration-and-angular", LIN + "duration: 1, angular_speed: 5}\n", 6, "both duration and angular_speed", True),
    ("no-timing", SEG + "linear: {to: [1, 0, 500, 0, 0, 0]}\n", 6, "no timing", True),
    ("zero-length", HEAD + f"  - dwell: 1\n  - linear:\n      speed: 10\n      to: {POSE0}\n", 9, "zero length", False),
    ("rotate-by-speed", SEG + "linear: {to: [0, 0, 500, 0, 0, 30], speed: 10}\n", 6, "only rotates", False),
    ("translate-by-angular", LIN + "angular_speed: 10}\n", 6, "only translates", False),
    ("to-text", SEG + "linear: {to: home, duration: 1}\n", 6, "linear.to: expected a list of 6 numbers", True),
    ("to-7", SEG + "linear: {to: [0, 0, 500, 0, 0, 0, 1], duration: 1}\n", 6, "got 7 items", True),
    ("two-kinds", LIN + "duration: 1}\n    dwell: 2\n", 7, "two kinds in one item ('linear' and 'dwell')", True),
    ("kind-typo", SEG + "lienar: {to: [1, 0, 500, 0, 0, 0], duration: 1}\n", 6, "did you mean 'linear'?", True),
    ("via", SEG + f"via: {{through: [{POSE0}], to: {POSE0}, speed: 1}}\n", 6, "'via' moves are not supported", True),
    ("item-text", SEG + "dwell\n", 6, "expected a mapping with one of linear, dwell, samples", True),
    ("item-empty", SEG + "{}\n", 6, "no segment kind", True),
    ("free-axis", LIN + "duration: 1, free: {rol: 1}}\n", 6, "did you mean 'roll'?", True),
    ("free-neg", HEAD + "  - linear:\n      to: [1, 0, 500, 0, 0, 0]\n      duration: 1\n      free:\n"
     "        z: -1\n", 10, "free.z [mm]: expected a number >= 0", True),
    ("blend-neg", LIN + "duration: 1, blend: -1}\n", 6, "blend [mm]: expected a number >= 0", True),
    ("name-number", LIN + "duration: 1, name: 12}\n", 6, "linear.name: expected a text", True),
    ("samples-order", HEAD + f"  - samples:\n      times: [0, 1, 1]\n      poses: {THREE}\n",
     7, "expected strictly increasing times", False),
    ("samples-order-block", HEAD + f"  - samples:\n      times:\n        - 0\n        - 2\n"
     f"        - 1\n      poses: {THREE}\n", 10, "not after the previous 2 s", False),
    ("samples-count", HEAD + f"  - samples:\n      times: [0, 1]\n      poses: {THREE}\n",
     8, "2 times but 3 poses", False),
    ("samples-one", SEG + f"samples: {{times: [0], poses: [{POSE0}]}}\n", 6, "expected at least 2", True),
    ("samples-negative", SEG + f"samples: {{times: [-1, 0, 1], poses: {THREE}}}\n", 6, "first time -1 s", True),
    ("samples-start", HEAD + START_AT_510, 9,
     "samples start at [0, 0, 510, 0, 0, 0] (mm, deg) but the previous segment ends at [0, 0, 500, 0, 0, 0]", False),
    ("samples-both", SEG + "samples: {file: a.csv, times: [0, 1]}\n", 6, "both 'file' and 'times'", True),
    ("samples-poses-missing", SEG + "samples: {times: [0, 1]}\n", 6, "missing key 'poses'", True),
    ("samples-csv-missing", SEG + "samples: {file: nowhere.csv}\n", 6, "no such CSV file 'nowhere.csv'", False),
    ("metres-as-mm", IN_METRES, 4, "start: z = 0.5 mm looks like metres; units.length is mm", False),
    ("mm-as-metres", EXAMPLE.replace("length: mm", "length: m"), 4, "start: z = 500 m looks like millimetres", False),
    ("lock-axis", EXAMPLE + "lock: [z, w]\n", 9, "lock[1]: unknown axis 'w'", True),
    ("lock-twice", EXAMPLE + "lock:\n  - z\n  - z\n", 11, "listed twice", True),
    ("lock-all", EXAMPLE + "lock: [x, y, z, roll, pitch, yaw]\n", 9, "all six axes locked", True),
    ("stop-model", EXAMPLE + "stop_model: fast\n", 9, "expected one of independent, phase, path", True),
    ("margin-neg", EXAMPLE + "margin: -1\n", 9, "margin [mm]: expected a number >= 0", True),
    ("robot-unknown", EXAMPLE.replace("robot: hexa", "robot: hexa2"), 2, "unknown robot 'hexa2'", True),
    ("robot-missing", EXAMPLE.replace("robot: hexa", "robot: robots/none.yaml"), 2, "no such robot file", False),
    ("robot-number", EXAMPLE.replace("robot: hexa", "robot: 5"), 2, "robot: expected a built-in robot name", True),
    ("duplicate-key", EXAMPLE + f"start: {POSE0}\n", 9, "duplicate key 'start' (first on line 4)", False),
    ("not-a-mapping", "- 1\n- 2\n", 1, "trajectory file: expected a mapping", True),
]
# fmt: on


@pytest.mark.parametrize(("text", "line", "fragment"), [b[1:4] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_document_names_line_and_problem(tmp_path: Path, text: str, line: int, fragment: str) -> None:
    path = write(tmp_path, text)
    with pytest.raises(InputError) as caught:
        load_trajectory(path)
    assert (caught.value.file, caught.value.line) == (str(path), line), caught.value.message
    assert fragment in caught.value.message
    assert str(caught.value).startswith(f"{path}:{line}: ")


def test_bad_table_is_large_and_ids_unique() -> None:
    assert len(BAD) >= 25
    assert len({b[0] for b in BAD}) == len(BAD)


# --- samples from CSV ----------------------------------------------------------------------------

CSV_HEAD = "t,x,y,z,roll,pitch,yaw\n0, 0, 0, 500, 0, 0, 0\n"  # the header on line 1, a good row on 2


@pytest.mark.parametrize(
    ("csv", "line", "fragment"),
    [
        ("time,x,y,z,roll,pitch,yaw\n0,0,0,500,0,0,0\n1,0,0,501,0,0,0\n", 1, "header 'time,x,y,z,roll,pitch,yaw'"),
        (CSV_HEAD + "1, 0, 0, abc, 0, 0, 0\n", 3, "z: expected a number, got 'abc'"),
        (CSV_HEAD + "1, 0, 0, 501, 0, 0\n", 3, "expected 7 comma-separated numbers"),
        (CSV_HEAD + "1, 0, 0, 501, nan, 0, 0\n", 3, "roll: expected a finite number"),
        (CSV_HEAD + "\n# comment\n1, 0, x, 501, 0, 0, 0\n2, 0, 0, y, 0, 0, 0\n", 5, "and 1 more bad rows: lines 6"),
        (CSV_HEAD + "0, 0, 0, 501, 0, 0, 0\n", 3, "expected strictly increasing times"),
        ("t,x,y,z,roll,pitch,yaw\n0, 0, 0, 400, 0, 0, 0\n1, 0, 0, 501, 0, 0, 0\n", 2, "samples start at"),
        (CSV_HEAD, 2, "1 sample(s); expected at least 2"),
        ("# only a comment\n", 1, "empty samples file"),
    ],
    ids=["header", "text-cell", "columns", "nan", "two-bad-rows", "order", "start", "one-row", "empty"],
)
def test_bad_csv_rows_are_reported_by_csv_line(tmp_path: Path, csv: str, line: int, fragment: str) -> None:
    csv_path = write(tmp_path, csv, "s.csv")
    write(tmp_path, HEAD + "  - samples: {file: s.csv}\n")
    with pytest.raises(InputError) as caught:
        load_trajectory(tmp_path / "traj.yaml")
    assert (caught.value.file, caught.value.line) == (str(csv_path), line), caught.value.message
    assert fragment in caught.value.message


def test_csv_and_inline_samples_agree(tmp_path: Path) -> None:
    write(tmp_path, "t,x,y,z,roll,pitch,yaw\n0,0,0,500,0,0,0\n0.5,1,2,501,3,0,0\n", "s.csv")
    from_csv = load_trajectory(write(tmp_path, HEAD + "  - samples: {file: s.csv}\n"))
    inline = load_trajectory(
        write(tmp_path, HEAD + "  - samples: {times: [0, 0.5], poses: [[0,0,500,0,0,0], [1,2,501,3,0,0]]}\n", "i.yaml")
    )
    a, b = from_csv.steps[0], inline.steps[0]
    assert a.times_s is not None and b.times_s is not None and a.poses is not None and b.poses is not None
    assert np.array_equal(a.times_s, b.times_s) and np.array_equal(a.poses, b.poses)
    assert a.poses[1, 3] == 3 * (math.pi / 180) and a.duration_s == 0.5


# --- round trip ----------------------------------------------------------------------------------


def assert_same_si(a: Trajectory, b: Trajectory, atol: float = 1e-12) -> None:
    assert (a.name, a.description, a.robot_ref, a.units, a.rate_hz) == (
        b.name,
        b.description,
        b.robot_ref,
        b.units,
        b.rate_hz,
    )
    assert (a.stop_model, a.locks) == (b.stop_model, b.locks)
    assert (a.margin_m is None) == (b.margin_m is None) and abs((a.margin_m or 0) - (b.margin_m or 0)) <= atol
    assert np.allclose(a.start, b.start, rtol=0, atol=atol)
    assert len(a.steps) == len(b.steps)
    for x, y in zip(a.steps, b.steps, strict=True):
        assert (x.kind, x.index, x.name, sorted(x.free)) == (y.kind, y.index, y.name, sorted(y.free))
        for field in ("speed_mps", "angular_speed_rps", "duration_s", "blend_m"):
            u, v = getattr(x, field), getattr(y, field)
            assert (u is None) == (v is None) and abs((u or 0) - (v or 0)) <= atol, field
        for field in ("target", "times_s", "poses"):
            u, v = getattr(x, field), getattr(y, field)
            assert (u is None) == (v is None), field
            assert u is None or np.allclose(u, v, rtol=0, atol=atol), field
        assert all(abs(x.free[k] - y.free[k]) <= atol for k in x.free)


@pytest.mark.parametrize("units", ["{length: mm, angle: deg}", "{length: cm, angle: rad}"])
def test_load_dump_load_gives_the_same_si_data(tmp_path: Path, units: str) -> None:
    csv, rich = CSV, RICH.replace("{length: mm, angle: deg}", units)
    if "rad" in units:  # angles within +-2 pi rad (degree figures under rad are refused)
        csv = csv.replace(", 7\n", ", 0.12\n")
        rich = rich.replace("0, 20, 0]", "0, 0.35, 0]").replace(", 7]", ", 0.12]")
    write(tmp_path, csv, "moves.csv")
    first = load_trajectory(write(tmp_path, rich))
    dumped = dump_trajectory_yaml(first, "adjusted by hexa-check\nsecond line")
    assert dumped.startswith("# adjusted by hexa-check\n# second line\nversion: 1\n")
    second = load_trajectory(write(tmp_path, dumped, "again.yaml"))
    assert_same_si(first, second)
    assert second.steps[5].source is None  # CSV samples are written inline


def test_round_trip_in_metres_and_radians(tmp_path: Path) -> None:
    text = EXAMPLE.replace("length: mm, angle: deg", "length: m, angle: rad").replace("500", "0.5")
    text = text.replace("520", "0.52").replace("[40,", "[0.04,").replace("speed: 100", "speed: 0.1")
    text = text.replace("0, 20, 0]", "0, 0.35, 0]")
    first = load_trajectory(write(tmp_path, text))
    assert first.steps[2].speed_mps == 0.1 and first.steps[0].target is not None and first.steps[0].target[4] == 0.35
    second = load_trajectory(write(tmp_path, dump_trajectory_yaml(first, ""), "again.yaml"))
    assert_same_si(first, second)


def test_to_yaml_dict_keeps_the_file_units(tmp_path: Path) -> None:
    traj = load_trajectory(write(tmp_path, EXAMPLE))
    assert traj.to_yaml_dict() == yaml.safe_load(EXAMPLE) | {"name": "traj"}
    assert traj.to_yaml_dict(robot="../r.yaml")["robot"] == "../r.yaml"


# --- JSON Schema ---------------------------------------------------------------------------------


def validator() -> Any:
    """A draft 2020-12 validator of the shipped schema (skips when jsonschema is not installed)."""
    jsonschema = pytest.importorskip("jsonschema")
    schema = json_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_schema_accepts_the_example_and_the_rich_document() -> None:
    check = validator()
    assert list(check.iter_errors(yaml.safe_load(EXAMPLE))) == []
    assert list(check.iter_errors(yaml.safe_load(RICH))) == []


@pytest.mark.parametrize("text", [b[1] for b in BAD if b[4]], ids=[b[0] for b in BAD if b[4]])
def test_schema_rejects_what_the_loader_rejects(text: str) -> None:
    assert not validator().is_valid(yaml.safe_load(text))


@pytest.mark.parametrize("text", [b[1] for b in BAD if not b[4]], ids=[b[0] for b in BAD if not b[4]])
def test_loader_only_checks_pass_the_schema(text: str) -> None:
    # NaN cannot be written in JSON; a YAML .nan is a number to the schema, so it passes.
    assert validator().is_valid(yaml.safe_load(text))


def test_schema_keys_match_the_loader() -> None:
    schema = json_schema()
    defs = schema["$defs"]
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert set(schema["properties"]) == set(spec.TOP_REQUIRED) | set(spec.TOP_OPTIONAL)
    assert schema["required"] == list(spec.TOP_REQUIRED)
    assert set(defs["linear"]["properties"]) == set(spec.LINEAR_KEYS)
    assert set(defs["samples"]["properties"]) == set(spec.SAMPLES_KEYS)
    assert set(defs["dwell"]["oneOf"][1]["properties"]) == set(spec.DWELL_KEYS)
    assert list(defs["segment"]["properties"]) == list(spec.SEGMENT_KINDS)
    assert defs["segment"]["minProperties"] == defs["segment"]["maxProperties"] == 1
    assert schema["properties"]["units"]["properties"]["length"]["enum"] == ["m", "mm", "cm"]
    assert schema["properties"]["units"]["properties"]["angle"]["enum"] == ["rad", "deg"]
    assert schema["properties"]["rate"]["minimum"] == 1 and schema["properties"]["rate"]["maximum"] == 100_000
    for node in (
        schema,
        schema["properties"]["units"],
        defs["linear"],
        defs["samples"],
        defs["linear"]["properties"]["free"],
    ):
        assert node["additionalProperties"] is False
        assert node["description"]
