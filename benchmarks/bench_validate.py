"""End-to-end validation of a 10-minute programme at 1 kHz (600k samples), from a cold start.

Prints wall time and peak RSS of ``hexa-check validate`` run as a fresh process (the built-in
hexa declares both stop models, path and independent, and the cold run checks both), the cost
of braking-aware validation relative to sampling the index alone, and the path model's own
cost (measured in-process).
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from hexa_check.heap import tune_process_memory

tune_process_memory()  # as the command line does (before numpy is imported): the in-process figures match it
ROOT = Path(__file__).resolve().parents[1]
#: one pick-and-place cycle (mm/deg, about 4.6 s): the segments of the shipped example
CYCLE = yaml.safe_load((ROOT / "trajectories" / "pick_place_safe.yaml").read_text())["segments"]
TARGET_S = 600.0


def programme(path: Path) -> None:
    """Write the benchmark programme: pick-and-place cycles for TARGET_S seconds."""
    cycles = 131  # 131 x 4.61 s = 604 s
    doc = {
        "version": 1,
        "name": "bench_10min",
        "robot": "hexa",
        "units": {"length": "mm", "angle": "deg"},
        "start": [0, 0, 420, 0, 0, 0],
        "segments": CYCLE * cycles,
    }
    path.write_text(yaml.safe_dump(doc, sort_keys=False))


COLD_RUNS = 5  #: fresh processes timed; the machine's noise shows in the spread


def main() -> None:
    exe = os.path.join(os.path.dirname(sys.executable), "hexa-check")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench_10min.yaml"
        programme(path)
        walls, user, system = [], [], []
        for _ in range(COLD_RUNS):
            start, before = time.perf_counter(), resource.getrusage(resource.RUSAGE_CHILDREN)
            proc = subprocess.run(
                [exe, "validate", str(path), "--format", "json", "-o", str(Path(tmp) / "out.json")],
                capture_output=True,
                text=True,
            )
            walls.append(time.perf_counter() - start)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            user.append(after.ru_utime - before.ru_utime)
            system.append(after.ru_stime - before.ru_stime)
        peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
        import json

        report = json.loads((Path(tmp) / "out.json").read_text())["trajectories"][0]
        # in-process: sampling the index alone versus sampling plus braking (best of three)
        from hexa_check.braking.check import check_braking
        from hexa_check.robot.loader import load_robot
        from hexa_check.sampling import sample_trajectory
        from hexa_check.trajectory import load_trajectory

        robot = load_robot("hexa")
        trajectory = load_trajectory(path)
        from hexa_check.certification import certify_path

        sampling, braking_s, unsound_s, path_s = [], [], [], []
        for _ in range(3):
            t0 = time.perf_counter()
            samples = sample_trajectory(robot, trajectory)
            t1 = time.perf_counter()
            braking = check_braking(samples)
            certify_path(samples, robot.stop_threshold_m)
            t2 = time.perf_counter()
            check_braking(samples, _certify=False)  # 0.1.0's screen: no proof (internal switch)
            t3 = time.perf_counter()
            path_stops = check_braking(samples, "path")  # the second declared model of hexa
            t4 = time.perf_counter()
            sampling.append(t1 - t0)
            braking_s.append(t2 - t1)
            unsound_s.append(t3 - t2)
            path_s.append(t4 - t3)
    sample_s, brake_s, unsound, path_model = min(sampling), min(braking_s), min(unsound_s), min(path_s)
    walls.sort()
    print("hexa-check validate benchmark: 10-minute programme at 1 kHz")
    print(
        f"  programme          {report['duration_s']:.0f} s, {report['samples']} samples, "
        f"status {report['status']} (exit {proc.returncode})"
    )
    print(
        f"  cold-start wall    {walls[len(walls) // 2]:6.2f} s median of {COLD_RUNS} "
        f"(min {walls[0]:.2f}, max {walls[-1]:.2f})   target <= 3 s"
    )
    print(
        f"  CPU of a cold run  {sorted(user)[len(user) // 2]:6.2f} s user, {sorted(system)[len(system) // 2]:.2f} s "
        f"system (medians; system time is page faults mostly, hexa_check/heap.py)"
    )
    print(f"  peak RSS           {peak:6.0f} MiB      target <= 700 MiB both models (issue 13), 600 MiB (issue 10)")
    print(f"  sampling I alone   {sample_s:6.2f} s (warm, best of 3)")
    followed = int((braking.evaluated & (braking.duration_s > 0)).sum())
    print(
        f"  braking, certified {brake_s:6.2f} s (warm, best of 3; screen proofs, path bound), "
        f"{followed} stops followed cycle by cycle"
    )
    print(f"  braking, unproven  {unsound:6.2f} s (warm, best of 3; 0.1.0's screen, internal switch)")
    print(
        f"  certification cost {(sample_s + brake_s) / (sample_s + unsound):6.2f}x sampling + unproven braking, "
        f"certified margin {report.get('certified_margin_m', float('nan')) * 1e3:.2f} mm, "
        f"certified {report.get('certified')}"
    )
    print(f"  braking overhead   {(sample_s + brake_s) / sample_s:6.2f}x sampling alone   target <= 3x")
    path_followed = int((path_stops.evaluated & (path_stops.duration_s > 0)).sum())
    print(
        f"  path stop model    {path_model:6.2f} s (warm, best of 3), {path_followed} stops followed; "
        f"both models {(sample_s + brake_s + path_model) / (sample_s + brake_s):.2f}x independent alone "
        f"(the cold run checks both: robot {report.get('stop_models')})"
    )


if __name__ == "__main__":
    main()
