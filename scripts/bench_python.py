#!/usr/bin/python3
"""The Python API's figures, as a section of results/bench.md (stdout):

- the per-step overhead of the binding: Simulation.step(v, w) from Python
  with the observations read (map, scan, 2-D scan, pose), minus the time
  the same calls spent inside the C++ loop;
- ExplorationEnv.step with velocity actions on indoor 1: steps per second
  and the real-time factor (simulated over wall time);
- the example Python frontier planner (examples/python/frontier_planner.py)
  against the C++ frontier planner on the paper's four scenes, seeds 1-3,
  both through `hphs-sim run`: completion, distance, real-time factor.

Run by scripts/bench.sh; alone:  /usr/bin/python3 scripts/bench_python.py [BUILD_DIR]
"""
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
BUILD = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else os.path.join(ROOT, "build")
sys.path.insert(0, os.path.join(BUILD, "python"))
import numpy as np  # noqa: E402

import hphs_sim  # noqa: E402
from hphs_sim.env import ExplorationEnv  # noqa: E402

SCENES = ["maze", "office", "indoor_1", "indoor_2"]
SEEDS = [1, 2, 3]


def binding_overhead(world, steps=300, reps=5):
    """Per step: the Python loop's wall time minus the time step() spent in
    the C++ loop (measured inside the binding around Session::run_scan_cycle),
    so the figure is the binding's alone, whatever the machine's noise."""
    overhead, cpp = [], []
    for _ in range(reps):
        a = hphs_sim.Simulation(world, seed=1, max_time_s=3600)
        t0 = time.perf_counter()
        for _ in range(steps):
            a.step(0.3, 0.4)
            a.map, a.scan, a.scan_2d, a.pose
        t_py = time.perf_counter() - t0
        overhead.append((t_py - a._loop_s) / steps * 1e6)
        cpp.append(a._loop_s / steps * 1e6)
    return statistics.median(overhead), statistics.median(cpp)


def env_speed(path, steps=1500):
    env = ExplorationEnv(path, max_time_s=3600)
    env.reset(seed=1)
    env.action_space.seed(1)
    actions = [env.action_space.sample() for _ in range(steps)]
    sim_s = 0.0
    t0 = time.perf_counter()
    for a in actions:
        obs, reward, terminated, truncated, info = env.step(a)
        if terminated or truncated:
            sim_s += info["sim_time_s"]
            env.reset()
    wall = time.perf_counter() - t0
    sim_s += env.simulation.time_s
    return steps / wall, sim_s / wall


def run(binary, scene, planner, seed, out, env):
    subprocess.run([binary, "run", "--world", os.path.join(ROOT, "worlds", scene + ".yaml"), "--planner", planner,
                    "--seed", str(seed), "--no-render", "--quiet", "--out", out], env=env, check=False)
    s = json.load(open(os.path.join(out, "summary.json")))
    t = json.load(open(os.path.join(out, "timing.json")))
    return s, t


def main():
    binary = os.path.join(BUILD, "hphs-sim")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.join(ROOT, "examples", "python")
    lines = ["", "## Python API (hphs_sim, scripts/bench_python.py)", ""]
    lines.append("Made by `scripts/bench_python.py` (run by `scripts/bench.sh`) on %s, %d cores, Python %s, "
                 "one process at a time, load average %.1f at the start (other work shares the machine: "
                 "compare figures of one table, not across tables); date %s." % (
                     platform.machine(), os.cpu_count(), platform.python_version(), os.getloadavg()[0],
                     time.strftime("%Y-%m-%d")))
    lines.append("")
    w1 = hphs_sim.load_scene(os.path.join(ROOT, "worlds", "indoor_1.yaml"))
    over, cpp = binding_overhead(w1)
    sps, rtf = env_speed(os.path.join(ROOT, "worlds", "indoor_1.yaml"))
    lines += ["| figure (indoor 1) | value | target |", "|---|---|---|",
              "| one LiDAR period in the C++ loop (5 ticks, scan, map, costmap) | %.0f us | |" % cpp,
              "| binding overhead per `Simulation.step(v, w)` with map, scan, 2-D scan and pose read "
              "(median of 5 x 300 steps) | %.1f us | <= 20 us |" % over,
              "| `ExplorationEnv.step`, velocity actions, observations copied | %.0f steps/s, %.0f x real time "
              "| >= 50 x |" % (sps, rtf), ""]
    rows, cpp_rtf, py_rtf = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for scene in SCENES:
            for seed in SEEDS:
                c, ct = run(binary, scene, "frontier", seed, os.path.join(tmp, "c-%s-%d" % (scene, seed)), env)
                p, pt = run(binary, scene, "py:frontier_planner:FrontierPlanner", seed,
                            os.path.join(tmp, "p-%s-%d" % (scene, seed)), env)
                cpp_rtf.append(ct["real_time_factor"])
                py_rtf.append(pt["real_time_factor"])
                rows.append("| %s | %d | %s, %.3f, %.1f m, %.0f | %s, %.3f, %.1f m, %.0f | %.0f %% |" % (
                    scene, seed, c["status"], c["completion"], c["distance_m"], ct["real_time_factor"],
                    p["status"], p["completion"], p["distance_m"], pt["real_time_factor"],
                    100.0 * pt["real_time_factor"] / ct["real_time_factor"]))
    lines += ["The example Python frontier planner (one `plan(obs)` per LiDAR period) beside the C++ frontier "
              "planner, both through `hphs-sim run --no-render`: status, completion, distance, real-time factor.",
              "",
              "| scene | seed | C++ `frontier` | Python `py_frontier` | Python RTF / C++ RTF |",
              "|---|---|---|---|---|"] + rows
    ratio = [p / c for p, c in zip(py_rtf, cpp_rtf)]
    lines += ["| all | 1-3 | mean RTF %.0f | mean RTF %.0f | mean %.0f %%, lowest %.0f %% (target >= 50 %%) |" % (
        statistics.mean(cpp_rtf), statistics.mean(py_rtf), 100 * statistics.mean(ratio), 100 * min(ratio)), ""]
    print("\n".join(lines))


if __name__ == "__main__":
    main()
