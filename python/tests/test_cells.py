"""python:MODULE:FUNCTION cells: exact budgets, seeds, options, records that the report reads,
resume, the same run in `quadtune tune` and in a campaign, and failures that stop a campaign
with one line and lose no finished record."""

import json
import os
import re
import signal
import subprocess
import time

import pytest

from conftest import CELLS, cli_path, run_cli, tune_record

EXAMPLES = ["python:quadtune.examples.scipy_de:optimize",
            "python:quadtune.examples.nelder_mead:optimize",
            "python:quadtune.examples.optuna_tpe:optimize",
            "python:quadtune.examples.deap_cmaes:optimize"]
VOLATILE = ("wall_s", "host", "repetition", "campaign_seed")  # and held_out.seconds


def records(directory):
    lines = (directory / "results.jsonl").read_text().splitlines()
    return [json.loads(line) for line in lines]


def comparable(record):
    record = {k: v for k, v in record.items() if k not in VOLATILE}
    record.get("held_out", {}).pop("seconds", None)
    record.get("cost", {}).pop("optimizer_cpu_s", None)  # a CPU time, like wall_s
    record.get("cost", {}).pop("lanes", None)  # with lane sharing only: its CPU and wait times
    return record


def campaign(directory, optimizers, problem, *args, seeds=(11,), budget=40):
    config = directory.parent / (directory.name + ".json")
    config.write_text(json.dumps({"optimizers": optimizers, "problems": [problem],
                                  "seeds": list(seeds), "budget": budget}))
    run_cli("campaign", config, "--out", directory, "--jobs", "2", "--quiet", *args)
    return config, {(r["optimizer"], r["seed"]): r for r in records(directory)}


def test_examples_are_deterministic_cells_that_the_report_reads(work_dir):
    optimizers = [{"name": "cmaes"}] + [{"name": n} for n in EXAMPLES]
    config, ours = campaign(work_dir / "first", optimizers, "sphere:4")
    _, again = campaign(work_dir / "second", optimizers, "sphere:4", "--lane-sharing", "off")
    assert len(ours) == 5
    for key, record in ours.items():  # the same seed gives the same run
        assert comparable(record) == comparable(again[key])
        assert record["evaluations"] == 40 and record["budget"] == 40, key
        assert record["termination"] == "budget_exhausted", key
        assert record["best_f"] == record["history"][-1][1]
    # Resumed, nothing runs again; the report reads every record.
    assert "(5 already done, 0 run)" in run_cli("campaign", config, "--out", work_dir / "first",
                                                "--quiet").stdout
    run_cli("report", work_dir / "first", "--out", work_dir / "report")
    markdown = (work_dir / "report" / "report.md").read_text()
    for name in EXAMPLES:
        assert name in markdown


def test_a_quadrotor_cell_shares_the_lanes_and_is_the_run_alone(work_dir):
    de = {"name": EXAMPLES[0], "options": {"popsize": 3}}  # 36 points a generation
    _, ours = campaign(work_dir / "step", [{"name": "cmaes"}, de], "step")
    record = ours[(EXAMPLES[0], 11)]
    assert record["options"] == {"popsize": 3}
    assert record["evaluations"] == 40 and record["termination"] == "budget_exhausted"
    assert list(record["generalisation"]) == ["figure8", "helix", "square"]
    assert record["held_out"]["flights"] == 128
    # The same cell alone under `quadtune tune`: no lanes shared with cmaes.
    alone = tune_record("--optimizer", EXAMPLES[0], "--problem", "step", "--budget", "40",
                        "--seed", "11", "--option", f"{EXAMPLES[0]}.popsize=3")
    assert comparable(alone) == comparable(record)


def test_minimize_runs_a_python_cell_as_tune_does():
    import quadtune

    ours = quadtune.minimize(EXAMPLES[0], "sphere:3", 30, 5, options={"popsize": 2})
    theirs = tune_record("--optimizer", EXAMPLES[0], "--problem", "sphere:3", "--budget", "30",
                         "--seed", "5", "--option", f"{EXAMPLES[0]}.popsize=2")
    assert comparable(ours) == comparable(theirs)
    assert ours["evaluations"] == 30


def cell(function, *args, check=False):
    return run_cli("tune", "--optimizer", f"python:cell_optimizers:{function}", "--json", *args,
                   check=check, extra_path=CELLS)


def test_budget_seed_and_options_reach_the_cell():
    for function in ("swallow", "stop_at_budget"):
        record = json.loads(cell(function, "--problem", "sphere:3", "--budget", "17",
                                 check=True).stdout)
        assert (record["evaluations"], record["termination"]) == (17, "budget_exhausted")
    record = json.loads(cell("early", "--problem", "sphere:2", "--budget", "9", "--seed", "250",
                             "--option", "python:cell_optimizers:early.scale=1.0",
                             "--option", "python:cell_optimizers:early.label=two words",
                             check=True).stdout)
    assert (record["evaluations"], record["termination"]) == (1, "converged")
    assert record["options"] == {"scale": 1.0, "label": "two words"}
    assert record["best_x"] == [-5.12 + 0.25 * 10.24] * 2


