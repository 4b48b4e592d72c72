"""The traffic metrics of episodes stepped from Python with the expert controllers equal those
of the C++ evaluation (`lwrl eval --controller`) of the same controller on the same seeds."""
import csv

import numpy as np
import pytest

import lwrl
from conftest import experiment

LABELS = {"norm": "NoRM", "alinea": "ALINEA", "fixed": "Fixed"}


def cli_eval(cli, tmp_path, exp, name, episodes, seed, sets=()):
    args = ["eval", "--controller", name, "--env", exp, "--episodes", episodes, "--seed", seed,
            "--out", tmp_path]
    for s in sets:
        args += ["--set", s]
    code, out, err = cli(*args)
    assert code == 0, err
    with open(tmp_path / f"eval_{LABELS[name]}.csv") as f:
        (row,) = list(csv.DictReader(f))
    return row


@pytest.mark.parametrize("name", ["alinea", "norm", "fixed"])
def test_expert_metrics_equal_lwrl_eval(cli, tmp_path, name):
    exp, seed, episodes = experiment("i210e/mwr.yaml"), 7, 2
    sets = ["env.duration_s=7200"]  # 2 h of control: a shorter test, the same code path
    row = cli_eval(cli, tmp_path, exp, name, episodes, seed, sets)
    # The evaluation env (eval.env_set: noisy demand), one env per evaluation episode.
    env = lwrl.make(exp, num_envs=episodes, seed=seed, eval_env=True,
                    overrides={"env.duration_s": 7200})
    results = lwrl.run_episodes(env, lwrl.controllers.expert(env, name))
    assert [r["length"] for r in results] == [225, 225]
    table = lwrl.summarize(results)
    for key, column in [("return", "return"), ("vht", "vht"), ("vmt", "vmt"),
                        ("speed", "speed"), ("delay", "delay")]:
        mean, half = table[key]
        assert mean == pytest.approx(float(row[f"{column}_mean"]), rel=1e-9), key
        assert half == pytest.approx(float(row[f"{column}_ci95"]), rel=1e-6), key
    # noisy days differ, so the interval is not degenerate
    assert table["vht"][1] > 0


def test_alinea_beats_norm_on_vht_and_options_are_used():
    env = lwrl.make(experiment("i210e/mwr.yaml"), num_envs=1, seed=0, demand_noise=0.0)
    norm = lwrl.run_episodes(env, lwrl.controllers.norm(env))[0]
    alinea = lwrl.run_episodes(env, lwrl.controllers.alinea(env))[0]
    assert alinea["vht"] < norm["vht"]
    # a rate fixed at the lower bound queues vehicles at the ramps: more queue hours than NoRM
    low = lwrl.run_episodes(env, lwrl.controllers.fixed(env, rate_vph=0))[0]
    assert low["vht_queue"] > norm["vht_queue"]
    # the controller's actions are within the env's action bounds
    obs, _ = env.reset(seed=0)
    a = lwrl.controllers.alinea(env, gain_mph=20)(obs)
    assert a.shape == (1, 29) and env.action_space.contains(a)


def test_interval95_matches_a_hand_computed_case():
    # x = 1, 2, 3: mean 2, sd 1, t(0.975, 2) = 4.302653: half-width 4.302653 / sqrt(3)
    mean, half = lwrl.interval95([1.0, 2.0, 3.0])
    assert mean == 2.0 and half == pytest.approx(4.302653 / np.sqrt(3), rel=1e-3)  # the t table has 4 digits
