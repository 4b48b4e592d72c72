"""lwrl from Python: the LWR / Godunov and Cell Transmission Model simulators (freeway ramp
metering, Bay Bridge, painter, Pendulum) as fast Gymnasium-style vector environments, the
expert controllers, exported TorchScript policies, BeATS import and the traffic metrics.

    import lwrl
    env = lwrl.make("experiments/i210e/mwr.yaml", num_envs=8, seed=0)
    obs, info = env.reset()
    obs, rewards, terminated, truncated, info = env.step(env.action_space.sample())
"""
from . import controllers, spaces
from ._lwrl import env_types, import_beats, interval95
from .evaluation import run_episodes, summarize
from .spaces import Box
from .vector import VectorEnv, make

__all__ = ["make", "VectorEnv", "Box", "spaces", "controllers", "env_types", "import_beats",
           "interval95", "run_episodes", "summarize"]
