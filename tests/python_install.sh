#!/bin/bash
# hphs_sim from a `cmake --install` prefix (the one example_plugin.sh made):
# the module imports from PREFIX/lib/python3/dist-packages and runs, and the
# installed hphs-sim runs a Python planner through its installed bridge,
# while the program itself links no libpython.
#   python_install.sh SCRATCH SOURCE_DIR PYTHON
set -euo pipefail
scratch=$1 src=$2 python=$3
prefix=$scratch/prefix
site=$prefix/lib/python3/dist-packages
fail() { echo "python_install: $*" >&2; exit 1; }
[ -f "$site/hphs_sim/__init__.py" ] || fail "no $site/hphs_sim (cmake --install did not install the module)"
ls "$site"/hphs_sim/_core*.so >/dev/null || fail "no extension in $site/hphs_sim"
[ -f "$prefix/lib/hphs_sim/libhphs_python.so" ] || fail "no installed bridge libhphs_python.so"
if ldd "$prefix/bin/hphs-sim" | grep -q libpython; then fail "the installed hphs-sim links libpython"; fi
cd "$scratch"
PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 "$python" - "$prefix" "$src" <<'PY'
import os, sys
prefix, src = sys.argv[1], sys.argv[2]
import hphs_sim
assert hphs_sim.__file__.startswith(prefix), hphs_sim.__file__
from hphs_sim.env import ExplorationEnv
sim = hphs_sim.Simulation(hphs_sim.load_scene(os.path.join(src, "tests/data/two_rooms.yaml")), planner="frontier",
                          seed=1, max_time_s=120)
m = sim.run()
assert m["status"] == "complete", m
env = ExplorationEnv(os.path.join(src, "tests/data/two_rooms.yaml"), max_time_s=2)
obs, info = env.reset(seed=1)
assert obs["scan"].shape == (16, 360)
print("python_install: imported from", os.path.dirname(hphs_sim.__file__), "and explored two_rooms")
PY
rm -rf "$scratch/py_run"
PYTHONPATH="$src/examples/python" "$prefix/bin/hphs-sim" run --world "$src/tests/data/two_rooms.yaml" \
  --planner py:frontier_planner:FrontierPlanner --seed 1 --no-render --quiet --out "$scratch/py_run" ||
  fail "the installed hphs-sim did not run the Python planner to completion (exit $?)"
grep -q '"planner": "py_frontier"' "$scratch/py_run/summary.json" || fail "summary.json does not name py_frontier"
echo "python_install: the installed hphs-sim ran py:frontier_planner:FrontierPlanner to completion"
