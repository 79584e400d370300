"""ExplorationEnv: hphs-sim as a Gymnasium-style environment.

The API is Gymnasium's ``Env``: ``reset(seed=, options=) -> (obs, info)``,
``step(action) -> (obs, reward, terminated, truncated, info)``,
``observation_space``, ``action_space``, ``render()`` (an RGB array from the
renderer of map.png and the videos) and ``close()``. Gymnasium is not a
dependency: where it is importable the class derives from ``gymnasium.Env``
and uses ``gymnasium.spaces`` (so ``gymnasium.utils.env_checker.check_env``
applies); otherwise it duck-types the same API with hphs_sim.spaces.

Actions (``action_mode``):
  ``"velocity"``  ``[v, w]`` (m/s, rad/s), driven for one LiDAR period (0.1 s);
  ``"goal"``      ``[x, y]`` (m), handed to the built-in navigation, which
                  drives until it reaches the goal, finds it unreachable, or
                  ``goal_budget_s`` of simulated time passes.

Observations (a dict; copies, yours to keep):
  ``map``   int8 (H, W): -1 unknown, 0 free, 100 occupied, over the scene's
            bounds plus ``map_margin_m``, row 0 at the lowest y
            (``info["map_origin"]`` and ``info["map_resolution"]`` place it);
  ``scan``  float32 (16, 360): the LiDAR's ranges in m, -1 where no return;
  ``pose``  float32 (3,): x, y (m), yaw (rad).

Reward per step (documented, configurable):
  ``area_reward * new_area_m2 - distance_cost * distance_m - collision_cost * new_collisions``
where ``new_area_m2`` is the observable area (what this robot could ever
map, the figure completion is measured against) that became known during
the step, and ``distance_m`` the distance driven during it. Defaults: 1.0
per m^2, 0.1 per m, 0.

Episode end: ``terminated`` when the map holds ``completion_target`` of the
observable area (default 0.99); ``truncated`` when simulated time reaches
``max_time_s`` or the run's watchdog calls it stuck (no new area for
sim.stuck_timeout_s).
"""

import math

import numpy as np

from . import _core

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gym
    from gymnasium import spaces as _spaces

    _Base = _gym.Env
except ImportError:
    from . import spaces as _spaces

    _Base = object


