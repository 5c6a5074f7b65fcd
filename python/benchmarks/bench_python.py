"""The Python package's speed figures (docs/python.md), measured in one run:

1. Problem.evaluate on 64 `step` rows, per candidate, against quadtune-bench's BM_StepBatch/64
   (the C++ batch objective on the same 64 points; target at most 1.15x);
2. the call overhead of p(x) on sphere:2, the objective's nanoseconds included (target at most
   5 us);
3. a python: SciPy DE cell on `step` at budget 2000: its evaluations per second against a cmaes
   cell's, both as `quadtune tune` runs them (the record's evaluations / wall_s).

    PYTHONPATH=build/python python3 python/benchmarks/bench_python.py --build build
"""

import argparse
import json
import pathlib
import subprocess
import sys
import time

import numpy as np


def paper_points(count):
    """benchmarks/quadtune_bench.cpp's scaled_paper_points: the paper's gains scaled by
    0.9 + 0.2 i / count."""
    import quadtune

    paper = np.array(quadtune.simulate("step")["gains"])
    return np.array([paper * (0.9 + 0.2 * i / count) for i in range(count)])


def cpp_batch_seconds_per_candidate(build):
    """BM_StepBatch/64's CPU and wall time per candidate."""
    output = subprocess.run(
        [str(build / "quadtune-bench"), "--benchmark_filter=^BM_StepBatch/64$",
         "--benchmark_format=json", "--benchmark_min_time=1"],
        capture_output=True, text=True, check=True).stdout
    (run,) = json.loads(output)["benchmarks"]
    assert run["time_unit"] == "ms"
    return run["cpu_time"] * 1e-3 / 64, run["real_time"] * 1e-3 / 64


def seconds_per_call(call, minimum_seconds, calls_per_check=1):
    """This thread's CPU time and the wall time per call, as Google Benchmark measures them (CPU
    time is what a loaded machine distorts least); the clocks are read every `calls_per_check`
    calls, so that reading them costs nothing measurable."""
    calls, cpu, wall = 0, time.thread_time(), time.perf_counter()
    while True:
        for _ in range(calls_per_check):
            call()
        calls += calls_per_check
        if time.thread_time() - cpu >= minimum_seconds:
            return (time.thread_time() - cpu) / calls, (time.perf_counter() - wall) / calls


def best_of_rounds(rounds, *measures):
    """Each measure's (CPU, wall) pair, the least of `rounds` rounds that take the measures in
    turn, so that a moment of load elsewhere touches both sides of a ratio alike."""
    best = [None] * len(measures)
    for _ in range(rounds):
        for i, measure in enumerate(measures):
            now = measure()
            best[i] = now if best[i] is None else tuple(map(min, best[i], now))
    return best


def cell_wall_s(build, optimizer, budget):
    record = json.loads(subprocess.run(
        [str(build / "quadtune"), "tune", "--optimizer", optimizer, "--problem", "step",
         "--budget", str(budget), "--seed", "1", "--json"],
        capture_output=True, text=True, check=True).stdout)
    assert record["evaluations"] == budget
    return record["wall_s"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=pathlib.Path, default=pathlib.Path("build"))
    build = parser.parse_args().build
    import quadtune

    step = quadtune.Problem("step")
    X = paper_points(64)
    (cpp_cpu, cpp_wall), (cpu, wall) = best_of_rounds(
        3, lambda: cpp_batch_seconds_per_candidate(build),
        lambda: tuple(t / len(X) for t in seconds_per_call(lambda: step.evaluate(X), 1.0)))
    print(f"evaluate, 64 step rows, per candidate: CPU {cpu * 1e3:.4f} ms against "
          f"BM_StepBatch/64's {cpp_cpu * 1e3:.4f} ms, {cpu / cpp_cpu:.3f}x (target at most "
          f"1.15x); wall {wall * 1e3:.4f} ms against {cpp_wall * 1e3:.4f} ms, "
          f"{wall / cpp_wall:.3f}x")

    sphere = quadtune.Problem("sphere:2")
    x = np.array([0.5, -0.25])
    ((cpu, wall),) = best_of_rounds(3, lambda: seconds_per_call(lambda: sphere(x), 0.5, 1000))
    print(f"p(x) on sphere:2, per call, the objective included: CPU {cpu * 1e6:.2f} us, wall "
          f"{wall * 1e6:.2f} us (target at most 5 us)")

    de_name = "python:quadtune.examples.scipy_de:optimize"
    de, cmaes = cell_wall_s(build, de_name, 2000), cell_wall_s(build, "cmaes", 2000)
    start = cell_wall_s(build, de_name, 1)  # the process's start and imports, and one point
    print(f"step, budget 2000, `quadtune tune` (the record's evaluations / wall_s): {de_name} "
          f"{2000 / de:.0f} evaluations/s ({de:.2f} s), cmaes {2000 / cmaes:.0f} evaluations/s "
          f"({cmaes:.2f} s): {cmaes / de:.2f}x cmaes's rate; without its process's start "
          f"({start:.2f} s, from a budget-1 run), {1999 / (de - start):.0f} evaluations/s, "
          f"{1999 / (de - start) / (2000 / cmaes):.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
