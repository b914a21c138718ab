"""Regenerate tests/corpus/: each text file starts with "# <what>" and "# expect: [FILE:]LINE: FRAGMENT".

Run `.venv/bin/python tests/corpus/make_corpus.py` after editing the tables below; the corpus files are
committed, so a test never depends on this script. Lines count the two header lines (bodies start on 3).
"""

from __future__ import annotations

from pathlib import Path

root = Path(__file__).parent

V, R, U, S, SEG = (
    "version: 1",
    "robot: hexa",
    "units: {length: mm, angle: deg}",
    "start: [0, 0, 420, 0, 0, 0]",
    "segments:",
)
MOVE = "  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}"


def prog(*segments, head=(V, R, U, S, SEG), tail=()):
    return "\n".join([*head, *segments, *tail])


# name: (what, line or None, fragment, body)   -- body starts on line 3
T = {
    "malformed_unclosed_flow": (
        "malformed YAML: a flow list never closed",
        8,
        "malformed YAML",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0, speed: 100}", "  - dwell: 1"),
    ),
    "malformed_tab_indent": (
        "malformed YAML: a tab used for indentation",
        8,
        "tabs are not allowed in YAML indentation",
        prog("\t- dwell: 1"),
    ),
    "not_a_mapping": (
        "a YAML list where the trajectory mapping belongs",
        3,
        "expected a mapping",
        "- version: 1\n- robot: hexa",
    ),
    "scalar_document": ("a bare number as the whole document", 3, "expected a mapping", "42"),
    "wrong_type_start": (
        "start is a text, not six numbers",
        6,
        "start: expected a list of 6 numbers",
        prog(MOVE, head=(V, R, U, "start: zero", SEG)),
    ),
    "wrong_type_units": (
        "units is a text, not a mapping",
        5,
        "units: expected a mapping",
        prog(MOVE, head=(V, R, "units: mm", S, SEG)),
    ),
    "wrong_type_segments": (
        "segments is a mapping, not a list",
        7,
        "segments: expected a non-empty list",
        "\n".join([V, R, U, S, "segments: {linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}}"]),
    ),
    "wrong_type_bool_speed": (
        "a boolean where the speed belongs",
        8,
        "expected a number, got a boolean",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0], speed: true}"),
    ),
    "wrong_type_pose_length": (
        "a pose with five numbers",
        8,
        "expected a list of 6 numbers, got 5 items",
        prog("  - linear: {to: [10, 0, 420, 0, 0], speed: 100}"),
    ),
    "unknown_key_top": (
        "misspelt top-level key",
        7,
        "did you mean 'segments'",
        "\n".join([V, R, U, S, "segmets:", MOVE]),
    ),
    "unknown_key_linear": (
        "misspelt speed",
        8,
        "did you mean 'speed'",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0], sped: 100}"),
    ),
    "unknown_key_units": (
        "misspelt length",
        5,
        "did you mean 'length'",
        prog(MOVE, head=(V, R, "units: {lenght: mm, angle: deg}", S, SEG)),
    ),
    "unknown_segment_kind": ("misspelt segment kind", 8, "did you mean 'dwell'", prog("  - dwel: 1")),
    "missing_version": ("no version key", 3, "missing key 'version'", "\n".join([R, U, S, SEG, MOVE])),
    "missing_start": ("no start key", 3, "missing key 'start'", "\n".join([V, R, U, SEG, MOVE])),
    "missing_to": ("a linear move without a target", 8, "missing key 'to'", prog("  - linear: {speed: 100}")),
    "missing_timing": (
        "a linear move without speed or duration",
        8,
        "no timing",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0]}"),
    ),
    "nan_start": (
        "NaN in the start pose",
        6,
        "expected a finite number",
        prog(MOVE, head=(V, R, U, "start: [0, 0, .nan, 0, 0, 0]", SEG)),
    ),
    "inf_target": (
        "infinity in a target",
        8,
        "expected a finite number",
        prog("  - linear: {to: [10, 0, 420, 0, 0, .inf], duration: 1}"),
    ),
    "minus_inf_speed": (
        "minus infinity as speed",
        8,
        "expected a finite number",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0], speed: -.inf}"),
    ),
    "negative_speed": (
        "negative speed",
        8,
        "expected a number > 0, got -5",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0], speed: -5}"),
    ),
    "zero_duration": (
        "zero duration",
        8,
        "expected a number > 0, got 0",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0], duration: 0}"),
    ),
    "zero_dwell": ("zero dwell", 8, "expected a number > 0, got 0", prog("  - dwell: 0")),
    "dwell_of_years": ("a dwell of ten years", 8, "expected a number <= 86400", prog("  - dwell: 3.2e+8")),
    "rate_zero": ("controller rate 0", 9, "rate [Hz]: expected a number >= 1, got 0", prog(MOVE, tail=("rate: 0",))),
    "rate_huge": (
        "controller rate 1e9",
        9,
        "rate [Hz]: expected a number <= 100000",
        prog(MOVE, tail=("rate: 1.0e+9",)),
    ),
    "rate_yaml11_text": (
        "1e9 is text in YAML 1.1 (no dot): named as text, not taken as a number",
        9,
        "expected a number, got the text '1e9'",
        prog(MOVE, tail=("rate: 1e9",)),
    ),
    "negative_margin": (
        "negative index margin",
        9,
        "margin [mm]: expected a number >= 0",
        prog(MOVE, tail=("margin: -1",)),
    ),
    "times_not_increasing": (
        "sample times go back",
        9,
        "expected strictly increasing times",
        prog(
            "  - samples:",
            "      times: [0, 0.5, 0.4]",
            "      poses: [[0, 0, 420, 0, 0, 0], [1, 0, 420, 0, 0, 0], [2, 0, 420, 0, 0, 0]]",
        ),
    ),
    "times_repeated": (
        "a sample time repeated",
        8,
        "is not after the previous",
        prog(
            "  - samples: {times: [0, 0.1, 0.1], "
            "poses: [[0, 0, 420, 0, 0, 0], [1, 0, 420, 0, 0, 0], [2, 0, 420, 0, 0, 0]]}"
        ),
    ),
    "times_poses_count": (
        "three times but two poses",
        8,
        "3 times but 2 poses",
        prog("  - samples: {times: [0, 0.1, 0.2], poses: [[0, 0, 420, 0, 0, 0], [1, 0, 420, 0, 0, 0]]}"),
    ),
    "samples_jump": (
        "first sample away from the current pose",
        8,
        "expected the first sample at the current pose",
        prog("  - samples: {times: [0, 0.1], poses: [[50, 0, 420, 0, 0, 0], [51, 0, 420, 0, 0, 0]]}"),
    ),
    "samples_csv_bad_row": (
        "a CSV samples file with a bad row: the error names the CSV file and its line",
        "bad_rows.csv:5",
        "pitch: expected a number, got 'x'",
        prog("  - samples: {file: bad_rows.csv}"),
    ),
    "samples_quaternion_norm": (
        "a quaternion samples CSV with a quaternion far from unit norm (x, y, z, w order)",
        "bad_quaternions.csv:5",
        "has norm 1.41421; expected a unit quaternion",
        prog("  - samples: {file: bad_quaternions.csv}"),
    ),
    "samples_csv_missing": (
        "a samples CSV file that does not exist",
        8,
        "no such CSV file",
        prog("  - samples: {file: nowhere.csv}"),
    ),
    "metres_under_mm": (
        "poses in metres under units.length mm",
        6,
        "looks like metres",
        prog(
            "  - linear: {to: [0.01, 0, 0.42, 0, 0, 0], duration: 1}",
            head=(V, R, U, "start: [0, 0, 0.42, 0, 0, 0]", SEG),
        ),
    ),
    "mm_under_metres": (
        "poses in millimetres under units.length m",
        6,
        "looks like millimetres",
        prog(
            "  - linear: {to: [10, 0, 420, 0, 0, 0], duration: 1}",
            head=(V, R, "units: {length: m, angle: deg}", S, SEG),
        ),
    ),
    "unknown_length_unit": (
        "inch is no length unit",
        5,
        "units.length",
        prog(MOVE, head=(V, R, "units: {length: inch, angle: deg}", S, SEG)),
    ),
    "unknown_robot": (
        "a built-in robot that does not exist",
        4,
        "unknown robot 'hexa2'",
        prog(MOVE, head=(V, "robot: hexa2", U, S, SEG)),
    ),
    "missing_robot_file": (
        "a robot file that does not exist",
        4,
        "no such robot file",
        prog(MOVE, head=(V, "robot: no_such_robot.yaml", U, S, SEG)),
    ),
    "bad_robot_file": (
        "a robot file that is itself bad: the error names the robot file and its line",
        "../robots/unknown_key.yaml:6",
        "did you mean 'geometry'",
        prog(MOVE, head=(V, "robot: ../robots/unknown_key.yaml", U, S, SEG)),
    ),
    "version_2": (
        "a format version this hexa-check does not read",
        3,
        "version: expected 1",
        prog(MOVE, head=("version: 2", R, U, S, SEG)),
    ),
    "duplicate_key": (
        "start given twice",
        7,
        "duplicate key 'start' (first on line 6)",
        "\n".join([V, R, U, S, "start: [0, 0, 430, 0, 0, 0]", SEG, MOVE]),
    ),
    "via_segment": (
        "a via move (not in format 1)",
        8,
        "'via' moves are not supported",
        prog("  - via: {to: [10, 0, 420, 0, 0, 0]}"),
    ),
    "two_kinds_in_one_item": (
        "linear and dwell in one item",
        9,
        "two kinds in one item",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}", "    dwell: 1"),
    ),
    "zero_length_by_speed": (
        "a move to where the robot already is, timed by speed",
        8,
        "zero length",
        prog("  - linear: {to: [0, 0, 420, 0, 0, 0], speed: 100}"),
    ),
    "lock_all_axes": (
        "all six axes locked",
        9,
        "all six axes locked",
        prog(MOVE, tail=("lock: [x, y, z, roll, pitch, yaw]",)),
    ),
    "lock_unknown_axis": ("an unknown lock axis", 9, "unknown axis 'height'", prog(MOVE, tail=("lock: [height]",))),
    "merge_key": (
        "YAML merge keys",
        8,
        "merge keys",
        prog("  - linear: {<<: {speed: 100}, to: [10, 0, 420, 0, 0, 0]}"),
    ),
    "stop_model_unknown": (
        "an unknown stop model",
        9,
        "stop_model: expected one of",
        prog(MOVE, tail=("stop_model: fastest",)),
    ),
    # --- the gate's policy and units (issue 11) ---
    "rate_below_robot": (
        "a programme rate below the robot's controller rate (1 kHz): sampling more coarsely weakens the gate",
        9,
        "rate: 1 Hz is below the controller rate of robot builtin:hexa (1000 Hz)",
        prog(MOVE, tail=("rate: 1",)),
    ),
    "angle_degrees_under_rad": (
        "pitch 31.4 under angle: rad (degrees written as radians; it would wrap to -0.9 deg)",
        8,
        "pitch 31.4 rad is beyond +-2 pi rad",
        prog(
            "  - linear: {to: [10, 0, 420, 0, 31.4, 0], speed: 100}",
            head=(V, R, "units: {length: mm, angle: rad}", S, SEG),
        ),
    ),
    "angle_beyond_full_turn": (
        "a start roll of 400 deg",
        6,
        "roll 400 deg is beyond +-360 deg",
        prog(MOVE, head=(V, R, U, "start: [0, 0, 420, 400, 0, 0]", SEG)),
    ),
    "samples_angle_beyond_turn": (
        "a samples pose with pitch 400 deg",
        8,
        "poses[1]: pitch 400 deg is beyond +-360 deg",
        prog("  - samples: {times: [0, 0.1], poses: [[0, 0, 420, 0, 0, 0], [0, 0, 420, 0, 400, 0]]}"),
    ),
    "full_turn_by_duration": (
        "a full yaw turn with a duration (the slerp would hold still for 2 s)",
        8,
        "yaw changes by 360 deg in one move (a full turn)",
        prog("  - linear: {to: [0, 0, 420, 0, 0, 360], duration: 2}"),
    ),
    "full_turn_by_angular_speed": (
        "a full yaw turn timed by angular_speed (was a two-line Ruckig message with a jerk of -1.7e16)",
        8,
        "split the move into 4 linear moves",
        prog("  - linear: {to: [0, 0, 420, 0, 0, 360], angular_speed: 30}"),
    ),
    "half_turn_roll": (
        "a 180 deg roll in one move (either way round is as short)",
        8,
        "the move rotates by a half turn (180 deg)",
        prog("  - linear: {to: [0, 0, 420, 180, 0, 0], duration: 2}"),
    ),
    "start_in_wrong_length_unit": (
        "units.length cm with millimetre figures: the start is out of reach, as mm it is reachable",
        6,
        "read as mm,deg it is reachable",
        prog(MOVE, head=(V, R, "units: {length: cm, angle: deg}", S, SEG)),
    ),
    "joint_unknown_key": (
        "a joint move with 'sped' for 'speed'",
        8,
        "did you mean 'speed'",
        prog("  - joint: {to: [40, 40, 40, 40, 40, 40], sped: 0.5}"),
    ),
    "joint_outside_limits": (
        "a joint move to a joint angle beyond the robot's joint limits",
        8,
        "joint 3 at 120 deg is outside its limits",
        prog("  - joint: {to: [40, 40, 120, 40, 40, 40], speed: 0.5}"),
    ),
    "joint_five_angles": (
        "a joint move with five joint angles",
        8,
        "segments[0].joint.to: expected a list of 6 numbers",
        prog("  - joint: {to: [40, 40, 40, 40, 40], speed: 0.5}"),
    ),
    "joint_speed_percent": (
        "a joint speed written as a percentage (expected a fraction)",
        8,
        "segments[0].joint.speed (a fraction of the motion limits)",
        prog("  - joint: {to: [40, 40, 40, 40, 40, 40], speed: 50}"),
    ),
    "ptp_unreachable": (
        "a ptp move to a pose out of reach",
        8,
        "segments[0].ptp.to: the target pose is not reachable",
        prog("  - ptp: {to: [900, 0, 420, 0, 0, 0], speed: 0.5}"),
    ),
    "ptp_no_timing": (
        "a ptp move without speed, angular_speed or duration",
        8,
        "segments[0].ptp: no timing",
        prog("  - ptp: {to: [0, 0, 450, 0, 0, 0]}"),
    ),
    "circular_collinear": (
        "a circular move whose via point lies on the line from the start to 'to'",
        8,
        "segments[0].circular.via: the start, via and to positions lie on one line",
        prog("  - circular: {via: [30, 0, 420, 0, 0, 0], to: [60, 0, 420, 0, 0, 0], speed: 100}"),
    ),
    "circular_full_circle": (
        "a circular move back to where it starts (a full circle)",
        9,
        "two circular moves for a full circle",
        prog("  - circular:", "      {via: [30, 30, 420, 0, 0, 0], to: [0, 0, 420, 0, 0, 0], speed: 100}"),
    ),
    "circular_no_via": (
        "a circular move without a via point",
        8,
        "segments[0].circular: missing key 'via'",
        prog("  - circular: {to: [60, 0, 420, 0, 0, 0], speed: 100}"),
    ),
    "circular_unknown_key": (
        "a circular move with 'vias' for 'via'",
        8,
        "did you mean 'via'",
        prog("  - circular: {via: [30, 30, 420, 0, 0, 0], vias: 1, to: [60, 0, 420, 0, 0, 0], speed: 100}"),
    ),
    "ros_missing_file": (
        "a ros step naming a ROS trajectory file that does not exist",
        8,
        "segments[0].ros.file: no such ROS trajectory file 'recorded.yaml'",
        prog("  - ros: {file: recorded.yaml}"),
    ),
    "ros_unknown_key": (
        "a ros step with 'fil' for 'file'",
        8,
        "did you mean 'file'",
        prog("  - ros: {fil: recorded.yaml}"),
    ),
    "tool_five_numbers": (
        "a tool offset with five numbers",
        7,
        "tool: expected a list of 6 numbers",
        prog(MOVE, head=(V, R, U, S, "tool: [0, 0, 80, 0, 0]", SEG)),
    ),
    "empty_segments": ("an empty segment list", 7, "got an empty list", "\n".join([V, R, U, S, "segments: []"])),
    "not_utf8": ("Latin-1 text", 4, "not UTF-8", None),
    # issue 11: YAML 1.1-only numbers, unknown tags, absurd magnitudes, aliased texts, CSV cells
    "yaml11_octal_rate": (
        "rate 01000: YAML 1.1 reads octal 512",
        9,
        "'01000' is 512 in YAML 1.1 (octal): ambiguous, write 1000 for decimal, or 0o1000 for octal",
        prog(MOVE, tail=("rate: 01000",)),
    ),
    "yaml11_base60_dwell": (
        "dwell 1:30: YAML 1.1 reads 90 (base 60)",
        8,
        "'1:30' is 90 in YAML 1.1 (base 60)",
        prog("  - dwell: 1:30"),
    ),
    "yaml11_hex_speed": (
        "speed 0x10: YAML 1.1 reads 16",
        8,
        "'0x10' is 16 in YAML 1.1 (hexadecimal): ambiguous, write 16",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 0x10}"),
    ),
    "yaml11_underscore_speed": (
        "speed 1_00: YAML 1.1 reads 100",
        8,
        "'1_00' is 100 in YAML 1.1 (digit separators): ambiguous, write 100",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 1_00}"),
    ),
    "unknown_tag": (
        "a local tag on a segment (0.1.0 ignored it)",
        8,
        "unknown tag '!fast', expected no tag",
        prog("  - !fast {linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}}"),
    ),
    "huge_integer": (
        "a 400-digit speed (0.1.0: OverflowError, the whole batch lost)",
        8,
        "expected a finite number, got an integer of 401 digits",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 1" + "0" * 400 + "}"),
    ),
    "absurd_target": (
        "a target 1e300 mm away (0.1.0: ZeroDivisionError)",
        8,
        "segments[0].linear.to: 1e+300 mm is absurd; expected at most 1e+06 mm in magnitude",
        prog("  - linear: {to: [1.0e+300, 0, 420, 0, 0, 0], speed: 100}"),
    ),
    "absurd_pitch": (
        "a pitch of 1e300 deg (0.1.0: validated, SAFE)",
        8,
        "1e+300 deg is absurd",
        prog("  - linear: {to: [10, 0, 420, 0, 1.0e+300, 0], speed: 100}"),
    ),
    "samples_empty": (
        "a samples step without rows (before: no line)",
        8,
        "0 sample(s); expected at least 2",
        prog("  - samples: {times: [], poses: []}"),
    ),
    "exponent_without_dot": (
        "a speed of 1e2 (YAML 1.1 reads it as text, YAML 1.2 and the JSON Schema as 100; before: no hint)",
        8,
        "got the text '1e2' (YAML 1.1 reads an exponent without a decimal point as text: write 1.0e2)",
        prog("  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 1e2}"),
    ),
    "aliased_name": (
        "a 400-byte name that aliases to 260,000 texts (0.1.0: a 7.9 MB error line)",
        9,
        "name: expected a text, got [['xxxxxxxxxxxxxxxx', 'xxxxx... 'xxxxxxxxxxxxxxxx']]]]]]]]]]",
        prog(
            MOVE,
            tail=(
                "name: [&a0 [xxxxxxxxxxxxxxxx, xxxxxxxxxxxxxxxx], "
                + ", ".join(f"&a{k} [" + ", ".join([f"*a{k - 1}"] * 4) + "]" for k in range(1, 9))
                + "]",
            ),
        ),
    ),
    "samples_csv_underscore": (
        "a CSV cell 1_0 on line 52 (Python reads 10, NumPy refuses; 0.1.0 said line 2)",
        "underscore_rows.csv:52",
        "y: expected a number, got '1_0'",
        prog("  - samples: {file: underscore_rows.csv}"),
    ),
    "samples_csv_absurd": (
        "a CSV value of 1.797e308 (0.1.0: internal error, dydx must contain only finite values)",
        "absurd_rows.csv:4",
        "1.797e+308 mm is absurd",
        prog("  - samples: {file: absurd_rows.csv}"),
    ),
}

