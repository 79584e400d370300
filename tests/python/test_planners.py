"""Planners written in Python: the registry, their options, the example
frontier planner on a paper scene, failures with their traceback, and the
command line's py:module:Class (runs and batches)."""
import json
import os
import subprocess

import pytest

import hphs_sim
import planners_for_tests as pft
from conftest import BINARY, data
from frontier_planner import FrontierPlanner


def test_register_and_list():
    hphs_sim.register_planner("test_spin", pft.Spin)
    hphs_sim.register_planner("test_spin", pft.Spin)  # the same class again: nothing happens
    assert "test_spin" in hphs_sim.planners()
    with pytest.raises(hphs_sim.InputError, match="taken by a built-in planner"):
        hphs_sim.register_planner("frontier", pft.Spin)
    with pytest.raises(hphs_sim.InputError, match="plan"):
        hphs_sim.register_planner("test_no_plan", type("NoPlan", (), {}))


def test_options_from_a_config_section(two_rooms, tmp_path):
    hphs_sim.register_planner("test_spin", pft.Spin)
    cfg = tmp_path / "spin.yaml"
    cfg.write_text("test_spin:\n  radius_m: 2.5\n  laps: 4\n  verbose: true\n  label: y\n")
    sim = hphs_sim.Simulation(two_rooms, planner="test_spin", config=[str(cfg)], seed=1, max_time_s=1)
    sim.run()
    assert sim.metrics["planner_cycles"] > 5
    bad = tmp_path / "bad.yaml"
    bad.write_text("test_spin:\n  radius_m: 2.5\n  lapz: 4\n")
    with pytest.raises(hphs_sim.InputError) as e:
        hphs_sim.Simulation(two_rooms, planner="test_spin", config=[str(bad)])
    assert str(bad) in str(e.value) and "lapz" in str(e.value) and ":3" in str(e.value)
    wrong = tmp_path / "wrong.yaml"
    wrong.write_text("test_spin:\n  laps: many\n")
    with pytest.raises(hphs_sim.InputError, match="laps"):
        hphs_sim.Simulation(two_rooms, planner="test_spin", config=[str(wrong)])


def test_a_raising_planner_reraises_in_python(two_rooms):
    hphs_sim.register_planner("test_raises", pft.Raises)
    sim = hphs_sim.Simulation(two_rooms, planner="test_raises", seed=1, max_time_s=30)
    with pytest.raises(RuntimeError, match="deliberate failure") as e:
        sim.run()
    assert e.traceback[-1].name == "explode"
    assert sim.status == "failed"


def test_a_bad_answer_is_a_type_error(two_rooms):
    hphs_sim.register_planner("test_bad_answer", pft.BadAnswer)
    sim = hphs_sim.Simulation(two_rooms, planner="test_bad_answer", seed=1, max_time_s=30)
    with pytest.raises(TypeError, match="only string is 'done'"):
        sim.run()


def test_example_frontier_explores_a_paper_scene():
    hphs_sim.register_planner("py_frontier", FrontierPlanner)
    sim = hphs_sim.Simulation(hphs_sim.load_scene(data("worlds", "maze.yaml")), planner="py_frontier", seed=1)
    m = sim.run()
    assert m["status"] == "complete"
    assert m["completion"] > 0.97
    assert m["planner"] == "py_frontier"


def run_cli(args, env, cwd=None):
    return subprocess.run([BINARY, "run"] + args, env=env, cwd=cwd, capture_output=True, text=True)


def test_cli_runs_a_python_planner(cli_env, tmp_path):
    out = tmp_path / "run"
    r = run_cli(["--world", data("tests", "data", "two_rooms.yaml"), "--planner",
                 "py:frontier_planner:FrontierPlanner", "--seed", "1", "--no-render", "--out", str(out)], cli_env)
    assert r.returncode == 0, r.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["planner"] == "py_frontier" and s["status"] == "complete"


