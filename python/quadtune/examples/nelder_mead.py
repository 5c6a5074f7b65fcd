"""SciPy's Nelder-Mead inside the box (its points clipped to the bounds), restarted from a new
random point whenever it converges, until the budget is spent."""

import numpy as np
from scipy.optimize import minimize


def optimize(problem, seed, xatol=1e-8, fatol=1e-12):
    rng = np.random.default_rng(seed)
    bounds = list(zip(problem.lower, problem.upper))
    while True:  # until quadtune.BudgetExhausted ends the run
        minimize(problem, rng.uniform(problem.lower, problem.upper), method="Nelder-Mead",
                 bounds=bounds, options={"xatol": xatol, "fatol": fatol, "adaptive": True})
