"""The package's surface: names, the Problem's attributes, and bad names and settings as
ValueError with the command line's own message."""

import json
import pathlib

import numpy as np
import pytest

import quadtune
from conftest import cli_error_line, run_cli

REPOSITORY = pathlib.Path(__file__).resolve().parents[2]


def test_version_and_lists():
    assert quadtune.__version__.count(".") == 2
    assert "step" in quadtune.problems() and "robust:step" in quadtune.problems()
    assert "sphere:N" in quadtune.problems()
    names = quadtune.optimizers()
    for name in ("cmaes", "pso", "nlopt:<ALGORITHM>", "python:<MODULE>:<FUNCTION>"):
        assert name in names
    listed = run_cli("list").stdout
    for name in names:
        assert name in listed  # the same names as `quadtune list`


def test_problem_attributes_are_the_tools():
    p = quadtune.Problem("step")
    assert (p.name, p.dimension) == ("step", 12)
    assert p.lower.dtype == np.float64 and p.lower.shape == (12,)
    assert np.all(p.lower < p.upper)
    assert not p.lower.flags.writeable
    # f_ref is configs/reference_optima.json's, compiled into quadtune.
    reference = json.loads((REPOSITORY / "configs" / "reference_optima.json").read_text())
    assert p.f_ref == reference["problems"]["step"]["f_ref"]
    assert quadtune.Problem("sphere:3").f_ref == 0.0
    assert quadtune.Problem("robust:step").f_ref == reference["problems"]["robust:step"]["f_ref"]
    assert (p.evaluations, p.budget, p.remaining) == (0, None, None)


def test_settings_reach_the_problem():
    p = quadtune.Problem("step", settings={"dt": 0.002, "mass_scale": 1.1, "drag": 0.15, "turbulence": "light"})
    assert p.settings["dt"] == 0.002 and p.settings["mass_scale"] == 1.1
    x = (p.lower + p.upper) / 2
    assert p(x) != quadtune.Problem("step")(x)


def test_bad_names_and_settings_say_what_the_cli_says():
    with pytest.raises(ValueError) as error:
        quadtune.Problem("nope")
    assert str(error.value) == cli_error_line("tune", "--optimizer", "cmaes", "--problem", "nope")
    with pytest.raises(ValueError) as error:
        quadtune.Problem("step", settings={"not_a_setting": 1})
    assert str(error.value) == cli_error_line("simulate", "--scenario", "step", "--set",
                                              "not_a_setting=1")
    with pytest.raises(ValueError) as error:
        quadtune.Problem("step", settings={"dt": -1})
    assert str(error.value) == cli_error_line("simulate", "--scenario", "step", "--set", "dt=-1")
    with pytest.raises(ValueError) as error:
        quadtune.minimize("nope", "sphere:2", 10, 1)
    assert str(error.value) == cli_error_line("tune", "--optimizer", "nope", "--problem",
                                              "sphere:2")
    with pytest.raises(ValueError) as error:
        quadtune.minimize("pso", "sphere:2", 10, 1, options={"population": 0})
    assert str(error.value) == cli_error_line("tune", "--optimizer", "pso", "--problem",
                                              "sphere:2", "--option", "pso.population=0")
    with pytest.raises(ValueError, match="unknown scenario"):
        quadtune.simulate("nowhere")
    with pytest.raises(TypeError, match="settings must be a dict"):
        quadtune.Problem("step", settings=[("dt", 0.001)])
    with pytest.raises(TypeError, match="settings 'dt' must be a number"):
        quadtune.Problem("step", settings={"dt": [0.001]})
