"""The GIL is released while the rows fly: Python threads run meanwhile, and two threads that each
evaluate finish sooner than one thread doing both, where the machine has a second core free."""

import threading
import time

import pytest

import quadtune
from conftest import paper_points


def test_python_runs_while_evaluate_flies():
    p = quadtune.Problem("step")
    X = paper_points(1024)  # about 0.3 s of flights
    ticks, done = [], threading.Event()

    def ticker():  # pure Python: it runs only while nobody holds the GIL
        while not done.is_set():
            ticks.append(time.perf_counter())

    thread = threading.Thread(target=ticker)
    thread.start()
    time.sleep(0.01)
    start = time.perf_counter()
    p.evaluate(X)
    end = time.perf_counter()
    done.set()
    thread.join()
    inside = [start] + [t for t in ticks if start < t < end] + [end]
    longest_gap = max(b - a for a, b in zip(inside, inside[1:]))
    # Holding the GIL, the ticker would stop for the whole call: one gap as long as the window.
    assert longest_gap < 0.5 * (end - start), (longest_gap, end - start)


def best_of(runs, call):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return min(times)


def test_two_threads_finish_sooner_than_one_doing_both():
    p = quadtune.Problem("step")
    X = paper_points(256)
    both = paper_points(512)

    def in_two_threads():
        threads = [threading.Thread(target=p.evaluate, args=(X,)) for _ in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    # Interleaved, the least of five each: another job's burst slows one round of one of them,
    # not every round of it.
    one, two = float("inf"), float("inf")
    for _ in range(5):
        one = min(one, best_of(1, lambda: (p.evaluate(X), p.evaluate(X))))
        two = min(two, best_of(1, in_two_threads))
    # What two cores give right now, measured without Python threads (two std::threads): on a
    # machine whose second core is busy there is nothing to compare.
    cpp = best_of(3, lambda: p.evaluate(both, threads=2)) / best_of(3, lambda: p.evaluate(both))
    if cpp > 0.75:
        pytest.skip(f"no second core free: two C++ threads took {cpp:.2f}x one thread's time")
    assert two < 0.8 * one, f"two Python threads took {two / one:.2f}x one thread doing both " \
                            f"(two C++ threads: {cpp:.2f}x)"
