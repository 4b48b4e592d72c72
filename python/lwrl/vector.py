"""``lwrl.make``: lwrl's C++ envs as a Gymnasium 0.29-style vector env (``VectorEnv``)."""
import json
import os

from . import _lwrl
from .spaces import Box, batch_space


def _yaml_value(v):
    """A Python value as the YAML text of a ``--set key=value`` override."""
    if isinstance(v, str):
        return v
    if hasattr(v, "tolist"):  # NumPy scalars and arrays
        v = v.tolist()
    return json.dumps(v)


def _override_list(overrides, prefix=""):
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{prefix}{k}={_yaml_value(v)}" for k, v in overrides.items()]
    if isinstance(overrides, (list, tuple)) and all(isinstance(s, str) for s in overrides):
        return [prefix + s for s in overrides]
    raise TypeError("overrides: expected a dict {key: value} or a list of \"key=value\" strings")


def _settings_text(env_type, settings):
    """An experiment document with one ``env:`` section: each setting on its own line, so that
    an error names the line of the bad key (JSON values are YAML)."""
    lines = ["env:", f"  type: {json.dumps(env_type)}"]
    for k, v in settings.items():
        if k == "type":
            raise ValueError("settings: give the env type as the first argument of make()")
        if hasattr(v, "tolist"):
            v = v.tolist()
        lines.append(f"  {json.dumps(str(k))}: {json.dumps(v)}")
    return "\n".join(lines) + "\n"


def _is_experiment(id):
    return id.endswith((".yaml", ".yml")) or os.path.isfile(id)


class VectorEnv(_lwrl.VecEnv):
    """``num_envs`` copies of one lwrl env stepped together in C++ (a thread pool, the GIL
    released), with Gymnasium 0.29's vector-env API:

    * ``obs, info = env.reset(seed=None)``: env i begins from seed + i (the k-th episode of env i
      from seed + i + k num_envs); without a seed the first reset uses make()'s seed and later
      ones continue with seeds no earlier episode had.
    * ``obs, rewards, terminated, truncated, info = env.step(actions)``: arrays of shape
      ``(num_envs, ...)``; a finished env is reset at once (its new first observation in
      ``obs``), ``info["final_observation"]`` / ``info["final_info"]`` (object arrays, None where
      no episode ended, masks ``"_final_observation"`` / ``"_final_info"``) hold its last
      observation and ``{"episode": {"r", "l"}}`` plus, for traffic envs, the episode's metrics
      (``vht``, ``vmt``, ``speed``, ``delay``, ... as ``lwrl eval`` reports them).

    Observations are float32 arrays that C++ wrote into directly (a new array every call).
    """

    metadata = {"render_modes": []}
    render_mode = None
    is_vector_env = True

    def __init__(self, maker, num_envs, num_threads, seed=None):
        super().__init__(maker, num_envs, num_threads, seed)
        self.maker = maker
        self.closed = False
        obs, act = self._observation_box, self._action_box
        self.single_observation_space = Box(obs["low"], obs["high"], obs["shape"], "float32")
        self.single_action_space = Box(act["low"], act["high"], act["shape"], "float32")
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)

    def close(self):
        if not self.closed:
            super().close()
            self.closed = True

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __repr__(self):
        return (f"lwrl.VectorEnv({self.spec_name!r}, num_envs={self.num_envs}, "
                f"obs {self.single_observation_space.shape}, "
                f"actions {self.single_action_space.shape})")


def make(id, num_envs=1, seed=None, overrides=None, num_threads=None, eval_env=False,
         **settings):
    """A ``VectorEnv`` of ``num_envs`` envs.

    ``id`` is an experiment YAML file (its ``env`` section; the whole file is validated as
    ``lwrl train`` does) or an env type (``lwrl.env_types()``: pendulum, bay_bridge, painter,
    freeway). For a file, ``overrides`` are ``lwrl train --set`` overrides
    (``{"env.demand_noise": 0.0}``) and keyword ``settings`` override keys of its env section;
    for an env type, both are keys of the env section (``scenario="i210e"``). ``eval_env``
    takes the file's evaluation env (``eval.env_set`` applied; seed ``eval.seed``). ``seed``
    defaults to the file's seed (0 for an env type); ``num_threads`` to min(num_envs, cores).
    Bad input raises ValueError with the message the lwrl command prints.
    """
    if not isinstance(id, (str, os.PathLike)):
        raise TypeError("make: expected an experiment file or an env type as the first argument")
    id = os.fspath(id)
    if _is_experiment(id):
        sets = _override_list(overrides) + _override_list(settings, "env.")
        maker = _lwrl.maker_from_experiment(id, sets, bool(eval_env))
    else:
        if not isinstance(overrides or {}, dict):
            raise TypeError("overrides: expected a dict of env settings for an env type")
        env_settings = {**(overrides or {}), **settings}
        maker = _lwrl.maker_from_settings(_settings_text(id, env_settings), f"lwrl.make({id!r})")
    if num_threads is None:
        num_threads = max(1, min(int(num_envs), os.cpu_count() or 1))
    return VectorEnv(maker, num_envs, num_threads, seed)
