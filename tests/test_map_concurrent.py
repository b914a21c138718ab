"""hexa_check.kinematics.threads.map_concurrent: the stop models' checks on threads of their own
give what they give one after the other, in order; an error in one is raised."""

from __future__ import annotations

import threading
from pathlib import Path

import numpy as np
import pytest

from hexa_check.kinematics.threads import map_concurrent

ROOT = Path(__file__).resolve().parents[1]


def test_results_come_in_order_from_threads_of_their_own(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HEXA_CHECK_THREADS", "2")
    together = threading.Barrier(3, timeout=10)  # passes only when all three items run at once

    def item(x: int) -> tuple[int, str]:
        together.wait()
        return x, threading.current_thread().name

    names = map_concurrent(item, [3, 1, 2])
    assert [x for x, _ in names] == [3, 1, 2]
    assert len({n for _, n in names}) == 3 and threading.current_thread().name not in {n for _, n in names}
    monkeypatch.setenv("HEXA_CHECK_THREADS", "1")  # one core: on the calling thread
    assert {n for _, n in map_concurrent(lambda x: (x, threading.current_thread().name), [1, 2])} == {
        threading.current_thread().name
    }


def test_an_error_in_one_item_is_raised(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HEXA_CHECK_THREADS", "2")

    def check(x: int) -> int:
        if x == 2:
            raise ValueError("model 2 failed")
        return x

    with pytest.raises(ValueError, match="model 2 failed"):
        map_concurrent(check, [1, 2, 3])


def test_both_stop_models_at_once_equal_one_after_the_other(monkeypatch: pytest.MonkeyPatch) -> None:
    """validate's check with hexa's two declared models (path, independent) on two threads gives
    the one-thread run's findings, margin and per-sample stops."""
    from hexa_check.check import validate_trajectory
    from hexa_check.robot.loader import load_robot
    from hexa_check.trajectory import load_trajectory

    robot = load_robot("hexa")
    trajectory = load_trajectory(ROOT / "trajectories" / "braking_fast_approach.yaml")
    import hexa_check.check as check_module

    runs = []
    for threads in ("1", "2"):
        monkeypatch.setenv("HEXA_CHECK_THREADS", threads)
        runs.append(validate_trajectory(robot, trajectory))
    one, two = runs
    # a long programme checks its models one after the other (the memory peak): the same results
    import hexa_check.kinematics.threads as threads_module

    def not_at_once(*_: object) -> None:
        raise AssertionError("the models of a long programme are checked at once")

    monkeypatch.setattr(check_module, "OVERLAP_SAMPLES", 0)
    monkeypatch.setattr(threads_module, "map_concurrent", not_at_once)
    after = validate_trajectory(robot, trajectory)
    assert [(f.cause, f.start_s, f.end_s) for f in after.findings] == [
        (f.cause, f.start_s, f.end_s) for f in two.findings
    ]
    assert len(one.findings) >= 1  # an unsafe programme: findings to compare
    assert [(f.cause, f.start_s, f.end_s, f.stop_models) for f in one.findings] == [
        (f.cause, f.start_s, f.end_s, f.stop_models) for f in two.findings
    ]
    assert one.status == two.status
    assert one.certified_margin_m == two.certified_margin_m
    assert one.braking is not None and two.braking is not None
    for name in ("reason", "index_min", "index_bound", "end_poses", "duration_s"):
        np.testing.assert_array_equal(getattr(one.braking, name), getattr(two.braking, name), err_msg=name)


def test_at_most_at_once_items_run_together(monkeypatch: pytest.MonkeyPatch) -> None:
    """``at_once`` bounds the items in flight (the stop checks' chunks: their working memory)."""
    monkeypatch.setenv("HEXA_CHECK_THREADS", "2")
    lock, running, most = threading.Lock(), [0], [0]
    pair = threading.Barrier(2, timeout=10)  # the first two items meet: two do run at once

    def item(x: int) -> int:
        with lock:
            running[0] += 1
            most[0] = max(most[0], running[0])
        if x < 2:
            pair.wait()
        with lock:
            running[0] -= 1
        return x * x

    assert map_concurrent(item, list(range(7)), at_once=2) == [x * x for x in range(7)]
    assert most[0] == 2


def test_braking_chunks_on_threads_equal_one_after_the_other(monkeypatch: pytest.MonkeyPatch) -> None:
    """check_braking's chunks on two threads give, array by array and bit for bit, what one
    thread gives chunk after chunk (an unsafe fast approach: followed stops, findings, proofs)."""
    import dataclasses

    import hexa_check.braking.check as braking_check
    from hexa_check.robot.loader import load_robot
    from hexa_check.sampling import sample_trajectory
    from hexa_check.trajectory import load_trajectory

    samples = sample_trajectory(
        load_robot("hexa"), load_trajectory(ROOT / "trajectories" / "braking_fast_approach.yaml")
    )
    monkeypatch.setattr(braking_check, "CHUNK_SAMPLES", 97)  # many chunks, of an odd size
    runs = []
    for threads in ("1", "2"):
        monkeypatch.setenv("HEXA_CHECK_THREADS", threads)
        runs.append(braking_check.check_braking(samples))
    one, two = runs
    assert samples.times.size > 10 * 97
    assert (one.reason != braking_check.STOP_CLEAR).any() and one.evaluated.any()  # not vacuous
    for field in dataclasses.fields(one):
        a, b = getattr(one, field.name), getattr(two, field.name)
        if isinstance(a, np.ndarray):
            np.testing.assert_array_equal(a, b, err_msg=field.name)
        else:
            assert a == b, field.name
