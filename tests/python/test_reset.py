"""Reset determinism: the same seed gives the same episodes, env i of a vector env runs the
episode of seed + i, and a reset without a seed never repeats an earlier episode."""
import numpy as np

import lwrl
from conftest import experiment


def rollout(env, seed, steps=30, action_seed=1):
    rng = np.random.default_rng(action_seed)
    obs, _ = env.reset(seed=seed)
    out = [obs]
    rewards = []
    for _ in range(steps):
        a = rng.uniform(-2, 2, size=env.action_space.shape).astype(np.float32)
        obs, r, _, _, _ = env.step(a)
        out.append(obs)
        rewards.append(r)
    return np.stack(out), np.stack(rewards)


def test_same_seed_same_episodes_other_seed_other_episodes():
    a = lwrl.make("pendulum", num_envs=4)
    b = lwrl.make("pendulum", num_envs=4, num_threads=2)
    oa, ra = rollout(a, 11)
    ob, rb = rollout(b, 11)
    assert np.array_equal(oa, ob) and np.array_equal(ra, rb)  # threads do not matter
    oc, _ = rollout(a, 12)
    assert not np.allclose(oa[0], oc[0])
    od, rd = rollout(a, 11)  # re-seeding the same env repeats its episodes
    assert np.array_equal(oa, od) and np.array_equal(ra, rd)


def test_env_i_runs_the_episode_of_seed_plus_i():
    vec = lwrl.make("pendulum", num_envs=3)
    obs, _ = vec.reset(seed=20)
    for i in range(3):
        single = lwrl.make("pendulum", num_envs=1)
        o, _ = single.reset(seed=20 + i)
        assert np.array_equal(o[0], obs[i])


def test_make_seed_and_unseeded_resets():
    env = lwrl.make("pendulum", num_envs=2, seed=5)
    first, _ = env.reset()
    assert env.seed == 5
    again, _ = lwrl.make("pendulum", num_envs=2).reset(seed=5)
    assert np.array_equal(first, again)
    # Unseeded resets: new episodes (env i: seed 5 + i + k * 2 with k past every episode begun).
    second, _ = env.reset()
    assert env.seed == 7
    third, _ = env.reset()
    assert env.seed == 9
    assert not np.allclose(first, second) and not np.allclose(second, third)
    ref, _ = lwrl.make("pendulum", num_envs=1).reset(seed=8)
    assert np.array_equal(second[1], ref[0])


def test_experiment_seed_is_the_default_and_freeway_is_deterministic():
    path = experiment("i210e/mwr.yaml")
    a = lwrl.make(path, num_envs=2, overrides={"seed": 3, "env.demand_noise": 0.05})
    b = lwrl.make(path, num_envs=2, seed=3, demand_noise=0.05)
    assert a.seed == 3 and b.seed == 3
    oa, ra = rollout(a, None, steps=5)
    ob, rb = rollout(b, None, steps=5)
    assert np.array_equal(oa, ob) and np.array_equal(ra, rb)
    # noisy demand: two seeds, two different days
    assert not np.array_equal(ra[:, 0], ra[:, 1])
