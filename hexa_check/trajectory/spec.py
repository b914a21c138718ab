"""The trajectory file format, version 1: keys, enums and bounds in one place.

The loader (``loader.py``, ``samples.py``) and the JSON Schema (``schema.py``) both read these
constants, so the two cannot drift apart; ``tests/test_trajectory_loader.py`` checks that they
agree. Plain Python only (no numpy): the schema is cheap to build.
"""

from __future__ import annotations

from hexa_check.robot.model import POSE_AXES
from hexa_check.units import ANGLE_UNITS_RAD, LENGTH_UNITS_M
from hexa_check.vocabulary import STOP_MODELS as STOP_MODELS  # the one list

FORMAT_VERSION = 1

TOP_REQUIRED = ("version", "robot", "units", "start", "segments")
TOP_OPTIONAL = ("name", "description", "rate", "stop_model", "lock", "margin", "tool", "$schema")  #: $schema: editors

LENGTH_UNITS = tuple(LENGTH_UNITS_M)  #: m, mm, cm
ANGLE_UNITS = tuple(ANGLE_UNITS_RAD)  #: rad, deg
AXES = POSE_AXES  #: x y z roll pitch yaw
LENGTH_AXES = AXES[:3]

SEGMENT_KINDS = ("linear", "dwell", "samples", "joint", "ptp", "circular", "ros")
LINEAR_KEYS = ("to", "speed", "duration", "angular_speed", "free", "name", "blend")
DWELL_KEYS = ("duration", "name")
SAMPLES_KEYS = ("times", "poses", "file", "name")
JOINT_KEYS = ("to", "speed", "angular_speed", "duration", "name")  #: ``joint``: to = joint angles
PTP_KEYS = JOINT_KEYS  #: ``ptp``: to = a pose, reached by a joint move
ROS_KEYS = ("file", "name")  #: ``ros``: a ROS 2 trajectory YAML file, read as a samples step (trajectory/ros.py)
CIRCULAR_KEYS = ("via", "to", "speed", "duration", "angular_speed", "name")  #: ``circular``: an arc through via
#: Keys of version 1 drafts that are rejected with an explanation instead of "unknown key".
UNSUPPORTED_KINDS = {
    "via": "'via' moves are not supported in trajectory format 1; write one 'linear' item per "
    "via point (with 'blend' for a rounded corner)",
}

RATE_MIN_HZ = 1.0
RATE_MAX_HZ = 100_000.0
MAX_DURATION_S = 86_400.0  #: one day: any dwell, move or sample time beyond this is a typo
MIN_SAMPLES = 2

#: Two poses are "the same" when no component differs by more than this [m] / [rad].
SAME_POSE_TOL_M = 1e-6
SAME_POSE_TOL_RAD = 1e-6

CSV_COLUMNS = ("t", *AXES)
CSV_HEADER = ",".join(CSV_COLUMNS)
QUATERNION_COLUMNS = ("t", "x", "y", "z", "qw", "qx", "qy", "qz")  #: the quaternion form of a samples CSV
QUATERNION_HEADER = ",".join(QUATERNION_COLUMNS)

#: Unit mix-up heuristic (see ``loader._check_unit_hints``): with units.length mm or cm, a start
#: z below this [m] while every position value in the file is below ``TINY_POSITION`` (file
#: units) means the poses were written in metres. With units.length m, a start z above
#: ``HUGE_START_Z_M`` means they were written in millimetres.
TINY_START_Z_M = 0.005
TINY_POSITION = 2.0
HUGE_START_Z_M = 10.0
