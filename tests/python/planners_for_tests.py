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
