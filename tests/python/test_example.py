"""A short run of examples/python/ppo.py on Pendulum and on the freeway env (2 h control
period cut to 20 decisions): it trains, evaluates, and on the freeway compares with the experts."""
import os
import re
import subprocess
import sys

from conftest import SOURCE, experiment

PPO = SOURCE / "examples" / "python" / "ppo.py"


def run(*args):
    p = subprocess.run([sys.executable, str(PPO), *args], capture_output=True, text=True,
                       timeout=240, env=dict(os.environ), cwd=SOURCE)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_ppo_runs_on_pendulum():
    out = run("--env", experiment("pendulum/ppo_clip.yaml"), "--total-steps", "1600",
              "--num-envs", "4", "--steps-per-env", "200", "--epochs", "2", "--eval-episodes", "2")
    returns = [float(x) for x in re.findall(r"mean return \(last 20 episodes\)\s+(-?[\d.]+)", out)]
    assert returns and all(-2000 < r < 0 for r in returns)  # Pendulum-v1 returns are negative
    assert re.search(r"eval ppo\s+return -?[\d.]+", out)


def test_ppo_runs_on_the_freeway_and_compares_with_the_experts():
    out = run("--env", experiment("i210e/mwr.yaml"), "--set", "env.duration_s=640",
              "--total-steps", "160", "--num-envs", "2", "--steps-per-env", "40", "--epochs", "1",
              "--eval-episodes", "2")
    for name in ("ppo", "NoRM", "ALINEA"):
        assert re.search(rf"eval {name}\s+return .* vht [\d.]+ \+- [\d.]+", out), out