def test_cli_python_planner_that_raises(cli_env, tmp_path):
    out = tmp_path / "run"
    r = run_cli(["--world", data("tests", "data", "two_rooms.yaml"), "--planner", "py:planners_for_tests:Raises",
                 "--out", str(out)], cli_env)
    assert r.returncode == 1
    assert "Traceback (most recent call last)" in r.stderr
    assert "in explode" in r.stderr and "RuntimeError: deliberate failure" in r.stderr
    assert "nothing written" in r.stderr
    assert os.listdir(str(tmp_path)) == []  # no run folder, no .partial, no lock


def test_cli_python_planner_errors(cli_env, tmp_path):
    world = data("tests", "data", "two_rooms.yaml")
    r = run_cli(["--world", world, "--planner", "py:no_such_module:X"], cli_env)
    assert r.returncode == 2 and "no Python module 'no_such_module'" in r.stderr
    r = run_cli(["--world", world, "--planner", "py:planners_for_tests:Nope"], cli_env)
    assert r.returncode == 2 and "no class 'Nope'" in r.stderr
    r = run_cli(["--world", world, "--planner", "py:nocolon"], cli_env)
    assert r.returncode == 2 and "py:module:Class" in r.stderr
    broken = tmp_path / "broken.py"
    broken.write_text("import math\n\ndef f():\n    return 1 / 0\n\nf()\n")
    r = run_cli(["--world", world, "--planner", "py:%s:X" % broken], cli_env)
    assert r.returncode == 2 and "ZeroDivisionError" in r.stderr and "line 4" in r.stderr


def test_batch_with_a_python_planner(cli_env, tmp_path):
    batch = tmp_path / "b.yaml"
    batch.write_text("name: pyb\nscenes: [%s]\nplanners:\n  - {name: frontier}\n"
                     "  - {name: 'py:%s:FrontierPlanner'}\nseeds: [1]\nrender: false\nmax_time_s: 120\n"
                     % (data("tests", "data", "two_rooms.yaml"), os.path.join(data("examples", "python"),
                                                                             "frontier_planner.py")))
    r = subprocess.run([BINARY, "batch", str(batch), "--jobs", "2", "--out", str(tmp_path / "out")], env=cli_env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    table = (tmp_path / "out" / "table.md").read_text()
    assert "| py_frontier |" in table and "| frontier |" in table
    s = json.loads((tmp_path / "out" / "runs" / "two_rooms" / "py_frontier" / "seed-1" / "summary.json").read_text())
    assert s["planner"] == "py_frontier"


def test_a_goal_may_carry_its_own_tolerance(two_rooms, tmp_path):
    # The same goal 1.5 m ahead, counted reached within navigation's goal
    # tolerance (0.5 m for the paper's robot) and within 0.1 m: the robot
    # drives on until it is that close.
    hphs_sim.register_planner("test_one_pose", pft.OnePose)
    left = []
    for tolerance in (0.0, 0.1):
        cfg = tmp_path / ("one_pose_%g.yaml" % tolerance)
        cfg.write_text("test_one_pose:\n  tolerance: %g\n" % tolerance)
        pft.OnePose.reached.clear()
        sim = hphs_sim.Simulation(two_rooms, planner="test_one_pose", config=[str(cfg)], seed=1, max_time_s=60)
        sim.run()
        assert sim.status == "complete"
        (gx, gy), (x, y) = pft.OnePose.reached[0]
        left.append(((x - gx) ** 2 + (y - gy) ** 2) ** 0.5)
    assert left[0] > 0.3
    assert left[1] < 0.15


def test_a_bad_tolerance_is_a_value_error(two_rooms):
    class BadTolerance:
        name = "test_bad_tolerance"

        def __init__(self, options, context):
            pass

        def plan(self, obs):
            return {"goal": (0.0, 0.0), "tolerance": -1}

    hphs_sim.register_planner("test_bad_tolerance", BadTolerance)
    sim = hphs_sim.Simulation(two_rooms, planner="test_bad_tolerance", seed=1, max_time_s=30)
    with pytest.raises(ValueError, match="tolerance"):
        sim.run()
