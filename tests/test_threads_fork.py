"""Row kernels in a forked process (``validate -j`` forks its workers) after the parent has
used its thread pool: the child must not wait for threads it did not inherit."""

from __future__ import annotations

import multiprocessing
import time

import numpy as np
import pytest

from hexa_check.kinematics import threads


def _double(values: np.ndarray, out: np.ndarray) -> None:
    out[:] = 2.0 * values


def _slow_double(values: np.ndarray, out: np.ndarray) -> None:
    time.sleep(0.2)  # both chunks at once: the pool starts both of its threads
    out[:] = 2.0 * values


def _child_runs_rows() -> None:
    values = np.arange(200.0)
    out = np.zeros(200)
    threads.run_rows(_double, (values,), (), (out,), min_rows=10)
    raise SystemExit(0 if np.array_equal(out, 2.0 * values) else 3)


def test_a_forked_child_runs_row_kernels_after_the_parent_used_the_pool(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HEXA_CHECK_THREADS", "2")
    values, out = np.arange(200.0), np.zeros(200)
    threads.run_rows(_slow_double, (values,), (), (out,), min_rows=10)  # the parent's pool: two idle threads
    assert np.array_equal(out, 2.0 * values)
    child = multiprocessing.get_context("fork").Process(target=_child_runs_rows)
    child.start()
    child.join(timeout=60)
    hung = child.is_alive()
    if hung:
        child.kill()
        child.join()
    assert not hung, "the forked child waited for the parent's pool threads"
    assert child.exitcode == 0
