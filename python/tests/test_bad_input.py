"""Bad arrays get one clear Python exception, never a crash; other arrays are converted."""

import tracemalloc

import numpy as np
import pytest

import quadtune
from conftest import random_points


@pytest.fixture
def p():
    return quadtune.Problem("sphere:3")


def test_shapes_and_lengths(p):
    with pytest.raises(ValueError, match=r"X must have 2 dimensions .*got shape \(3,\)"):
        p.evaluate(np.zeros(3))
    with pytest.raises(ValueError, match=r"X must have 3 columns .*got 4"):
        p.evaluate(np.zeros((2, 4)))
    with pytest.raises(ValueError, match=r"x must have 3 coordinates .*got 2"):
        p([0.0, 0.0])
    with pytest.raises(ValueError, match=r"x must have 1 dimension"):
        p(np.zeros((1, 3)))
    assert p.evaluate(np.zeros((0, 3))).shape == (0,)


def test_dtypes(p):
    with pytest.raises(TypeError, match="must hold real numbers .*complex128"):
        p.evaluate(np.zeros((2, 3), dtype=complex))
    with pytest.raises(TypeError, match="must hold real numbers"):
        p(["a", "b", "c"])
    with pytest.raises(TypeError, match="must hold real numbers .*object"):
        p(object())
    with pytest.raises(TypeError, match="X must be an array of numbers, got list"):
        p.evaluate([[1.0, 2.0, 3.0], [1.0]])
    exact = p.evaluate(np.array([[1.0, 2.0, 3.0]]))
    assert np.array_equal(p.evaluate(np.array([[1, 2, 3]])), exact)  # ints convert exactly
    assert np.array_equal(p.evaluate([[1.0, 2.0, 3.0]]), exact)  # and lists
    assert p((1, 2, 3)) == exact[0]


def test_non_finite_and_outside_the_box(p):
    X = np.zeros((4, 3))
    X[2, 1] = np.nan
    with pytest.raises(ValueError, match=r"X\[2, 1\] is nan: every coordinate must be finite"):
        p.evaluate(X)
    with pytest.raises(ValueError, match=r"x\[0\] is inf"):
        p([np.inf, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"x\[1\] = 99 is outside the box \[-5.12, 5.12\]"):
        p([0.0, 99.0, 0.0])
    with pytest.raises(ValueError, match="threads must be from 1 to 1024"):
        p.evaluate(np.zeros((2, 3)), threads=0)


def peak_bytes_during(call):
    tracemalloc.start()
    tracemalloc.reset_peak()
    call()
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return peak


def test_contiguous_float64_is_read_in_place_and_the_rest_copied():
    p = quadtune.Problem("sphere:8")
    X = random_points(p, 200_000, seed=1)  # 12.8 MB
    wide = np.hstack([X, X])[:, :8]  # the same rows, not contiguous
    assert not wide.flags.c_contiguous
    in_place = peak_bytes_during(lambda: p.evaluate(X))
    copied = peak_bytes_during(lambda: p.evaluate(wide))
    assert in_place < X.nbytes / 4  # the 1.6 MB of values, no copy of X
    assert copied >= X.nbytes  # a contiguous copy
    assert np.array_equal(p.evaluate(wide), p.evaluate(X))
    assert np.array_equal(p.evaluate(np.asfortranarray(X)), p.evaluate(X))
