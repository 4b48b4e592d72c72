"""An exported TorchScript policy run from Python: the same actions as the module evaluated by
Python's torch, and the same episode returns as `lwrl eval --policy`."""
import csv

import numpy as np
import pytest

import lwrl
from conftest import experiment


@pytest.fixture(scope="module")
def policy_file(tmp_path_factory):
    from conftest import run_cli
    run = tmp_path_factory.mktemp("run")
    code, _, err = run_cli("train", experiment("pendulum/ppo_clip.yaml"), "--set",
                           "train.iterations=1", "--set", "train.batch_size=400", "--set",
                           "train.num_envs=2", "--set", "train.eval_every=0", "--no-eval",
                           "--out", run / "r")
    assert code == 0, err
    code, _, err = run_cli("export", run / "r")
    assert code == 0, err
    return run / "r" / "policy.pt"


def test_actions_equal_torchs_forward_of_the_module(policy_file):
    torch = pytest.importorskip("torch")
    env = lwrl.make("pendulum", num_envs=5)
    pol = lwrl.controllers.policy(env, policy_file)
    obs, _ = env.reset(seed=3)
    module = torch.jit.load(str(policy_file))
    with torch.no_grad():
        ref = module(torch.from_numpy(obs)).numpy()
    a = pol(obs)
    assert a.shape == (5, 1) and a.dtype == np.float32
    assert np.array_equal(a, ref)
    assert env.action_space.contains(a)


def test_returns_equal_lwrl_eval(cli, tmp_path, policy_file):
    exp, seed, episodes = experiment("pendulum/ppo_clip.yaml"), 100, 3
    code, _, err = cli("eval", "--policy", policy_file, "--env", exp, "--episodes", episodes,
                       "--seed", seed, "--out", tmp_path)
    assert code == 0, err
    with open(tmp_path / "eval_policy.csv") as f:
        (row,) = list(csv.DictReader(f))
    env = lwrl.make(exp, num_envs=episodes, seed=seed, eval_env=True)
    results = lwrl.run_episodes(env, lwrl.controllers.policy(env, policy_file))
    mean, half = lwrl.summarize(results)["return"]
    assert mean == pytest.approx(float(row["return_mean"]), rel=1e-9)
    assert half == pytest.approx(float(row["return_ci95"]), rel=1e-6)


def test_policy_of_another_env_is_rejected(policy_file):
    env = lwrl.make("freeway", duration_s=640)
    with pytest.raises(ValueError, match="the policy expects observations of shape"):
        lwrl.controllers.policy(env, policy_file)
