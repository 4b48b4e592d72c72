"""Bad arguments raise ValueError with the message the lwrl command prints (after "error: "),
naming the file, line and key; bad calls leave the env usable."""
import numpy as np
import pytest

import lwrl
from conftest import experiment

BAD_VALUE = """name: bad
env:
  type: freeway
  reward: fastest_possible
"""
UNKNOWN_KEY = """env:
  type: pendulum
  max_sped: 9
"""


def cli_error(cli, *args):
    code, out, err = cli(*args)
    assert code == 2, (out, err)
    line = [l for l in err.splitlines() if "error: " in l][-1]
    return line.split("error: ", 1)[1]


@pytest.mark.parametrize("text,where", [(BAD_VALUE, ":4: env.reward: expected"),
                                        (UNKNOWN_KEY, ":3: env.max_sped: unknown key")],
                         ids=["bad_value", "unknown_key"])
def test_bad_experiment_file_same_message_as_cli(cli, tmp_path, text, where):
    path = tmp_path / "exp.yaml"
    path.write_text(text)
    expected = cli_error(cli, "eval", "--controller", "norm", "--env", path)
    assert str(path) + where in expected
    with pytest.raises(ValueError) as e:
        lwrl.make(str(path), num_envs=2)
    assert str(e.value) == expected


def test_bad_override_same_message_as_cli(cli):
    exp = experiment("i210e/mwr.yaml")
    expected = cli_error(cli, "eval", "--controller", "norm", "--env", exp,
                         "--set", "env.demand_noise=-1")
    assert "env.demand_noise" in expected and "(--set)" in expected
    with pytest.raises(ValueError) as e:
        lwrl.make(exp, overrides={"env.demand_noise": -1})
    assert str(e.value) == expected
    with pytest.raises(ValueError) as e:
        lwrl.make(exp, demand_noise=-1)  # the keyword form of the same override
    assert str(e.value) == expected
    expected = cli_error(cli, "eval", "--controller", "norm", "--env", exp, "--set", "noequals")
    with pytest.raises(ValueError) as e:
        lwrl.make(exp, overrides=["noequals"])
    assert str(e.value) == expected


def test_bad_env_type_and_setting_name_the_key():
    with pytest.raises(ValueError, match=r"env.type: expected one of .*pendulum.*got \"cartpole\""):
        lwrl.make("cartpole")
    with pytest.raises(ValueError, match=r"lwrl.make\('pendulum'\):3: env.max_torque: expected a "
                                         r"positive number, got \"-1\""):
        lwrl.make("pendulum", max_torque=-1)
    with pytest.raises(ValueError, match=r":3: env.max_sped: unknown key"):
        lwrl.make("pendulum", max_sped=9)
    with pytest.raises(ValueError, match="num_envs: expected a positive integer, got 0"):
        lwrl.make("pendulum", num_envs=0)
    with pytest.raises(ValueError, match="cannot open file"):
        lwrl.make("/nonexistent/exp.yaml")
    with pytest.raises(TypeError):
        lwrl.make("pendulum", overrides=["max_speed=3"])


def test_bad_actions_leave_the_env_usable():
    env = lwrl.make("pendulum", num_envs=2)
    with pytest.raises(ValueError, match="before reset"):
        env.step(np.zeros((2, 1), np.float32))
    obs, _ = env.reset(seed=0)
    with pytest.raises(ValueError, match=r"expected an array of shape \(2, 1\), got shape \(3, 1\)"):
        env.step(np.zeros((3, 1), np.float32))
    with pytest.raises(ValueError, match=r"actions\[1\]\[0\] is NaN"):
        env.step(np.array([[0.0], [np.nan]], np.float32))
    # nothing stepped: the next step continues from the reset state as a fresh env does
    o1, r1, *_ = env.step(np.zeros((2, 1)))  # float64 and lists are converted
    ref = lwrl.make("pendulum", num_envs=2)
    ref.reset(seed=0)
    o2, r2, *_ = ref.step([[0.0], [0.0]])
    assert np.array_equal(o1, o2) and np.array_equal(r1, r2)


def test_bad_controller_arguments():
    pend = lwrl.make("pendulum")
    with pytest.raises(ValueError, match="ALINEA"):
        lwrl.controllers.alinea(pend)
    env = lwrl.make("freeway", duration_s=640)
    with pytest.raises(ValueError, match=r"alinea.gain_mph: expected a positive number"):
        lwrl.controllers.alinea(env, gain_mph=-5)
    with pytest.raises(ValueError, match=r"alinea.gain: unknown key"):
        lwrl.controllers.alinea(env, gain=5)
    with pytest.raises(ValueError, match="unknown controller 'bang_bang'"):
        lwrl.controllers.expert(env, "bang_bang")
    with pytest.raises(ValueError, match="no such TorchScript policy file"):
        lwrl.controllers.policy(env, "/nonexistent/policy.pt")
