"""DEAP's CMA-ES (Hansen's strategy, deap.cma) in the unit cube mapped onto the box, each
generation evaluated in one problem.evaluate call, its points clipped into the box."""

import random

import numpy as np
from deap import base, cma, creator

from quadtune.examples import generator_seed

if not hasattr(creator, "QuadtuneIndividual"):
    creator.create("QuadtuneFitness", base.Fitness, weights=(-1.0,))
    creator.create("QuadtuneIndividual", list, fitness=creator.QuadtuneFitness)


def optimize(problem, seed, sigma=0.3):
    random.seed(seed)
    np.random.seed(generator_seed(seed))  # deap.cma draws from numpy's global generator
    strategy = cma.Strategy(centroid=[0.5] * problem.dimension, sigma=sigma)
    while True:
        population = strategy.generate(creator.QuadtuneIndividual)
        unit = np.clip(np.array(population), 0.0, 1.0)
        values = problem.evaluate(problem.lower + unit * (problem.upper - problem.lower))
        for individual, f in zip(population, values):
            individual.fitness.values = (f,)
        strategy.update(population)
