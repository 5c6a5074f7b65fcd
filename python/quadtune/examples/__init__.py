"""Python optimizers as quadtune campaign cells (docs/python.md), each a function
FUNCTION(problem, seed, **options) named in a config as python:MODULE:FUNCTION:

    python:quadtune.examples.scipy_de:optimize      SciPy's differential_evolution, vectorized
    python:quadtune.examples.nelder_mead:optimize   SciPy's Nelder-Mead, restarted
    python:quadtune.examples.optuna_tpe:optimize    Optuna's TPE sampler, seeded
    python:quadtune.examples.deap_cmaes:optimize    DEAP's CMA-ES

Each runs until the budget is spent (quadtune.BudgetExhausted ends it) and is deterministic
under its seed; configs/python.json ranks them beside cmaes and pso.
"""


def generator_seed(seed):
    """A 32-bit seed from a run's 64-bit seed, for the libraries that take no larger
    (numpy.random.seed, Optuna's samplers)."""
    import numpy as np

    return int(np.random.SeedSequence(seed).generate_state(1)[0])
