"""A frontier planner in Python, on the numpy occupancy map.

The classic recipe (Yamauchi 1997) in a page of numpy: a frontier cell is a
free cell beside an unknown one; frontier cells in a dense patch (not a
stray speck of noise) are candidates; the robot drives to the nearest
candidate that the costmap does not call lethal; a goal that navigation
finds unreachable is never tried again; when no candidate is left the
exploration is done.

It is cheap per cycle, so it can decide once per LiDAR period: while a goal
is being pursued and still borders unknown space, plan() only looks at the
few cells around it; the whole map is searched only when a new goal is due.

Run it from the command line (the class is found on PYTHONPATH or in the
current folder):

    PYTHONPATH=examples/python build/hphs-sim run --world worlds/maze.yaml \\
        --planner py:frontier_planner:FrontierPlanner --out out/py_frontier

or from Python:

    import hphs_sim
    from frontier_planner import FrontierPlanner
    hphs_sim.register_planner("py_frontier", FrontierPlanner)
    sim = hphs_sim.Simulation(hphs_sim.load_scene("worlds/maze.yaml"), planner="py_frontier")
    print(sim.run())
"""

import numpy as np

UNKNOWN, FREE = -1, 0


class FrontierPlanner:
    """nearest dense frontier cell, in Python on the numpy map"""

    name = "py_frontier"  # the name --planner py:frontier_planner:FrontierPlanner registers
    # The keys of its config section (`py_frontier:` in a --config file), with defaults.
    options = {
        "min_cells": 4,          # frontier cells in the 5 x 5 patch around a candidate
        "min_distance_m": 0.8,   # candidates closer to the robot than this come last
        "blacklist_radius_m": 0.6,
        "done_after_cycles": 10, # cycles in a row without a candidate before "done"
    }

    def __init__(self, options, context):
        self.min_cells = options["min_cells"]
        self.min_distance_m = options["min_distance_m"]
        self.blacklist_radius_m = options["blacklist_radius_m"]
        self.done_after_cycles = options["done_after_cycles"]
        self.empty_cycles = 0     # cycles in a row that found no candidate
        self.goal = None          # (x, y) being pursued
        self.blacklist = []       # goals navigation could not reach
        self.frontiers = []       # for debug(): a sample of the last candidates

    # -- the planner interface -------------------------------------------------

    def plan(self, obs):
        for kind, goal in obs.events:
            if kind == "unreachable":
                self.blacklist.append(goal)
            if self.goal is not None and np.allclose(goal, self.goal):
                self.goal = None  # reached or given up: choose again

        if self.goal is not None and obs.navigating and self._still_frontier(obs, self.goal):
            return None  # keep driving to it

        self.goal = self._choose(obs)
        if self.goal is not None:
            self.empty_cycles = 0
            return self.goal
        # The first scans leave no cell free yet (the map needs a few looks to
        # be sure), and a spin can hide a frontier for a moment: done only when
        # nothing has shown up for a while.
        self.empty_cycles += 1
        return "done" if self.empty_cycles >= self.done_after_cycles else None

    def debug(self):
        return {"frontiers": self.frontiers, "target": self.goal}

    # -- the search ------------------------------------------------------------

    @staticmethod
    def _frontier_mask(m):
        """Free cells with an unknown 4-neighbour."""
        unknown = m == UNKNOWN
        near_unknown = np.zeros_like(unknown)
        near_unknown[1:, :] |= unknown[:-1, :]
        near_unknown[:-1, :] |= unknown[1:, :]
        near_unknown[:, 1:] |= unknown[:, :-1]
        near_unknown[:, :-1] |= unknown[:, 1:]
        return (m == FREE) & near_unknown

    def _still_frontier(self, obs, goal):
        """Does the goal's 7 x 7 neighbourhood still hold a frontier cell?"""
        m = obs.map
        cx = int((goal[0] - obs.origin[0]) / obs.resolution)
        cy = int((goal[1] - obs.origin[1]) / obs.resolution)
        if not (3 <= cx < m.shape[1] - 3 and 3 <= cy < m.shape[0] - 3):
            return False
        return bool(self._frontier_mask(m[cy - 3:cy + 4, cx - 3:cx + 4])[1:-1, 1:-1].any())

    def _choose(self, obs):
        m, res = obs.map, obs.resolution
        frontier = self._frontier_mask(m)
        # Frontier cells per 5 x 5 patch, from an integral image.
        f = np.pad(frontier.astype(np.int32), 2)
        s = np.pad(f.cumsum(0).cumsum(1), ((1, 0), (1, 0)))
        patch = s[5:, 5:] - s[:-5, 5:] - s[5:, :-5] + s[:-5, :-5]
        ys, xs = np.nonzero(frontier & (patch >= self.min_cells))
        if len(xs) == 0:
            return None
        # Not where the robot cannot stand.
        passable = np.isfinite(obs.costmap[ys, xs])
        ys, xs = ys[passable], xs[passable]
        px = obs.origin[0] + (xs + 0.5) * res
        py = obs.origin[1] + (ys + 0.5) * res
        keep = np.ones(len(px), dtype=bool)
        for bx, by in self.blacklist:
            keep &= (px - bx) ** 2 + (py - by) ** 2 > self.blacklist_radius_m ** 2
        px, py = px[keep], py[keep]
        if len(px) == 0:
            return None
        d = np.hypot(px - obs.pose[0], py - obs.pose[1])
        d = np.where(d < self.min_distance_m, d + 1e6, d)  # near ones last: little to see there
        i = int(np.argmin(d))
        step = max(1, len(px) // 300)
        self.frontiers = list(zip(px[::step].tolist(), py[::step].tolist()))
        return (float(px[i]), float(py[i]))
