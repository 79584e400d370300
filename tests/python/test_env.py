"""ExplorationEnv against the Gymnasium Env contract, checked by hand
(gymnasium is not packaged for Debian); gymnasium's own check_env where it
is importable."""
import numpy as np
import pytest

import hphs_sim
from conftest import data
from hphs_sim.env import ExplorationEnv

WORLD = data("tests", "data", "two_rooms.yaml")


def check_obs(env, obs):
    assert isinstance(obs, dict) and set(obs) == {"map", "scan", "pose"}
    space = env.observation_space
    for key in obs:
        assert obs[key].shape == space[key].shape, key
        assert obs[key].dtype == space[key].dtype, key
    assert space.contains(obs)


def test_spaces_and_reset():
    env = ExplorationEnv(WORLD, max_time_s=20)
    obs, info = env.reset(seed=1)
    check_obs(env, obs)
    assert isinstance(info, dict) and 0.0 <= info["completion"] <= 1.0
    assert env.action_space.shape == (2,) and env.action_space.dtype == np.float32
    assert obs["scan"].shape == (16, 360)
    assert (obs["map"] != -1).any()
    # Observations are copies: the next step does not change them.
    kept = obs["scan"].copy()
    env.step(np.array([0.0, 1.0], dtype=np.float32))
    assert np.array_equal(kept, obs["scan"])


def test_random_velocity_episode():
    env = ExplorationEnv(WORLD, max_time_s=15)
    obs, info0 = env.reset(seed=4)
    env.action_space.seed(4)
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert isinstance(reward, float) and isinstance(terminated, bool) and isinstance(truncated, bool)
        check_obs(env, obs)
        total += reward
        steps += 1
        if terminated or truncated:
            break
    # 15 s of 0.1 s periods: the time limit truncates, it does not terminate.
    assert truncated and not terminated and info["status"] == "timeout"
    assert steps == pytest.approx(150, abs=1)
    # The rewards add up to the new area minus 0.1 per metre driven.
    expected = info["explored_area_m2"] - info0["explored_area_m2"] - 0.1 * info["distance_m"]
    assert total == pytest.approx(expected, abs=1e-6)
    assert info["explored_area_m2"] > info0["explored_area_m2"]
    img = env.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    env.close()


def test_goal_episode_terminates_on_completion():
    env = ExplorationEnv(WORLD, action_mode="goal", max_time_s=300, goal_budget_s=40, completion_target=0.5)
    obs, info = env.reset(seed=2)
    assert env.action_space.shape == (2,)
    x0, y0, x1, y1 = env.world.bounds
    rng = np.random.default_rng(0)
    terminated = truncated = False
    results = set()
    for _ in range(40):
        goal = rng.uniform([x0 + 1, y0 + 1], [x1 - 1, y1 - 1]).astype(np.float32)
        obs, reward, terminated, truncated, info = env.step(goal)
        check_obs(env, obs)
        results.add(info["navigation"])
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert info["completion"] >= 0.5
    assert results <= {"reached", "unreachable", "budget", "complete", "timeout", "stuck"}


def test_seeding_is_reproducible():
    def episode(seed):
        env = ExplorationEnv(WORLD, max_time_s=5)
        obs, _ = env.reset(seed=seed)
        env.action_space.seed(seed)
        out = [obs]
        for _ in range(20):
            out.append(env.step(env.action_space.sample())[0])
        return out

    a, b, c = episode(11), episode(11), episode(12)
    for x, y in zip(a, b):
        for k in x:
            assert np.array_equal(x[k], y[k]), k
    assert any(not np.array_equal(x["scan"], y["scan"]) for x, y in zip(a, c))


def test_reset_without_seed_moves_on_and_start_option():
    env = ExplorationEnv(WORLD, max_time_s=5)
    env.reset(seed=5)
    s1 = env.simulation.seed
    env.reset()
    assert env.simulation.seed == s1 + 1
    x, y, _ = env.world.start
    obs, _ = env.reset(seed=5, options={"start": (x + 0.5, y, 0.0)})
    assert obs["pose"][0] == pytest.approx(x + 0.5, abs=1e-4)


def test_bad_arguments():
    with pytest.raises(ValueError, match="action_mode"):
        ExplorationEnv(WORLD, action_mode="teleport")
    env = ExplorationEnv(WORLD, max_time_s=5)
    env.reset(seed=1)
    with pytest.raises(ValueError, match="2 numbers"):
        env.step([1.0, 2.0, 3.0])


@pytest.mark.parametrize("action_mode", ["velocity", "goal"])
def test_gymnasium_check_env(action_mode):
    gymnasium = pytest.importorskip("gymnasium")
    from gymnasium.utils.env_checker import check_env
    env = ExplorationEnv(WORLD, action_mode=action_mode, max_time_s=10)
    assert isinstance(env, gymnasium.Env)
    check_env(env, skip_render_check=False)
