"""Controllers acting on every env of a ``VectorEnv``: ``c = lwrl.controllers.alinea(env)``,
then ``actions = c(obs)`` with the observations ``env`` returned last.

The expert ramp-metering controllers (freeway envs) read each env's simulator state, as
``lwrl eval --controller`` runs them; ``policy`` runs an exported TorchScript ``policy.pt``.
"""
import json

from . import _lwrl


def expert(env, name, **options):
    """The expert controller ``name`` (norm | fixed | alinea) with ``options`` (the keys of
    the experiment file's ``eval.<name>`` section). Without options, an env made from an
    experiment file takes that file's ``eval.<name>`` section, as ``lwrl eval`` does."""
    text = ""
    if options:
        lines = [f"{json.dumps(name)}:"]
        lines += [f"  {json.dumps(str(k))}: {json.dumps(v)}" for k, v in options.items()]
        text = "\n".join(lines) + "\n"
    return _lwrl.Expert(env, name, text, f"lwrl.controllers.{name}")


def norm(env):
    """No ramp metering: every ramp at its upper action bound."""
    return expert(env, "norm")


def fixed(env, **options):
    """The same rate at every ramp (option ``rate_vph``, default 900)."""
    return expert(env, "fixed", **options)


def alinea(env, **options):
    """ALINEA in the density form; options ``gain_mph``, ``target_fraction``, ``target_vpmpl``,
    ``downstream_offset``, ``r_min_vph``, ``r_max_vph``, ``queue_limit_veh``."""
    return expert(env, "alinea", **options)


def policy(env, path):
    """An exported TorchScript policy (``lwrl export``'s ``policy.pt``), checked against the
    env's observation shape; ``c(obs)`` gives its deterministic actions for a batch."""
    return _lwrl.Policy(str(path), env)