J = "t,q1,q2,q3,q4,q5,q6"
ROW0, ROW1 = "0.000,10,20,30,40,50,60", "0.001,10.1,20,30,40,50,60"
L = {
    "no_header": ("rows without a header", 4, "header: cannot read column", "\n".join(["# units: deg", ROW0, ROW1])),
    "wrong_header": (
        "a header with the wrong columns",
        4,
        "header: expected columns t,q1,q2,q3,q4,q5,q6",
        "\n".join(["# units: deg", "t,a1,a2,a3,a4,a5,a6", ROW0, ROW1]),
    ),
    "empty_value": (
        "a row with an empty value (before: 'expected 7 values, got 6')",
        6,
        "column 2 is empty, expected a value in every column",
        "\n".join(["# units: deg", J, ROW0, "0.001,,2,3,4,5,6"]),
    ),
    "short_row": (
        "a row with six values",
        6,
        "expected 7 values",
        "\n".join(["# units: deg", J, ROW0, "0.001,1,2,3,4,5"]),
    ),
    "text_value": (
        "a word among the numbers",
        6,
        "expected numbers",
        "\n".join(["# units: deg", J, ROW0, "0.001,1,2,3,4,5,six"]),
    ),
    "nan_value": (
        "NaN joint angle",
        6,
        "expected finite numbers",
        "\n".join(["# units: deg", J, ROW0, "0.001,nan,2,3,4,5,6"]),
    ),
    "inf_value": (
        "infinite joint angle",
        6,
        "expected finite numbers",
        "\n".join(["# units: deg", J, ROW0, "0.001,inf,2,3,4,5,6"]),
    ),
    "overflow_value": (
        "a number too large for a double",
        6,
        "expected finite numbers",
        "\n".join(["# units: deg", J, ROW0, "0.001,1e999,2,3,4,5,6"]),
    ),
    "time_goes_back": (
        "time goes back",
        7,
        "does not increase",
        "\n".join(["# units: deg", J, ROW0, ROW1, "0.0005,1,2,3,4,5,6"]),
    ),
    "time_repeated": ("time repeated", 6, "does not increase", "\n".join(["# units: deg", J, ROW0, ROW0])),
    "no_unit": ("no angle unit anywhere", 4, "no angle unit", "\n".join(["# a log", J, ROW0, ROW1])),
    "unknown_unit_comment": (
        "grad is no angle unit",
        3,
        "not an angle unit",
        "\n".join(["# units: grad", J, ROW0, ROW1]),
    ),
    "mixed_column_units": (
        "deg and rad columns",
        3,
        "different units",
        "\n".join(["t[s],q1[deg],q2[rad],q3[deg],q4[deg],q5[deg],q6[deg]", ROW0, ROW1]),
    ),
    "time_unit_hours": (
        "time in hours",
        3,
        "time unit 'h'",
        "\n".join(["t[h],q1[deg],q2[deg],q3[deg],q4[deg],q5[deg],q6[deg]", ROW0, ROW1]),
    ),
    "too_fast": (
        "steps of 1e-12 s (0.1.0 replayed it at 1e12 Hz: 23 GB)",
        6,
        "expected steps of at least 1e-05 s",
        "\n".join(["# units: deg", J, "0,10,20,30,40,50,60", "1e-12,10,20,30,40,50,60"]),
    ),
    "longer_than_a_day": (
        "two rows a year apart",
        6,
        "the log lasts more than 86400 s",
        "\n".join(["# units: deg", J, ROW0, "3.2e7,10,20,30,40,50,60"]),
    ),
    "wide_header": (
        "a header column of 2,000 characters: the message quotes 60 of the header's 2,020",
        3,
        "got 't,q1,q2,q3,q4,q5,q6," + "x" * 40 + "'... (2,020 characters)",
        "\n".join(["t,q1,q2,q3,q4,q5,q6," + "x" * 2000, ROW0, ROW1]),
    ),
    "one_row": ("a single sample", 5, "at least two rows", "\n".join(["# units: deg", J, ROW0])),
    "header_only": ("a header and no rows", 4, "at least two rows", "\n".join(["# units: deg", J])),
    "comments_only": ("only comments", 1, "empty joint log", "\n".join(["# nothing", "# here"])),
    "unit_comment_contradicts_columns": (
        "'# units: rad' but the columns say deg",
        4,
        "units",
        "\n".join(["# units: rad", "t[s],q1[deg],q2[deg],q3[deg],q4[deg],q5[deg],q6[deg]", ROW0, ROW1]),
    ),
}


