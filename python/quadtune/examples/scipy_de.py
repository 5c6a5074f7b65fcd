"""SciPy's differential evolution, each generation's population (popsize x dimension points: 60
on step, for budgets of a few thousand) evaluated in one problem.evaluate call (vectorized=True),
so that it fills quadtune's SIMD lanes."""

import numpy as np
from scipy.optimize import differential_evolution


def optimize(problem, seed, popsize=5, mutation=0.7, recombination=0.9):
    differential_evolution(
        lambda X: problem.evaluate(X.T),  # SciPy passes the population as columns
        list(zip(problem.lower, problem.upper)), vectorized=True, updating="deferred",
        popsize=popsize, mutation=mutation, recombination=recombination,
        maxiter=1_000_000, tol=0.0, polish=False, seed=np.random.default_rng(seed))
