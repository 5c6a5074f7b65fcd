"""Optimizers that the cell tests (test_cells.py) name as python:cell_optimizers:FUNCTION, each
doing one thing a user's optimizer might."""

import os
import signal
import time

import numpy as np

import quadtune


def divide(problem, seed):
    """Evaluates five points, then fails."""
    problem.evaluate(np.tile(problem.start, (5, 1)))
    return 1 / 0


def segfault(problem, seed):
    problem(problem.start)
    os.kill(os.getpid(), signal.SIGSEGV)


def swallow(problem, seed):
    """Swallows every Exception around the objective, as some libraries do."""
    while True:
        try:
            problem.evaluate(np.tile(problem.start, (7, 1)))
        except Exception:
            pass


def stop_at_budget(problem, seed):
    """Catches the end of the budget itself and returns."""
    try:
        while True:
            problem(problem.start)
    except quadtune.BudgetExhausted as exhausted:
        assert exhausted.values.size == 0 and problem.remaining == 0


def early(problem, seed, scale=0.5, label=""):
    """Evaluates one point, set by the seed and `scale`, then returns before the budget is spent;
    fails unless the options arrive typed."""
    assert isinstance(scale, float) and label == "two words", (scale, label)
    fraction = (seed % 1000) / 1000 * scale
    problem(problem.lower + fraction * (problem.upper - problem.lower))


def outside(problem, seed):
    problem(problem.upper + 1.0)


def same_messages(problem, seed):
    """Refuses the bad points that quadtune.Problem refuses, with the same exception and message,
    counting none of them; then evaluates one good point."""
    local = quadtune.Problem(problem.name)
    d = problem.dimension
    bad = [("__call__", problem.upper + 1.0), ("__call__", np.full(d, np.nan)),
           ("__call__", [1.0]), ("__call__", np.zeros((1, d))), ("__call__", ["a"] * d),
           ("evaluate", np.zeros(d)), ("evaluate", np.zeros((2, d + 1))),
           ("evaluate", np.zeros((2, d), dtype=complex)), ("evaluate", [[1.0], [1.0, 2.0]]),
           ("evaluate", np.vstack([problem.start, problem.lower - 1.0]))]
    for method, value in bad:
        outcomes = []
        for p in (problem, local):
            try:
                getattr(p, method)(value)
                outcomes.append(None)
            except (TypeError, ValueError) as error:
                outcomes.append((type(error).__name__, str(error)))
        assert outcomes[0] is not None and outcomes[0] == outcomes[1], (method, outcomes)
    assert problem.evaluations == 0
    assert problem(problem.start) == local(problem.start)


def sleepy(problem, seed, pid_file=""):
    """Evaluates one point, says its process id in `pid_file`, then computes (sleeps) for two
    minutes without evaluating."""
    problem(problem.start)
    with open(pid_file + ".partial", "w") as f:
        f.write(str(os.getpid()))
    os.rename(pid_file + ".partial", pid_file)
    time.sleep(120)
