"""Simulation: observations (shapes, dtypes, views), stepping, navigation,
metrics, outputs, and determinism."""
import json
import os
import subprocess

import numpy as np
import pytest

import hphs_sim
from conftest import BINARY, data

SUMMARY_KEYS = ["scene", "planner", "robot", "seed", "status", "sim_time_s", "distance_m", "explored_area_m2",
                "gt_area_m2", "completion", "free_area_m2", "completion_free", "exploration_rate_m2_per_m",
                "t90_s", "t95_s", "t99_s", "d99_m", "collisions", "collisions_mapped", "collisions_unmapped", "planner_cycles",
                "final_pose_error_m", "final_heading_error_deg", "rms_position_error_m", "map_occupied_accuracy",
                "map_free_accuracy", "scan_matches", "scans_refused", "stalls"]


def test_observation_shapes_and_dtypes(two_rooms):
    sim = hphs_sim.Simulation(two_rooms, seed=1, max_time_s=30)
    sim.step(0.3, 0.0)
    m = sim.map
    assert m.dtype == np.int8 and m.ndim == 2
    assert set(np.unique(m)) <= {-1, 0, 100}
    assert (m == 0).any() and (m == 100).any()
    assert isinstance(sim.map_resolution, float) and sim.map_resolution > 0
    ox, oy = sim.map_origin
    assert isinstance(ox, float) and isinstance(oy, float)
    assert sim.scan.shape == (16, 360) and sim.scan.dtype == np.float32
    assert sim.scan_2d.shape == (360,) and sim.scan_2d.dtype == np.float32
    assert sim.scan_azimuth.shape == (360,) and sim.scan_elevation.shape == (16,)
    assert sim.pose.shape == (3,) and sim.pose.dtype == np.float64
    c = sim.costmap
    assert c.shape == m.shape and c.dtype == np.float32
    assert np.isinf(c).any() and (c[np.isfinite(c)] >= 0).all()
    # The robot stands on a free cell of its own map.
    x, y = sim.pose[:2]
    gx = int((x - ox) // sim.map_resolution)
    gy = int((y - oy) // sim.map_resolution)
    assert m[gy, gx] == 0


def test_metrics_use_summary_names(two_rooms):
    sim = hphs_sim.Simulation(two_rooms, seed=1, max_time_s=5)
    assert list(sim.metrics) == SUMMARY_KEYS
    assert sim.metrics["status"] == "running"
    sim.run()
    assert sim.metrics["status"] == "timeout"
    assert sim.metrics["sim_time_s"] == pytest.approx(5.0)


def test_scan_view_is_read_only_and_follows_the_session(two_rooms):
    sim = hphs_sim.Simulation(two_rooms, seed=1, max_time_s=30)
    view = sim.scan
    assert not view.flags.writeable
    with pytest.raises(ValueError):
        view[0, 0] = 1.0
    before = view.copy()
    sim.step(0.0, 1.0)  # turning: every column sees something else
    assert np.shares_memory(view, sim.scan)  # no copy: the same buffer, updated in place
    assert not np.array_equal(before, view)
    sim.reset()
    # The old session's buffer lives as long as its view does.
    assert view.shape == (16, 360) and np.isfinite(view).all()
    assert not np.shares_memory(view, sim.scan)


def test_map_view_is_read_only_and_stays_valid(two_rooms):
    sim = hphs_sim.Simulation(two_rooms, seed=1, max_time_s=60)
    first = sim.map
    assert not first.flags.writeable
    with pytest.raises(ValueError):
        first[0, 0] = 0
    known = int((first != -1).sum())
    for _ in range(30):
        sim.step(0.5, 0.3)
    later = sim.map
    assert int((later != -1).sum()) > known
    # An earlier view is still readable (a frozen copy if the window grew).
    assert int((first != -1).sum()) >= known
    # Read after every step, the mirror is kept up to date from the mapper's
    # changes; read once at the end, it is made from scratch: the same map.
    again = hphs_sim.Simulation(two_rooms, seed=1, max_time_s=60)
    incremental = None
    for _ in range(30):
        again.step(0.5, 0.3)
        incremental = again.map
    assert np.array_equal(later, incremental)
    assert np.shares_memory(incremental, again.map)  # no new buffer without a window growth


def test_step_arguments(two_rooms):
    sim = hphs_sim.Simulation(two_rooms, seed=1, max_time_s=30)
    with pytest.raises(hphs_sim.InputError, match="both"):
        sim.step(0.5)
    with pytest.raises(hphs_sim.InputError, match="finite"):
        sim.step(float("nan"), 0.0)
    t = sim.time_s
    sim.step(0.2, 0.0)
    assert sim.time_s == pytest.approx(t + sim.period_s)


def test_navigate_reaches_a_goal(two_rooms):
    sim = hphs_sim.Simulation(two_rooms, seed=1, max_time_s=120)
    x, y, _ = two_rooms.start
    for _ in range(10):
        sim.step(0.0, 0.0)  # look first: navigation plans on the map
    assert sim.navigate((x + 1.0, y), budget_s=30) == "reached"
    assert np.hypot(sim.pose[0] - (x + 1.0), sim.pose[1] - y) < 0.6
    assert sim.distance_m > 0.5
    assert sim.navigate((1e3, 1e3), budget_s=10) in ("unreachable", "budget")


def test_run_with_a_cpp_planner_matches_the_cli(two_rooms, tmp_path):
    """The module's run and write are the command line's: byte-identical files."""
    sim = hphs_sim.Simulation(two_rooms, planner="frontier", seed=2, max_time_s=120)
    m = sim.run()
    assert m["planner"] == "frontier" and m["status"] in ("complete", "timeout", "stuck")
    sim.write(str(tmp_path / "py"))
    code = subprocess.call([BINARY, "run", "--world", data("tests", "data", "two_rooms.yaml"), "--planner", "frontier",
                            "--seed", "2", "--max-time", "120", "--quiet", "--out", str(tmp_path / "cli")])
    assert code in (0, 3, 4)
    files = ["summary.json", "trajectory.csv", "coverage.csv", "map.pgm", "map.yaml"]
    # config_used.yaml lists every registered planner's options: the same
    # only while this process has no Python planners (CTest runs this file alone).
    if not any(p.startswith("test_") or p.startswith("py_") for p in hphs_sim.planners()):
        files.append("config_used.yaml")
    for f in files:
        a = (tmp_path / "py" / f).read_bytes()
        b = (tmp_path / "cli" / f).read_bytes()
        assert a == b, f
    assert (tmp_path / "py" / "map.png").stat().st_size > 1000
    assert json.loads((tmp_path / "py" / "summary.json").read_text())["completion"] == pytest.approx(
        m["completion"], abs=1e-5)


def test_same_seed_twice_is_byte_identical(two_rooms, tmp_path):
    for k in (1, 2):
        sim = hphs_sim.Simulation(two_rooms, planner="hphs", config=[data("configs", "hphs.yaml")], seed=7,
                                  max_time_s=40)
        sim.run()
        sim.write(str(tmp_path / str(k)), render=False)
    for f in ["summary.json", "map.pgm", "trajectory.csv", "coverage.csv"]:
        assert (tmp_path / "1" / f).read_bytes() == (tmp_path / "2" / f).read_bytes(), f
    # reset(seed) starts the same run again.
    sim = hphs_sim.Simulation(two_rooms, seed=3, max_time_s=30)
    for _ in range(20):
        sim.step(0.4, 0.2)
    a = (sim.map.copy(), sim.scan.copy(), sim.pose)
    sim.reset(3)
    for _ in range(20):
        sim.step(0.4, 0.2)
    assert np.array_equal(a[0], sim.map) and np.array_equal(a[1], sim.scan) and np.array_equal(a[2], sim.pose)


def test_write_refuses_what_it_did_not_write(two_rooms, tmp_path):
    sim = hphs_sim.Simulation(two_rooms, seed=1, max_time_s=2)
    sim.run()
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("keep me")
    with pytest.raises(hphs_sim.InputError, match="out_dir"):
        sim.write(str(tmp_path / "mine"), overwrite=True)
    assert (tmp_path / "mine" / "notes.txt").read_text() == "keep me"
    sim.write(str(tmp_path / "run"), render=False)
    sim.write(str(tmp_path / "run"), overwrite=True, render=False)  # its own folder: replaced
    assert not os.path.exists(str(tmp_path / "run.partial"))


def test_config_errors_name_file_line_key(two_rooms, tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text("sim:\n  max_time_s: 10\n  no_such_key: 3\n")
    with pytest.raises(hphs_sim.InputError) as e:
        hphs_sim.Simulation(two_rooms, config=[str(cfg)])
    assert str(cfg) in str(e.value) and "no_such_key" in str(e.value) and ":3" in str(e.value)
    with pytest.raises(hphs_sim.InputError, match="unknown planner 'nope'"):
        hphs_sim.Simulation(two_rooms, planner="nope")


def test_render_is_an_rgb_array(two_rooms):
    sim = hphs_sim.Simulation(two_rooms, seed=1, max_time_s=10)
    sim.step(0.3, 0.1)
    img = sim.render("t")
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert img.shape[0] > 50 and img.shape[1] > 50
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 3
