"""A controller period that a joint move shares with the next (or previous) moving step is cut at
the step boundary and proven part by part (certification._shared_periods): no false
`uncertified` there, and the bound stays below the dense minimum (50x the controller rate)."""

from __future__ import annotations

import textwrap

import numpy as np

from hexa_check.certification import certify_path
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.timing.joint import JointPath
from hexa_check.trajectory.loader import parse_trajectory
from hexa_check.yaml_source import load_yaml_text

ROBOT = load_robot("hexa")
SEGMENTS = """\
- ptp: {to: [30, 20, 450, 0, 0, 10], speed: 0.37}
- linear: {to: [0, 0, 430, 0, 0, 0], speed: 150}
- ptp: {to: [-20, 10, 440, 5, 0, 0], speed: 0.41}
"""


def test_joint_move_sharing_a_period_with_a_moving_step_is_certified() -> None:
    text = "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 420, 0, 0, 0]\nsegments:\n"
    trajectory = parse_trajectory(
        load_yaml_text(text + textwrap.indent(SEGMENTS, "  "), "p.yaml", "trajectory file"), "p.yaml"
    )
    samples = sample_trajectory(ROBOT, trajectory)
    ends = [p.start_s + p.duration_s for p in samples.pieces[:-1]]
    shared = [int(np.searchsorted(samples.times, e)) - 1 for e in ends]
    # the reference: both step boundaries fall inside a period (not on a sample)
    assert all(samples.times[k] < e < samples.times[k + 1] for k, e in zip(shared, ends, strict=True))
    assert isinstance(samples.pieces[0].path, JointPath) and isinstance(samples.pieces[2].path, JointPath)
    certificate = certify_path(samples, ROBOT.stop_threshold_m)
    assert np.isfinite(certificate.index_bound[shared]).all()  # was -inf: fail closed, `uncertified`
    assert not certificate.uncertified.any()
    assert (certificate.cone_bound[shared] >= 0).all() and (certificate.joint_bound[shared] >= 0).all()
    dense = sample_trajectory(ROBOT, trajectory, samples.rate_hz * 50)
    which = np.clip(np.searchsorted(samples.times, dense.times, side="right") - 1, 0, samples.times.size - 2)
    low = np.full(samples.times.size - 1, np.inf)
    np.minimum.at(low, which, dense.index)
    assert (certificate.index_bound <= low + 1e-12).all()
    assert (low[shared] - certificate.index_bound[shared] < 1e-4).all()  # and not loose there
