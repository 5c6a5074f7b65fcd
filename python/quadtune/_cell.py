"""The Python side of one python:MODULE:FUNCTION run (optimizers/python_optimizer.h, which gives
the protocol): quadtune starts ``python3 -m quadtune._cell`` with its end of a socket on file
descriptor 3, sends the run, and evaluates every point this process asks for through the run's
budget, as it does a C++ optimizer's. FUNCTION(problem, seed, **options) gets a CellProblem.
"""

import ctypes
import importlib
import json
import os
import signal
import socket
import struct
import sys
import traceback

import numpy as np

from ._errors import BudgetExhausted

PROTOCOL = 1
_SOCKET = 3
_HEADER = struct.Struct("=BQ")  # every message: its kind or status, and a count
_VALUES, _EXHAUSTED, _ERROR = 0, 1, 2


class _ToolGone(BaseException):
    """The tool closed the socket (it stopped the run, or ended): a BaseException, so that an
    optimizer's own ``except Exception`` cannot swallow it and go on."""


class _Channel:
    def __init__(self, fd):
        self._socket = socket.socket(fileno=fd)

    def receive(self, size):
        buffer = bytearray(size)
        view, got = memoryview(buffer), 0
        while got < size:
            try:
                n = self._socket.recv_into(view[got:])
            except OSError as error:
                raise _ToolGone(error) from None
            if n == 0:
                raise _ToolGone("quadtune closed the cell's socket")
            got += n
        return buffer

    def receive_header(self):
        """A message's kind (or status) and its count, the 9 bytes every message starts with."""
        return _HEADER.unpack(self.receive(_HEADER.size))

    def send(self, kind, count, body=b""):
        head, body = _HEADER.pack(kind, count), memoryview(body).cast("B")
        try:
            sent = self._socket.sendmsg([head, body])
            if sent < len(head):
                self._socket.sendall(head[sent:])
                sent = len(head)
            if sent - len(head) < len(body):
                self._socket.sendall(body[sent - len(head):])
        except OSError as error:
            raise _ToolGone(error) from None


def _points(values, dimensions, what, dimension):
    """`values` as a C-contiguous float64 array of points, converted and refused with the
    messages of quadtune.Problem (python/src/conversions.cpp); the tool checks that they are
    finite and inside the box, as Problem does. This process loads no extension module."""
    try:
        array = np.asarray(values)
    except (TypeError, ValueError):  # a ragged list
        raise TypeError(f"{what} must be an array of numbers, got {type(values).__name__}") from None
    kind = array.dtype.kind
    if not (kind in "biu" or (kind == "f" and array.itemsize <= 8)):
        raise TypeError(f"{what} must hold real numbers (float64), got dtype {array.dtype}")
    if array.ndim != dimensions:
        raise ValueError(f"{what} must have " + ("1 dimension (one point)" if dimensions == 1 else
                                                 "2 dimensions (one point per row)") +
                         f", got shape {array.shape}")
    if array.shape[-1] != dimension:
        raise ValueError(f"{what} must have {dimension} " +
                         ("coordinates" if dimensions == 1 else "columns") +
                         f" (the problem's dimension), got {array.shape[-1]}")
    return np.ascontiguousarray(array, dtype=np.float64)


class CellProblem:
    """The budget-bound problem a python: optimizer receives: `name`, `dimension`, `lower`,
    `upper` (read-only float64 arrays), `start` (the suggested start, else the box's centre),
    `budget`, `evaluations`, `remaining`; ``p(x)`` for one point and ``p.evaluate(X)`` for the
    rows of X, which quadtune evaluates together in its SIMD lanes (with the other cells' points
    in a campaign). Points are checked as quadtune.Problem checks them. Past the budget,
    BudgetExhausted is raised (the points that fitted were evaluated, their values in its
    `values`)."""

    def __init__(self, channel, run):
        self._channel = channel
        self.name = run["problem"]
        self.lower = self._read_only(run["lower"])
        self.upper = self._read_only(run["upper"])
        self.start = self._read_only(run["start"])
        self.dimension = len(self.lower)
        self.budget = run["budget"]
        self.evaluations = 0

    @staticmethod
    def _read_only(values):
        array = np.array(values, dtype=np.float64)
        array.setflags(write=False)
        return array

    @property
    def remaining(self):
        return self.budget - self.evaluations

    def __call__(self, x):
        point = _points(x, 1, "x", self.dimension)
        return float(self._evaluate(ord("C"), point.reshape(1, -1))[0])

    def evaluate(self, X, threads=1):
        """f at every row of X, shape (n, dimension). `threads` is accepted for quadtune.Problem's
        signature; here quadtune's --jobs cores evaluate."""
        return self._evaluate(ord("E"), _points(X, 2, "X", self.dimension))

    def _evaluate(self, kind, points):
        count = points.shape[0]
        if count == 0:
            return np.empty(0)
        self._channel.send(kind, count, points)
        status, k = self._channel.receive_header()
        if status == _ERROR:
            raise ValueError(self._channel.receive(k).decode())
        values = np.frombuffer(self._channel.receive(8 * k), dtype=np.float64)
        self.evaluations += k
        if status == _EXHAUSTED:
            raise BudgetExhausted(f"the budget of {self.budget} evaluations is spent (the first "
                                  f"{k} points were evaluated)", values)
        return values

    def __repr__(self):
        return f"quadtune cell problem '{self.name}' (dimension {self.dimension}, budget {self.budget})"


def _text(message):
    data = message.encode()
    return len(data), data


def _run(channel, run):
    """Calls FUNCTION; a BudgetExhausted that reaches here ends the run cleanly."""
    try:
        module = importlib.import_module(run["module"])
    except Exception as error:
        raise ImportError(f"cannot import {run['module']}: {type(error).__name__}: {error}") from error
    function = getattr(module, run["function"], None)
    if not callable(function):
        raise AttributeError(f"module {run['module']} has no function {run['function']}")
    try:
        function(CellProblem(channel, run), run["seed"], **run["options"])
    except BudgetExhausted:
        pass


def _die_with_the_tool(tool_pid):
    """On Linux, the kernel kills this process when the tool's thread that started it ends (a
    killed campaign), rather than letting it compute on until its next evaluation."""
    try:
        if ctypes.CDLL(None).prctl(1, signal.SIGKILL, 0, 0, 0) != 0:  # PR_SET_PDEATHSIG
            return
    except (OSError, AttributeError):
        return
    if os.getppid() != tool_pid:  # the tool had already ended
        os._exit(1)


def main():
    channel = _Channel(_SOCKET)
    status = 0
    try:
        kind, length = channel.receive_header()
        run = json.loads(channel.receive(length).decode())
        _die_with_the_tool(run.get("tool_pid"))
        try:
            if run.get("protocol") != PROTOCOL:
                raise RuntimeError(f"the quadtune tool speaks protocol {run.get('protocol')}, "
                                   f"this package ({__file__}) protocol {PROTOCOL}: use the "
                                   f"package built with the tool")
            _run(channel, run)
            channel.send(ord("D"), 0)
        except _ToolGone:
            raise
        except BaseException as error:  # SystemExit and KeyboardInterrupt too: the run failed
            status = 1
            print(f"quadtune: {run['optimizer']} on {run['problem']} (seed {run['seed']}) raised:",
                  file=sys.stderr)
            traceback.print_exc()
            channel.send(ord("X"), *_text(f"{type(error).__name__}: {error}"))
    except _ToolGone:
        status = 1  # quadtune has gone or stopped the run: nothing to report to
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(status)  # no waiting for threads a library left behind


if __name__ == "__main__":
    main()