class ExplorationEnv(_Base):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, world, action_mode="velocity", config=(), robot="", max_time_s=300.0,
                 area_reward=1.0, distance_cost=0.1, collision_cost=0.0, goal_budget_s=30.0,
                 completion_target=0.99, map_margin_m=1.0, render_mode=None, seed=1):
        if action_mode not in ("velocity", "goal"):
            raise ValueError("action_mode: 'velocity' or 'goal', not %r" % (action_mode,))
        if render_mode not in (None, "rgb_array"):
            raise ValueError("render_mode: None or 'rgb_array', not %r" % (render_mode,))
        self.world = world if isinstance(world, _core.World) else _core.load_scene(str(world))
        self.action_mode = action_mode
        self.render_mode = render_mode
        self.area_reward = float(area_reward)
        self.distance_cost = float(distance_cost)
        self.collision_cost = float(collision_cost)
        self.goal_budget_s = float(goal_budget_s)
        self.completion_target = float(completion_target)
        self._config = list(config)
        self._robot = robot
        self._max_time_s = float(max_time_s)
        self._seed = int(seed)
        self._episodes = 0
        self._start = None
        self._sim = _core.Simulation(self.world, config=self._config, robot=robot, seed=self._seed,
                                     max_time_s=self._max_time_s)

        # The fixed map frame: the scene's bounds plus a margin, on the map's lattice.
        res = self._sim.map_resolution
        x0, y0, x1, y1 = self.world.bounds
        self._gx0 = int(math.floor((x0 - map_margin_m) / res))
        self._gy0 = int(math.floor((y0 - map_margin_m) / res))
        self._w = int(math.ceil((x1 + map_margin_m) / res)) - self._gx0
        self._h = int(math.ceil((y1 + map_margin_m) / res)) - self._gy0
        self.map_origin = (self._gx0 * res, self._gy0 * res)
        self.map_resolution = res

        vmax, wmax = self._sim.limits
        r = self._sim.max_range_m
        big = np.float32(1e4)
        self.observation_space = _spaces.Dict({
            "map": _spaces.Box(low=-1, high=100, shape=(self._h, self._w), dtype=np.int8),
            "scan": _spaces.Box(low=-1.0, high=np.float32(r), shape=self._sim.scan.shape, dtype=np.float32),
            "pose": _spaces.Box(low=np.array([-big, -big, -np.pi], dtype=np.float32),
                                high=np.array([big, big, np.pi], dtype=np.float32), dtype=np.float32),
        })
        if action_mode == "velocity":
            self.action_space = _spaces.Box(low=np.array([-vmax, -wmax], dtype=np.float32),
                                            high=np.array([vmax, wmax], dtype=np.float32), dtype=np.float32)
        else:
            self.action_space = _spaces.Box(low=np.array([x0, y0], dtype=np.float32),
                                            high=np.array([x1, y1], dtype=np.float32), dtype=np.float32)

    # -- the API ---------------------------------------------------------

    def reset(self, seed=None, options=None):
        """Starts an episode. ``seed`` seeds the sensor noise (and the spaces'
        samplers); without one, episode k of this env uses seed + k, so a
        sequence of episodes is reproducible. ``options``: ``{"start": (x, y[, yaw])}``."""
        if _Base is not object:
            super().reset(seed=seed)
        if seed is not None:
            self._seed = int(seed)
            self._episodes = 0
            self.action_space.seed(int(seed))
            self.observation_space.seed(int(seed))
        episode_seed = self._seed + self._episodes
        self._episodes += 1
        start = (options or {}).get("start")
        if start is not None and start != self._start:
            self._start = start
            self._sim = _core.Simulation(self.world, config=self._config, robot=self._robot, seed=episode_seed,
                                         max_time_s=self._max_time_s, start=list(start))
        else:
            self._sim.reset(episode_seed)
        self._area = self._sim.explored_area_m2
        self._distance = self._sim.distance_m
        self._collisions = self._sim.collisions
        return self._observation(), self._info()

    def step(self, action):
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (2,):
            raise ValueError("action: expected 2 numbers, got shape %s" % (np.shape(action),))
        info_extra = {}
        if self.action_mode == "velocity":
            low, high = self.action_space.low, self.action_space.high
            v, w = np.clip(a, low, high)
            self._sim.step(float(v), float(w))
        else:
            info_extra["navigation"] = self._sim.navigate((float(a[0]), float(a[1])), self.goal_budget_s)
        area, dist, coll = self._sim.explored_area_m2, self._sim.distance_m, self._sim.collisions
        reward = (self.area_reward * (area - self._area) - self.distance_cost * (dist - self._distance)
                  - self.collision_cost * (coll - self._collisions))
        self._area, self._distance, self._collisions = area, dist, coll
        completion = self._sim.completion
        terminated = completion >= self.completion_target or self._sim.status == "complete"
        truncated = (not terminated) and self._sim.finished
        info = self._info()
        info.update(info_extra)
        return self._observation(), float(reward), bool(terminated), bool(truncated), info

    def render(self):
        """The map so far, the trajectory, the robot and its LiDAR slice: an RGB
        uint8 array (H, W, 3) drawn by the renderer of map.png."""
        return self._sim.render("%s | t %.1f s | completion %.1f %%" % (
            self.world.name, self._sim.time_s, 100.0 * self._sim.completion))

    def close(self):
        self._sim = None

    # -- helpers -----------------------------------------------------------

    @property
    def simulation(self):
        """The hphs_sim.Simulation underneath (metrics, write(out_dir), ...)."""
        return self._sim

    def _observation(self):
        sim = self._sim
        out = np.full((self._h, self._w), -1, dtype=np.int8)
        m = sim.map
        ox, oy = sim.map_origin
        res = self.map_resolution
        mx, my = int(round(ox / res)), int(round(oy / res))
        # The overlap of the map's window and the fixed frame, in each one's cells.
        x0, y0 = max(mx, self._gx0), max(my, self._gy0)
        x1, y1 = min(mx + m.shape[1], self._gx0 + self._w), min(my + m.shape[0], self._gy0 + self._h)
        if x1 > x0 and y1 > y0:
            out[y0 - self._gy0:y1 - self._gy0, x0 - self._gx0:x1 - self._gx0] = m[y0 - my:y1 - my, x0 - mx:x1 - mx]
        pose = sim.pose.astype(np.float32)
        pose[2] = np.float32(math.atan2(math.sin(pose[2]), math.cos(pose[2])))
        return {"map": out, "scan": np.array(sim.scan, dtype=np.float32), "pose": pose}

    def _info(self):
        sim = self._sim
        return {"completion": sim.completion, "distance_m": sim.distance_m, "sim_time_s": sim.time_s,
                "explored_area_m2": sim.explored_area_m2, "collisions": sim.collisions, "status": sim.status,
                "map_origin": self.map_origin, "map_resolution": self.map_resolution}