def write(folder, name, what, line, fragment, body, ext):
    path = root / folder / f"{name}.{ext}"
    where = "-" if line is None else line
    path.write_text(f"# {what}\n# expect: {where}: {fragment}\n{body}\n", encoding="utf-8")


for name, (what, line, frag, body) in T.items():
    if body is None:
        continue
    write("trajectories", name, what, line, frag, body, "yaml")
# not UTF-8: body written as Latin-1 bytes
(root / "trajectories" / "not_utf8.yaml").write_bytes(
    ("# Latin-1 text\n# expect: 4: not UTF-8\n" + prog(MOVE, head=(V, "name: caf\xe9", R, U, S, SEG)) + "\n").encode(
        "latin-1"
    )
)
(root / "trajectories" / "bad_rows.csv").write_text(
    "# samples for samples_csv_bad_row.yaml (line 5 is bad)\nt,x,y,z,roll,pitch,yaw\n"
    "0,0,0,420,0,0,0\n0.1,1,0,420,0,0,0\n0.2,2,0,420,0,x,0\n",
    encoding="utf-8",
)
(root / "trajectories" / "underscore_rows.csv").write_text(
    "# samples for samples_csv_underscore.yaml (line 52 is bad)\nt,x,y,z,roll,pitch,yaw\n"
    + "".join(f"{k / 100:g},{k / 10:g},{'1_0' if k == 49 else 0},420,0,0,0\n" for k in range(60)),
    encoding="utf-8",
)
(root / "trajectories" / "absurd_rows.csv").write_text(
    "# samples for samples_csv_absurd.yaml (line 4 is absurd)\nt,x,y,z,roll,pitch,yaw\n"
    "0,0,0,420,0,0,0\n0.1,1.797e308,0,420,0,0,0\n0.2,0,0,420,0,0,0\n",
    encoding="utf-8",
)
(root / "trajectories" / "bad_quaternions.csv").write_text(
    "# samples for samples_quaternion_norm.yaml (line 5 is bad)\nt,x,y,z,qw,qx,qy,qz\n"
    "0,0,0,420,1,0,0,0\n0.1,1,0,420,1,0,0,0\n0.2,2,0,420,1,0,0,1\n",
    encoding="utf-8",
)
for name, (what, line, frag, body) in L.items():
    write("joint_logs", name, what, line, frag, body, "csv")

