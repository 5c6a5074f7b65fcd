"""simulate() gives `quadtune simulate --json`'s fields and its --csv columns, number for number."""

import csv
import json

import numpy as np
import pytest

import quadtune
from conftest import gains_text, run_cli


@pytest.mark.parametrize("scenario, gains, settings", [
    ("step", "paper", {}),
    ("helix", [30.0, 0.5, 12.0, 20.0, 1.0, 9.0, 18.0, 2.0, 1.5, 25.0, 0.5, 10.0],
     {"motor_tau": 0.02, "noise_position": 0.005, "dt": 0.002}),
])
def test_simulate_is_the_tools(work_dir, scenario, gains, settings):
    ours = quadtune.simulate(scenario, gains, settings)
    csv_path = work_dir / "flight.csv"
    args = ["simulate", "--scenario", scenario, "--json", "--csv", csv_path,
            f"--gains={gains if isinstance(gains, str) else gains_text(gains)}"]
    for name, value in settings.items():
        args += ["--set", f"{name}={value}"]
    theirs = json.loads(run_cli(*args).stdout)
    for field, value in theirs.items():
        assert ours[field] == value, field
    with open(csv_path) as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array(rows[1:], dtype=np.float64)
    assert len(values) > theirs["steps"] / 2
    for c, name in enumerate(header):
        assert ours[name].dtype == np.float64
        assert np.array_equal(ours[name], values[:, c]), name
    assert not set(header) & set(theirs)  # no column hides a field


def test_bad_gains():
    with pytest.raises(ValueError, match=r"expected 12 gains \(.*\), 18 \(.*\) or 'paper', got 3"):
        quadtune.simulate("step", [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"gains\[2\] is nan"):
        quadtune.simulate("step", [1.0, 1.0, float("nan")] + [1.0] * 9)
    with pytest.raises(ValueError, match="is not a number"):
        quadtune.simulate("step", "1,2,x")


def test_held_out_needs_a_quadrotor_problem():
    with pytest.raises(ValueError, match="held_out needs a quadrotor problem; sphere:2 is a test"):
        quadtune.held_out("sphere:2", [0.0, 0.0])
    with pytest.raises(ValueError, match="x must have 12 coordinates"):
        quadtune.held_out("step", [1.0])
