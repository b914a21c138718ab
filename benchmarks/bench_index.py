"""Index throughput on one core against the literal per-sample M^-1 D form, per architecture, plus peak memory.

Run with ``make bench``. Every figure is measured in this run; ratios compare two timings
taken here, on this machine.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")
os.environ["HEXA_CHECK_THREADS"] = "1"  # the figures are per core

import resource
import subprocess
import sys
import time

import numpy as np

import hexa_check
from hexa_check.index.literal import literal_lambdas
from hexa_check.index.measure import index_detail, index_with_status


def random_poses(n: int, seed: int = 7) -> np.ndarray:
    """Poses around the workspace centre [m, rad], shape (n, 6)."""
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(-0.1, 0.1, (n, 2)), rng.uniform(0.3, 0.55, n), rng.uniform(-0.4, 0.4, (n, 3))])


def best_of(fn, repeats: int) -> float:  # type: ignore[no-untyped-def]
    """Smallest wall time of ``repeats`` calls [s]."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def help_time() -> float:
    """Best wall time of ``hexa-check --help`` over five runs [s]."""
    exe = os.path.join(os.path.dirname(sys.executable), "hexa-check")
    times = []
    for _ in range(5):
        start = time.perf_counter()
        subprocess.run([exe, "--help"], check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return min(times)


def architecture_figures(name: str, poses: np.ndarray) -> tuple[float, float, float]:
    """Seconds per pose on robot ``name``: I alone, I with gradient, the literal M^-1 D form."""
    robot = hexa_check.load_robot(name)
    index_with_status(robot, poses[:10])  # load the compiled kernels
    index_detail(robot, poses[:10])
    n = poses.shape[0]
    t_index = best_of(lambda: index_with_status(robot, poses), 3)
    t_grad = best_of(lambda: index_detail(robot, poses, gradient=True), 3)
    n_lit = 3000
    t_lit = best_of(lambda: [literal_lambdas(robot, p) for p in poses[:n_lit]], 1)
    return t_index / n, t_grad / n, t_lit / n_lit


#: robot -> offset of the random poses from the Hexa's workspace centre [m, rad] (the hexapod's home is 0.1 m higher)
ARCHITECTURES = {"hexa": ("6-RUS", 0.0), "hexapod": ("6-UPS", 0.1), "linear_hexa": ("6-PUS", 0.1)}


def main() -> None:
    n = 1_000_000
    print("hexa-check index benchmark (one core)")
    for name, (architecture, dz) in ARCHITECTURES.items():
        poses = random_poses(n)
        poses[:, 2] += dz
        per_index, per_grad, per_lit = architecture_figures(name, poses)
        print(f"{architecture} ({name})")
        rate, ns = 1 / per_index / 1e6, per_index * 1e9
        print(f"  I alone          {rate:6.2f} M poses/s   ({ns:6.0f} ns/pose)   target >= 3 M/s")
        rate, ns = 1 / per_grad / 1e6, per_grad * 1e9
        print(f"  I with gradient  {rate:6.2f} M poses/s   ({ns:6.0f} ns/pose)   target >= 1 M/s")
        print(f"  literal M^-1 D   {1 / per_lit / 1e3:6.2f} k poses/s   ({per_lit * 1e6:6.1f} us/pose, 3000 poses)")
        print(f"  ratio I / literal          {per_lit / per_index:7.0f}x   target >= 300x")
        print(f"  ratio I+grad / literal     {per_lit / per_grad:7.0f}x")
    peak_mib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"  peak RSS                   {peak_mib:7.0f} MiB ({n} poses)")
    print(f"  hexa-check --help          {help_time() * 1e3:7.0f} ms    target < 300 ms")


if __name__ == "__main__":
    main()
