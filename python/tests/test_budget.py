"""Budgets are exact: the rows that fit are evaluated and counted, then BudgetExhausted, which an
optimizer's `except Exception` does not catch."""

import numpy as np
import pytest

import quadtune
from conftest import random_points


def test_a_batch_that_crosses_the_budget_evaluates_what_fits():
    p = quadtune.Problem("sphere:4", budget=10)
    X = random_points(p, 6, seed=1)
    first = p.evaluate(X)
    assert (p.evaluations, p.remaining) == (6, 4)
    with pytest.raises(quadtune.BudgetExhausted) as exhausted:
        p.evaluate(X)
    assert np.array_equal(exhausted.value.values, first[:4])
    assert (p.evaluations, p.remaining) == (10, 0)
    with pytest.raises(quadtune.BudgetExhausted) as exhausted:
        p(X[0])
    assert exhausted.value.values.size == 0 and p.evaluations == 10


def test_budget_exhausted_is_not_an_exception():
    p = quadtune.Problem("sphere:2", budget=1)
    p([0.0, 0.0])
    assert not issubclass(quadtune.BudgetExhausted, Exception)
    with pytest.raises(quadtune.BudgetExhausted):
        try:
            p([0.0, 0.0])
        except Exception:  # what a library's own error handling would do
            pytest.fail("BudgetExhausted was caught as an Exception")


def test_refused_points_are_not_counted():
    p = quadtune.Problem("step", budget=5)
    with pytest.raises(ValueError):
        p.evaluate(np.full((3, 12), np.nan))
    assert p.evaluations == 0
    p.evaluate(random_points(p, 5, seed=3))
    assert p.remaining == 0


def test_bad_budgets():
    with pytest.raises(ValueError, match="budget must be an integer from 1"):
        quadtune.Problem("step", budget=0)
    with pytest.raises(TypeError, match="budget must be an int"):
        quadtune.Problem("step", budget=2.5)
    with pytest.raises(ValueError, match="seed must be an integer from 0"):
        quadtune.minimize("random", "sphere:2", 10, -1)
