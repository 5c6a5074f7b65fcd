"""Optuna's TPE sampler, seeded, one trial per evaluation, until the budget is spent."""

import optuna

from quadtune.examples import generator_seed


def optimize(problem, seed, n_startup_trials=10):
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    sampler = optuna.samplers.TPESampler(seed=generator_seed(seed),
                                         n_startup_trials=n_startup_trials)
    study = optuna.create_study(sampler=sampler)
    box = [(f"x{i}", lo, hi) for i, (lo, hi) in enumerate(zip(problem.lower, problem.upper))]
    study.optimize(lambda trial: problem([trial.suggest_float(*b) for b in box]))
