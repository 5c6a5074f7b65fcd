"""quadtune from Python (docs/python.md): its problems, evaluated in SIMD lanes from numpy; single
flights and the held-out test; the C++ optimizers; and Python optimizers as campaign cells,
`python:MODULE:FUNCTION` (see quadtune.examples).

    >>> import quadtune
    >>> p = quadtune.Problem("step")
    >>> p(p.lower + 0.5 * (p.upper - p.lower))   # one point
    >>> p.evaluate(X)                              # X of shape (n, p.dimension)
"""

import os
import sys

from ._errors import BudgetExhausted

# The extension module's names, loaded on first use (PEP 562): a python: cell's process, which
# needs only BudgetExhausted, starts without the extension's libraries (Ceres, pagmo, NLopt),
# whose start-up takes about 0.1 s.
_EXTENSION_NAMES = ("Problem", "__version__", "held_out", "optimizers", "problems", "revision",
                    "simulate")
__all__ = ["BudgetExhausted", "minimize", *_EXTENSION_NAMES]


def __getattr__(name):
    if name in _EXTENSION_NAMES:
        from . import _quadtune

        return getattr(_quadtune, name)
    raise AttributeError(f"module 'quadtune' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_EXTENSION_NAMES))


def minimize(optimizer, problem, budget, seed, options=None):
    """Runs `optimizer` (a name of quadtune.optimizers(), e.g. "cmaes" or "nlopt:LN_BOBYQA") on
    `problem` (a name, or a quadtune.Problem for its settings) for `budget` evaluations under
    `seed`, with `options` {key: value} as `--option name.key=value` takes them, and returns the
    result record of `quadtune tune --json` (docs/cli.md, result record) as a dict. The GIL is released
    while it runs. A python: optimizer runs in a process of its own, started with this
    interpreter and this package."""
    if isinstance(optimizer, str) and optimizer.startswith("python:"):
        os.environ.setdefault("QUADTUNE_PYTHON", sys.executable)
        os.environ.setdefault("QUADTUNE_PYTHONPATH",
                              os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    from . import _quadtune

    return _quadtune._minimize(optimizer, problem, budget, seed, options)
