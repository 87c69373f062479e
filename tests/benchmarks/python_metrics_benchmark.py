#!/usr/bin/env python3
"""Speed of the Python module against the C++ posture pipeline, measured in one run.

    cmake -S . -B build -DMRMS_BUILD_BENCHMARKS=ON && cmake --build build -j2 --target metrics_benchmark mrms_python
    PYTHONPATH=build/python python3 tests/benchmarks/python_metrics_benchmark.py --cpp build/bin/metrics_benchmark

Interleaves, for each repetition: the C++ BM_PosturePipeline (Google Benchmark, one
thread, 256 random postures), a single robot.metrics(q) call from Python (per-call time
over a loop of 10^5 calls on 256 random postures), robot.metrics_batch over 200,000
postures on 1 thread (its time per posture against the C++ pipeline's: the batch's own
overhead) and on 2 threads (postures/s). Prints the medians and the Python/C++ ratio of each repetition:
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
    return b["real_time"], b["cpu_time"]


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

    cpp, py, ratio, cpu_ratio, rate, cpu_rate, batch1 = [], [], [], [], [], [], []
    calls = 100_000
    metrics = robot.metrics
    for rep in range(a.repetitions):
        cpp_real, cpp_cpu = cpp_pipeline_ns(a.cpp)
        cpp.append(cpp_real)
        t0, c0 = time.perf_counter(), time.process_time()
        for i in range(calls):
            metrics(singles[i & 255])
        py.append((time.perf_counter() - t0) / calls * 1e9)
        cpu_ratio.append((time.process_time() - c0) / calls * 1e9 / cpp_cpu)
        ratio.append(py[-1] / cpp[-1])
        t0 = time.perf_counter()
        robot.metrics_batch(Q, threads=1)
        batch1.append((time.perf_counter() - t0) / a.batch * 1e9 / cpp[-1])
        t0, c0 = time.perf_counter(), time.process_time()
        robot.metrics_batch(Q, threads=a.threads)
        rate.append(a.batch / (time.perf_counter() - t0))
        # postures per CPU-second of all threads, times the thread count: the rate with
        # the cores to itself (the wall rate on a machine shared with other jobs is lower)
        cpu_rate.append(a.threads * a.batch / (time.process_time() - c0))
        print(f"rep {rep + 1}: C++ pipeline {cpp[-1]:.0f} ns, Python robot.metrics(q) {py[-1]:.0f} ns "
              f"(ratio {ratio[-1]:.2f}, CPU-time ratio {cpu_ratio[-1]:.2f}), metrics_batch on 1 thread {batch1[-1]:.2f} x the C++ pipeline per posture, "
              f"{rate[-1]:,.0f} postures/s on {a.threads} threads (CPU-time rate {cpu_rate[-1]:,.0f})", flush=True)
    print(f"median: C++ {statistics.median(cpp):.0f} ns, Python single {statistics.median(py):.0f} ns, "
          f"ratio {statistics.median(ratio):.2f} (range {min(ratio):.2f}-{max(ratio):.2f}), "
          f"CPU-time ratio {statistics.median(cpu_ratio):.2f} (range {min(cpu_ratio):.2f}-{max(cpu_ratio):.2f}); "
          f"metrics_batch 1 thread {statistics.median(batch1):.2f} x C++ per posture; "
          f"{a.threads} threads {statistics.median(rate):,.0f} postures/s (range {min(rate):,.0f}-{max(rate):,.0f}), "
          f"CPU-time rate {statistics.median(cpu_rate):,.0f} postures/s")


if __name__ == "__main__":
    main()
