"""Traffic metrics of whole episodes from Python, as ``lwrl eval`` computes them."""
import numpy as np

from . import _lwrl

METRICS = ("vht", "vmt", "speed", "delay")


def run_episodes(env, controller, seed=None):
    """Resets ``env`` (with ``seed``) and steps it with ``controller`` (a callable obs ->
    actions) until every env has finished its first episode; returns one dict per env (env i:
    the episode of seed ``seed + i``), each with ``return``, ``length`` and, for traffic envs,
    the metrics of ``lwrl eval`` (vht, vmt, speed, delay, ...)."""
    obs, _ = env.reset(seed=seed)
    results = [None] * env.num_envs
    while any(r is None for r in results):
        obs, _, _, _, info = env.step(controller(obs))
        if "final_info" not in info:
            continue
        for i in np.flatnonzero(info["_final_info"]):
            if results[i] is None:
                fi = dict(info["final_info"][i])
                episode = fi.pop("episode")
                results[i] = {"return": episode["r"], "length": episode["l"], **fi}
    return results


def summarize(results):
    """Mean and 95 % t-interval half-width of each quantity over episodes, the numbers of
    ``lwrl eval``'s table: {"vht": (mean, half_width), ...}."""
    keys = [k for k in results[0] if k != "length"]
    return {k: _lwrl.interval95([float(r[k]) for r in results]) for k in keys}
