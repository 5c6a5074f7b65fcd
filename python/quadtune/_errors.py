"""quadtune.BudgetExhausted, in pure Python so that a python: cell's process has it without the
extension module."""

import numpy as np


class BudgetExhausted(BaseException):
    """Evaluating past a problem's budget. The points that fitted in the budget were evaluated
    (and count); their values are in `values`, in order.

    It derives from BaseException, not Exception, as KeyboardInterrupt does: an optimizer's own
    ``except Exception`` around the objective cannot swallow it and go on evaluating, which is
    how quadtune's C++ BudgetExhausted stays out of std::exception (optimizers/context.h)."""

    def __init__(self, message="the budget is spent", values=None):
        super().__init__(message)
        self.values = np.empty(0) if values is None else values
