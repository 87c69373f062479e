#!/usr/bin/env python3
"""Speed of the Python module against the C++ posture pipeline, measured in one run.

    cmake -S . -B build -DMRMS_BUILD_BENCHMARKS=ON && cmake --build build -j2 --target metrics_benchmark mrms_python
    PYTHONPATH=build/python python3 tests/benchmarks/python_metrics_benchmark.py --cpp build/bin/metrics_benchmark

Interleaves, for each repetition: the C++ BM_PosturePipeline (Google Benchmark, one
thread, the same 256 random postures of seed 7 style), a single robot.metrics(q) call
from Python (per-call time over a loop), and robot.metrics_batch over 200,000 postures on
2 threads (postures/s). Prints the medians and the Python/C++ ratio of each repetition:
read the ratio, the machine's speed drifts between minutes. Not a test: nothing asserted.
"""

import argparse
import json
import statistics
import subprocess
import time

import numpy as np

import mrms


def cpp_pipeline_ns(binary):
    out = subprocess.run([binary, "--benchmark_filter=^BM_PosturePipeline$", "--benchmark_format=json",
                          "--benchmark_min_time=0.5"], check=True, capture_output=True, text=True).stdout
    b = json.loads(out)["benchmarks"][0]
    assert b["time_unit"] == "ns", b["time_unit"]
    return b["real_time"]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cpp", required=True, help="metrics_benchmark binary")
    p.add_argument("--repetitions", type=int, default=5)
    p.add_argument("--batch", type=int, default=200_000, help="postures per metrics_batch call")
    p.add_argument("--threads", type=int, default=2)
    a = p.parse_args()

    robot = mrms.Robot.from_urdf()
    rng = np.random.default_rng(7)
    lim = robot.joint_limits
    pool = lim[:, 0] + (lim[:, 1] - lim[:, 0]) * rng.random((256, 7))
    singles = [np.ascontiguousarray(q) for q in pool]
    Q = lim[:, 0] + (lim[:, 1] - lim[:, 0]) * rng.random((a.batch, 7))
    robot.metrics_batch(Q[:1000], threads=a.threads)  # warm-up

    cpp, py, ratio, rate = [], [], [], []
    calls = 100_000
    metrics = robot.metrics
    for rep in range(a.repetitions):
        cpp.append(cpp_pipeline_ns(a.cpp))
        t0 = time.perf_counter()
        for i in range(calls):
            metrics(singles[i & 255])
        py.append((time.perf_counter() - t0) / calls * 1e9)
        ratio.append(py[-1] / cpp[-1])
        t0 = time.perf_counter()
        robot.metrics_batch(Q, threads=a.threads)
        rate.append(a.batch / (time.perf_counter() - t0))
        print(f"rep {rep + 1}: C++ pipeline {cpp[-1]:.0f} ns, Python robot.metrics(q) {py[-1]:.0f} ns "
              f"(ratio {ratio[-1]:.2f}), metrics_batch {rate[-1]:,.0f} postures/s on {a.threads} threads", flush=True)
    print(f"median: C++ {statistics.median(cpp):.0f} ns, Python single {statistics.median(py):.0f} ns, "
          f"ratio {statistics.median(ratio):.2f} (range {min(ratio):.2f}-{max(ratio):.2f}); "
          f"metrics_batch {statistics.median(rate):,.0f} postures/s (range {min(rate):,.0f}-{max(rate):,.0f})")


if __name__ == "__main__":
    main()