def test_a_cells_problem_refuses_what_problem_refuses():
    record = json.loads(cell("same_messages", "--problem", "sphere:3", "--budget", "5",
                             check=True).stdout)
    assert (record["evaluations"], record["termination"]) == (1, "converged")


def one_error_line(result):
    assert result.returncode == 1, result.stderr
    lines = [l for l in result.stderr.splitlines() if l.startswith("quadtune: error: ")]
    assert len(lines) == 1, result.stderr
    return lines[0]


def test_failures_say_one_line():
    line = one_error_line(cell("divide", "--problem", "sphere:2"))
    assert line == ("quadtune: error: python:cell_optimizers:divide: ZeroDivisionError: division "
                    "by zero (Python's traceback is above)")
    assert re.search(r"killed by SIGSEGV before the run ended",
                     one_error_line(cell("segfault", "--problem", "sphere:2")))
    assert re.search(r"ValueError: x\[0\] = 6\.12\d* is outside the box \[-5\.12, 5\.12\]",
                     one_error_line(cell("outside", "--problem", "sphere:2")))
    result = run_cli("tune", "--optimizer", "python:no_such_module:f", check=False)
    assert "ImportError: cannot import no_such_module: ModuleNotFoundError" in one_error_line(
        result)
    result = run_cli("tune", "--optimizer", "python:not a module", check=False)
    assert result.returncode == 2 and "expected python:MODULE:FUNCTION" in result.stderr


@pytest.mark.parametrize("lane_sharing", ["off", "on"])
def test_a_failing_cell_stops_the_campaign_and_keeps_the_finished_records(work_dir, lane_sharing):
    config = work_dir / "failing.json"
    config.write_text(json.dumps({
        "optimizers": [{"name": "random"}, {"name": "python:cell_optimizers:divide"}],
        "problems": ["sphere:2"], "seeds": [1, 2, 3], "budget": 20}))
    out = work_dir / "campaign"
    result = run_cli("campaign", config, "--out", out, "--jobs", "1", "--quiet",
                     "--lane-sharing", lane_sharing, check=False, extra_path=CELLS)
    assert "ZeroDivisionError: division by zero" in one_error_line(result)
    finished = records(out)  # every line a whole record
    assert all(r["optimizer"] == "random" and r["evaluations"] == 20 for r in finished)
    if lane_sharing == "off":  # one cell after another: the random cells came first
        assert len(finished) == 3


def start_sleepy(work_dir, *args):
    """Starts the tool on a sleepy cell; returns the tool and the cell's process id."""
    pid_file = work_dir / "cell.pid"
    env = dict(os.environ, PYTHONPATH=f"{CELLS}{os.pathsep}{os.environ.get('PYTHONPATH', '')}")
    tool = subprocess.Popen([cli_path(), *map(str, args)], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not pid_file.exists():
        assert tool.poll() is None and time.monotonic() < deadline, tool.communicate()
        time.sleep(0.05)
    return tool, int(pid_file.read_text())


def wait_until_gone(pid, seconds):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.05)
    return False


SLEEPY = "python:cell_optimizers:sleepy"


@pytest.mark.parametrize("problem", ["sphere:2", "step"])  # outside and inside the shared lanes
def test_a_stopped_campaign_abandons_a_computing_cell_at_once(work_dir, problem):
    config = work_dir / "sleepy.json"
    config.write_text(json.dumps({
        "optimizers": [{"name": SLEEPY, "options": {"pid_file": str(work_dir / "cell.pid")}}],
        "problems": [problem], "seeds": [1], "budget": 10}))
    tool, cell_pid = start_sleepy(work_dir, "campaign", config, "--out", work_dir / "out",
                                  "--quiet")
    tool.send_signal(signal.SIGINT)
    _, err = tool.communicate(timeout=30)  # not the cell's two minutes
    assert tool.returncode == 128 + signal.SIGINT, err
    assert "stopped by SIGINT" in err
    assert wait_until_gone(cell_pid, 5)
    assert (work_dir / "out" / "results.jsonl").read_text() == ""


def test_a_killed_tool_takes_its_cell_with_it(work_dir):
    tool, cell_pid = start_sleepy(
        work_dir, "tune", "--optimizer", SLEEPY, "--problem", "sphere:2",
        "--option", f"{SLEEPY}.pid_file={work_dir / 'cell.pid'}")
    tool.kill()
    tool.communicate()
    assert wait_until_gone(cell_pid, 5)
