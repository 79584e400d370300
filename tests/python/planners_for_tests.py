"""Small Python planners the tests run (not examples)."""


class Raises:
    """raises in plan() after a few cycles"""
    name = "test_raises"

    def __init__(self, options, context):
        self.cycles = 0

    def plan(self, obs):
        self.cycles += 1
        if self.cycles > 3:
            return explode(obs.time_s)
        return None


def explode(t):
    raise RuntimeError("deliberate failure at t=%.1f" % t)


class BadAnswer:
    """answers with something that is not a decision"""
    name = "test_bad_answer"

    def __init__(self, options, context):
        pass

    def plan(self, obs):
        return "somewhere"


class Spin:
    """keeps going forever, with options"""
    name = "test_spin"
    options = {"radius_m": 1.5, "laps": 2, "verbose": False, "label": "x"}

    def __init__(self, options, context):
        self.options = options
        self.context = context

    def plan(self, obs):
        return None


class OnePose:
    """drives to one goal, counted reached within options["tolerance"]
    (0: navigation's own), then says done; keeps the pose it was reached at"""
    name = "test_one_pose"
    options = {"tolerance": 0.0, "dx": 1.5, "dy": 0.0}
    reached = []  # (goal, pose when reached), one per run

    def __init__(self, options, context):
        self.options = options
        self.goal = None

    def plan(self, obs):
        for kind, *_ in obs.events:
            if kind == "reached":
                OnePose.reached.append((self.goal, (float(obs.pose[0]), float(obs.pose[1]))))
                return "done"
        if self.goal is not None:
            return None
        self.goal = (float(obs.pose[0]) + self.options["dx"], float(obs.pose[1]) + self.options["dy"])
        goal = {"goal": self.goal}
        if self.options["tolerance"] > 0:
            goal["tolerance"] = self.options["tolerance"]
        return goal
