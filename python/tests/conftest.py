"""Shared pieces of the quadtune Python tests (CTest runs them with PYTHONPATH=build/python and
QUADTUNE_CLI naming the built tool; see python/CMakeLists.txt)."""

import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

CELLS = pathlib.Path(__file__).parent / "cells"  # optimizer modules of the tests' own


def cli_path():
    path = os.environ.get("QUADTUNE_CLI")
    if not path:
        pytest.skip("QUADTUNE_CLI (the built quadtune tool) is not set; run through ctest")
    return path


def run_cli(*args, check=True, extra_path=None):
    """Runs `quadtune ARGS...` and returns the CompletedProcess (text)."""
    env = dict(os.environ)
    if extra_path:
        env["PYTHONPATH"] = os.pathsep.join([str(extra_path), env.get("PYTHONPATH", "")])
    result = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True,
                            env=env, timeout=240)
    if check and result.returncode != 0:
        raise AssertionError(f"quadtune {' '.join(map(str, args))} exited with "
                             f"{result.returncode}:\n{result.stderr}")
    return result


def tune_record(*args, **kwargs):
    return json.loads(run_cli("tune", *args, "--json", **kwargs).stdout)


def cli_error_line(*args):
    """The one line `quadtune ARGS...` prints on stderr for bad input, without "quadtune: "."""
    result = run_cli(*args, check=False)
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0].removeprefix("quadtune: ")


def gains_text(x):
    return ",".join(repr(float(v)) for v in x)


@pytest.fixture
def work_dir(tmp_path):
    return tmp_path


def random_points(problem, count, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(problem.lower, problem.upper, size=(count, problem.dimension))


def paper_points(count):
    """The paper's gains scaled by 0.9 + 0.2 i / count (benchmarks/quadtune_bench.cpp's points), all
    stable on step."""
    import quadtune

    paper = np.array(quadtune.simulate("step")["gains"])
    return np.array([paper * (0.9 + 0.2 * i / count) for i in range(count)])