BASE = """version: 1
name: bad
units: {length: m, angle: deg}
geometry:
  paired_layout:
    base_radius: 0.2
    base_pair_spacing: 0.1
    platform_radius: 0.1
    platform_pair_spacing: 0.1
    platform_rotation: 60
    first_pair_angle: -90
  arm_length: 0.3
  rod_length: 0.4
elbow_branch: -1
home: [0, 0, 0.4, 0, 0, 0]
limits:
  active_joint: [-30, 100]
  universal_cone: 70
  spherical_cone: 70
actuators:
  motion: {velocity: 180, acceleration: 1800, jerk: 60000}
  braking: {velocity: 180, acceleration: 3600, jerk: 120000}
controller: {rate_hz: 1000}
supervision:
  stop_threshold: 0.029
  release_threshold: 0.031""".splitlines()


def robot(replace=None, drop=()):
    """BASE with file line -> new text (file lines count the two header lines)."""
    lines = list(BASE)
    for file_line, text in (replace or {}).items():
        lines[file_line - 3] = text
    for file_line in sorted(drop, reverse=True):
        del lines[file_line - 3]
    return "\n".join(lines)


RB = {
    "valid": ("a valid robot file (the control case)", None, None, robot()),
    "malformed": (
        "malformed YAML: unclosed flow mapping (PyYAML notices it on the next line)",
        24,
        "malformed YAML",
        robot({23: "  motion: {velocity: 180, acceleration: 1800, jerk: 60000"}),
    ),
    "unknown_key": ("misspelt geometry", 6, "did you mean 'geometry'", robot({6: "geometery:"})),
    "missing_actuators": ("no actuators", 3, "missing key 'actuators'", robot(drop=(22, 23, 24))),
    "tool_absurd": (
        "a tool 5000 m from the platform (before: loaded; the first trajectory failed at its start)",
        18,
        "tool: 5000 m is absurd",
        robot({17: "home: [0, 0, 0.4, 0, 0, 0]\ntool: [0, 0, 5000.0, 0, 0, 0]"}),
    ),
    "nan_arm": ("NaN arm length", 14, "expected a finite number", robot({14: "  arm_length: .nan"})),
    "inf_rod": ("infinite rod length", 15, "expected a finite number", robot({15: "  rod_length: .inf"})),
    "negative_rod": ("negative rod length", 15, "expected a number > 0", robot({15: "  rod_length: -0.4"})),
    "zero_velocity_limit": (
        "zero velocity limit",
        23,
        "expected positive values",
        robot({23: "  motion: {velocity: 0, acceleration: 1800, jerk: 60000}"}),
    ),
    "wrong_type_limit": (
        "a text where a number belongs",
        23,
        "expected a number",
        robot({23: "  motion: {velocity: fast, acceleration: 1800, jerk: 60000}"}),
    ),
    "elbow_branch_zero": ("elbow branch 0", 16, "elbow_branch: expected 1 or -1", robot({16: "elbow_branch: 0"})),
    "limits_reversed": (
        "active joint limits reversed",
        19,
        "expected min < max",
        robot({19: "  active_joint: [100, -30]"}),
    ),
    "home_unreachable": (
        "home pose out of reach",
        17,
        "home pose is not reachable",
        robot({17: "home: [0, 0, 2.0, 0, 0, 0]"}),
    ),
    "release_below_stop": (
        "release threshold under the stop threshold",
        28,
        "expected more than stop_threshold",
        robot({28: "  release_threshold: 0.02"}),
    ),
    "inch_units": (
        "inch is no length unit",
        5,
        "unknown length unit 'inch'",
        robot({5: "units: {length: inch, angle: deg}"}),
    ),
    "rate_zero": ("controller rate 0", 25, "expected a number >= 1", robot({25: "controller: {rate_hz: 0}"})),
    "version_2": ("robot format version 2", 3, "version: expected 1", robot({3: "version: 2"})),
    "cone_zero": ("zero cone half-angle", 20, "cone half-angle", robot({20: "  universal_cone: 0"})),
    "not_a_mapping": ("a list instead of the robot mapping", 3, "expected a mapping", "- version: 1\n- name: bad"),
    # --- the gate's policy (issue 11) ---
    "threshold_metres_in_mm_file": (
        "a robot in mm with the thresholds copied from the metre file (0.029 mm = 29 um)",
        27,
        "implausibly small for a robot with 400 mm rods",
        robot(
            {
                5: "units: {length: mm, angle: deg}",
                8: "    base_radius: 200",
                9: "    base_pair_spacing: 100",
                10: "    platform_radius: 100",
                11: "    platform_pair_spacing: 100",
                14: "  arm_length: 300",
                15: "  rod_length: 400",
                17: "home: [0, 0, 400, 0, 0, 0]",
            }
        ),
    ),
    "threshold_tiny": (
        "a stop threshold of 1 um (below 1/1000 of the rod length)",
        27,
        "expected at least 0.0004 m",
        robot({27: "  stop_threshold: 0.000001"}),
    ),
    "threshold_mm_in_metre_file": (
        "a metre robot with thresholds written in mm (29 m)",
        27,
        "implausibly large for a robot with 0.4 m rods",
        robot({27: "  stop_threshold: 29", 28: "  release_threshold: 31"}),
    ),
    "lock_all_six": (
        "escape locks on all six axes",
        29,
        "all six axes locked",
        robot({28: "  release_threshold: 0.031\n  escape: {lock: [x, y, z, roll, pitch, yaw]}"}),
    ),
    "lock_twice": (
        "an escape lock listed twice",
        29,
        "axis 'z' listed twice",
        robot({28: "  release_threshold: 0.031\n  escape: {lock: [z, z]}"}),
    ),
    "stops_unknown": (
        "controller.stops lists an unknown model",
        25,
        "unknown stop model 'fastest'",
        robot({25: "controller: {rate_hz: 1000, stops: [fastest]}"}),
    ),
    "reaction_negative": (
        "a negative reaction time",
        29,
        "expected a number >= 0",
        robot({28: "  release_threshold: 0.031\n  reaction_time_s: -0.001"}),
    ),
    "reaction_in_ms": (
        "a reaction time written in milliseconds (20 s)",
        29,
        "expected a number <= 1",
        robot({28: "  release_threshold: 0.031\n  reaction_time_s: 20"}),
    ),
    "motion_limit_absurd": (
        "a velocity limit of 1e300 deg/s (0.1.0: OverflowError in timing/linear.py)",
        23,
        "actuators.motion.velocity: 1e+300 deg/s^1 is absurd",
        robot({23: "  motion: {velocity: 1.0e+300, acceleration: 1800, jerk: 60000}"}),
    ),
    "yaml11_octal_rate": (
        "controller rate 01750: YAML 1.1 reads octal 1000",
        25,
        "'01750' is 1000 in YAML 1.1 (octal)",
        robot({25: "controller: {rate_hz: 01750}"}),
    ),
    "unknown_tag": (
        "a local tag on a length (0.1.0 ignored it)",
        14,
        "unknown tag '!mm', expected no tag",
        robot({14: "  arm_length: !mm 0.3"}),
    ),
}
for name, (what, line, frag, body) in RB.items():
    if line is None and frag is None:
        (root / "robots" / f"{name}.yaml").write_text(f"# {what}\n# expect: valid\n{body}\n", encoding="utf-8")
        continue
    write("robots", name, what, line, frag, body, "yaml")
