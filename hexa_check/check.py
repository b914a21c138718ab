"""The check itself, pure: sample -> index -> braking -> certificate -> findings -> verdict.

No file is read or written here and nothing is proposed: the caller
(:mod:`hexa_check.pipeline`) loads the files, and attaches escapes and proposals afterwards.
Where each stage lives: sampling and the index in :mod:`hexa_check.sampling`, a stop from
every sample in :mod:`hexa_check.braking.check` (``path``: :mod:`hexa_check.braking.path_check`),
the proven bounds between samples in :mod:`hexa_check.certification`, the unsafe segments in
:mod:`hexa_check.findings`; the verdict is :func:`hexa_check.results.checked_result`'s.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import TYPE_CHECKING, Any

from hexa_check.options import ValidationOptions
from hexa_check.results import CAUSES, Cause, Finding, TrajectoryResult, checked_result

if TYPE_CHECKING:
    from hexa_check.braking.result import BrakingResult
    from hexa_check.policy import Policy
    from hexa_check.robot.model import Robot
    from hexa_check.sampling import SampledTrajectory
    from hexa_check.trajectory.model import Trajectory


def validate_trajectory(
    robot: Robot, trajectory: Trajectory, options: ValidationOptions | None = None
) -> TrajectoryResult:
    """Sample ``trajectory`` for ``robot``, check braking from every sample, find unsafe segments.

    The policy (:func:`hexa_check.policy.resolve_policy`) sets the rate, the thresholds, the
    stop models (each checked; a sample is unsafe if any model's stop fails) and the reaction
    time (:func:`hexa_check.braking.reaction.with_reaction`).
    """
    from hexa_check.policy import policy_robot, resolve_policy
    from hexa_check.sampling import sample_trajectory

    options = options or ValidationOptions()
    policy = resolve_policy(robot, trajectory, options)
    robot = policy_robot(robot, policy)
    start = time.perf_counter()
    samples = sample_trajectory(robot, trajectory, policy.rate_hz)
    return check_samples(samples, policy, seconds={"sample": time.perf_counter() - start})


#: programmes up to this many samples check their stop models at once, on threads of their own
#: (10-minute benchmark, 604k samples, cold: 9.2-9.4 s against 10.8-11.1 s one after the other,
#: but 872 MiB peak against 666-679 MiB: each model's per-sample stops and working memory at once)
OVERLAP_SAMPLES = 200_000


def check_samples(
    samples: SampledTrajectory,
    policy: Policy,
    *,
    seconds: dict[str, float] | None = None,
    more_findings: Sequence[Finding] = (),
    adjust: Callable[[Finding], Finding] | None = None,
    **details: Any,
) -> TrajectoryResult:
    """The check of an already sampled trajectory under ``policy``: braking from every sample for
    each of the policy's stop models (reaction time applied), the certificate between samples
    (:func:`hexa_check.certification.certify_path`), the findings and the verdict.

    ``validate`` samples a programme and calls this; ``replay`` calls it with a joint log's
    samples (:func:`hexa_check.replay.samples_from_log`). ``samples.robot`` carries the policy's
    thresholds (:func:`hexa_check.policy.policy_robot`). ``more_findings``: findings the caller
    computed from the same samples (torques, the log's own checks), counted in the verdict;
    ``adjust``: applied to each finding of the check itself; ``details``: further
    :class:`TrajectoryResult` fields (``kind``, ``torques``, ...).
    """
    from hexa_check.braking.check import check_braking
    from hexa_check.braking.combine import combine_stops, failing_models, verdicts
    from hexa_check.braking.reaction import with_reaction
    from hexa_check.certification import certified_margin, certify_path, is_certified
    from hexa_check.findings import find_segments
    from hexa_check.kinematics.threads import map_concurrent

    robot = samples.robot
    clock = [time.perf_counter()]
    threshold = policy.threshold_m

    def stops_of(model: str) -> BrakingResult:
        tripped = with_reaction(
            check_braking(samples, model, exhaustive=policy.exhaustive),
            samples,
            threshold,
            policy.reaction_samples,
            consume=True,  # the stops from each sample are not kept: only those the trips begin
        )
        return replace(tripped, end_joints=None)  # read for the travel only (an (N, 6) array less)

    if samples.times.size <= OVERLAP_SAMPLES:  # the models' checks overlap on the second core
        per_model = map_concurrent(stops_of, policy.stop_models)
    else:  # one after the other: the peak holds one model's working memory
        per_model = [stops_of(model) for model in policy.stop_models]
    models = verdicts(per_model)  # the findings need each model's verdict only: its arrays go
    braking, _ = combine_stops(per_model, consume=True)
    del per_model
    clock.append(time.perf_counter())
    certificate = certify_path(samples, threshold)
    margin = certified_margin(certificate, braking.index_bound, threshold)
    clock.append(time.perf_counter())
    stop_causes = (Cause.BRAKING, Cause.UNCERTIFIED)  # findings of stops: name the models that fail
    found = [
        replace(f, stop_models=failing_models(models, f.start_sample, f.end_sample)) if f.cause in stop_causes else f
        for f in find_segments(samples, braking, threshold, certificate)
    ]
    if adjust is not None:
        found = [adjust(f) for f in found]
    findings = tuple(sorted([*found, *more_findings], key=lambda f: (f.start_s, CAUSES.index(f.cause))))
    return checked_result(
        samples.trajectory.file,
        samples.trajectory.name,
        robot,
        samples.times,
        samples.index,
        samples.rate_hz,
        threshold,
        findings,
        stop_model="+".join(policy.stop_models),
        stop_models=policy.stop_models,
        policy=policy,
        certified=is_certified(certificate, margin) and not findings,
        certified_margin_m=margin,
        seconds={**(seconds or {}), "braking": clock[1] - clock[0], "certify": clock[2] - clock[1]},
        sampled=samples,
        braking=braking,
        **details,
    )
