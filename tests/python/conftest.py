"""Shared set-up of the hphs_sim tests: CTest passes the build's package
folder and program (HPHS_PYTHON_DIR, HPHS_SIM_BINARY); by hand they default
to build/ of this checkout:
    /usr/bin/python3 -m pytest tests/python
"""
import os
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
PYTHON_DIR = os.environ.get("HPHS_PYTHON_DIR", os.path.join(ROOT, "build", "python"))
BINARY = os.environ.get("HPHS_SIM_BINARY", os.path.join(ROOT, "build", "hphs-sim"))
EXAMPLES = os.path.join(ROOT, "examples", "python")
sys.path.insert(0, PYTHON_DIR)
sys.path.insert(0, EXAMPLES)
sys.path.insert(0, os.path.dirname(__file__))


def data(*parts):
    return os.path.join(ROOT, *parts)


@pytest.fixture
def two_rooms():
    import hphs_sim
    return hphs_sim.load_scene(data("tests", "data", "two_rooms.yaml"))


@pytest.fixture
def cli_env():
    """The environment a child hphs-sim needs to find the example planners."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([EXAMPLES, os.path.dirname(__file__), env.get("PYTHONPATH", "")])
    return env
