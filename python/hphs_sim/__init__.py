"""hphs_sim: the hphs-sim exploration simulator from Python.

Scenes (``load_scene``, ``generate``), a steppable closed loop
(``Simulation``), numpy observations, the metrics of ``summary.json``, the
outputs of ``hphs-sim run`` (``Simulation.write``), planners written in
Python (``register_planner``) and a Gymnasium-style environment
(``hphs_sim.env.ExplorationEnv``).

Errors in what you give (a file, a key, a value) raise ``InputError`` (a
``ValueError``) with the message the command line prints: file, line, key.
A failing write raises ``OutputError`` (an ``OSError``).
"""

import importlib
import importlib.util
import os
import sys

from . import _core
from ._core import InputError, Observation, OutputError, Simulation, World, generate, load_scene, planners

__all__ = [
    "InputError", "Observation", "OutputError", "Simulation", "World", "generate", "load_scene", "planners",
    "register_planner",
]


def register_planner(name, cls, summary=""):
    """Adds the Python planner class ``cls`` to the planner registry as ``name``.

    Afterwards ``Simulation(world, planner=name)`` runs it in the same closed
    loop, navigation, metrics and outputs as a C++ planner. The class:

    - ``options`` (optional class attribute): a dict of its config keys and
      defaults (bool, int, float or str); a config file's ``name:`` section
      sets them, strictly (unknown keys and wrong types fail naming file,
      line and key);
    - ``__init__(self, options, context)``: ``options`` a dict, ``context`` a
      dict of the robot's and sensor's figures (``robot_radius_m``,
      ``max_speed_mps``, ``lidar_max_range_m``, ``mapping_range_m``,
      ``resolution_m``, ``lethal_radius_m``);
    - ``plan(self, obs)``: called once per LiDAR period with an
      ``Observation``; returns a goal ``(x, y)`` (or ``{"goal": (x, y),
      "look": True}``, and ``"tolerance": m`` to count it reached only
      that close instead of within navigation's goal tolerance), ``None``
      to keep going, or ``"done"``;
    - ``debug(self)`` (optional): ``{"frontiers": [(x, y), ...], "target":
      (x, y)}`` for map.png and videos.

    Registering the same class under the same name again does nothing; a
    name another planner holds raises InputError.
    """
    if not isinstance(name, str):
        raise TypeError("register_planner: name must be a str")
    if not isinstance(cls, type):
        raise TypeError("register_planner: cls must be a class")
    origin = "python:%s.%s" % (cls.__module__, cls.__qualname__)
    _core._register_planner(name, cls, summary or (cls.__doc__ or "").strip().split("\n")[0], origin)
    return cls


def _load_spec(spec):
    """For ``hphs-sim run --planner py:SPEC``: imports ``module:Class`` or
    ``path/file.py:Class``, registers the class under its ``name`` attribute
    (else its class name) and returns that name."""
    module_name, sep, class_name = spec.rpartition(":")
    if not sep or not module_name or not class_name:
        raise InputError("expected py:module:Class or py:path/file.py:Class, got 'py:%s'" % spec)
    if module_name.endswith(".py"):
        if not os.path.isfile(module_name):
            raise InputError("%s: no such file" % module_name)
        mod_id = "_hphs_planner_" + os.path.splitext(os.path.basename(module_name))[0]
        loader_spec = importlib.util.spec_from_file_location(mod_id, module_name)
        module = importlib.util.module_from_spec(loader_spec)
        sys.modules[mod_id] = module
        loader_spec.loader.exec_module(module)
    else:
        if importlib.util.find_spec(module_name.split(".")[0]) is None:
            raise InputError("no Python module '%s' (looked in the current folder and PYTHONPATH)" % module_name)
        module = importlib.import_module(module_name)
    cls = getattr(module, class_name, None)
    if not isinstance(cls, type):
        raise InputError("%s: no class '%s'" % (module_name, class_name))
    name = getattr(cls, "name", cls.__name__)
    register_planner(name, cls)
    return name
