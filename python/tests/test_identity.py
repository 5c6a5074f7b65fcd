"""One arithmetic: p.evaluate(X) row by row, p(x), `quadtune simulate` and `quadtune tune` give the
same J for the same point, bit for bit, at any thread count and in any company."""

import json

import numpy as np

import quadtune
from conftest import gains_text, random_points, run_cli, tune_record


def test_rows_are_p_of_x_and_the_tools_simulate():
    p = quadtune.Problem("step")
    diverging = [[0, 10, 0] * 4, [40, 10, 0] * 4, [40, 0, 20, 40, 0, 20, 0, 10, 0, 40, 0, 20]]
    X = np.vstack([random_points(p, 11, seed=5), diverging, (p.lower + p.upper) / 2])
    values = p.evaluate(X)
    assert values.shape == (len(X),) and values.dtype == np.float64
    assert any(v >= 1e3 for v in values) and any(v < 1e3 for v in values)  # diverged and flown
    for x, v in zip(X, values):
        assert p(x) == v
    for x, v in list(zip(X, values))[:4]:
        flight = run_cli("simulate", "--scenario", "step", f"--gains={gains_text(x)}", "--json")
        assert json.loads(flight.stdout)["J"] == v


def test_rows_do_not_depend_on_threads_or_companions():
    p = quadtune.Problem("step")
    X = random_points(p, 21, seed=9)
    values = p.evaluate(X)
    for threads in (2, 3, 8):
        assert np.array_equal(p.evaluate(X, threads=threads), values)
    order = np.random.default_rng(1).permutation(len(X))
    assert np.array_equal(p.evaluate(X[order]), values[order])
    assert np.array_equal(p.evaluate(X[:1]), values[:1])


def test_robust_rows_are_p_of_x():
    p = quadtune.Problem("robust:step")
    X = random_points(p, 3, seed=2)
    values = p.evaluate(X, threads=2)
    assert [p(x) for x in X] == list(values)


def test_tune_best_point_is_evaluated_alike():
    record = tune_record("--optimizer", "random", "--problem", "step", "--budget", "24",
                         "--seed", "3")
    p = quadtune.Problem("step")
    best = np.array(record["best_x"])
    assert p(best) == record["best_f"]
    X = np.vstack([random_points(p, 10, seed=4), best])
    assert p.evaluate(X)[-1] == record["best_f"]


def test_minimize_is_tune():
    ours = quadtune.minimize("cmaes", "step", 60, 7, options={"population": 6})
    theirs = tune_record("--optimizer", "cmaes", "--problem", "step", "--budget", "60", "--seed",
                         "7", "--option", "cmaes.population=6")
    for record in (ours, theirs):
        del record["wall_s"]
        del record["held_out"]["seconds"]
        del record["cost"]["optimizer_cpu_s"]
    assert ours == theirs
    assert ours["evaluations"] == 60
    # held_out() gives the record's held_out for its best point.
    test = quadtune.held_out(quadtune.Problem("step"), ours["best_x"])
    del test["seconds"]
    assert test == ours["held_out"]
