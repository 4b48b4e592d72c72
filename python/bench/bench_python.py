#!/usr/bin/env python3
"""Env steps per second from Python against the C++ VecEnv (the same env, number of envs,
threads, steps and constant actions: every element at the middle of its bounds), measured in
alternation; and Pendulum from Python against a NumPy Pendulum-v1 stepped in Python.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_python.py [--steps 400] [--threads 2]
"""
import argparse
import os
import re
import subprocess
import time
from pathlib import Path

import numpy as np

import lwrl

ROOT = Path(__file__).resolve().parents[2]


def python_sps(exp, n, threads, steps):
    env = lwrl.make(exp, num_envs=n, num_threads=threads)
    box = env.single_action_space
    actions = np.broadcast_to(0.5 * (box.low + box.high), env.action_space.shape).copy()
    env.reset(seed=0)
    t0 = time.perf_counter()
    for _ in range(steps):
        env.step(actions)
    dt = time.perf_counter() - t0
    env.close()
    return n * steps / dt


def cpp_sps(binary, exp, n, threads, steps):
    out = subprocess.run([binary, exp, str(n), str(threads), str(steps), "1"], check=True,
                         capture_output=True, text=True).stdout
    return float(re.search(r"best (\d+)", out).group(1))


class NumpyPendulum:
    """Pendulum-v1 as Gymnasium writes it in Python: NumPy state, clip, angle normalisation,
    a new observation array per step (Gymnasium's wrappers not included)."""

    def __init__(self, seed=0):
        self.rng = np.random.default_rng(seed)
        self.max_speed, self.max_torque, self.dt = 8.0, 2.0, 0.05
        self.g, self.m, self.l = 10.0, 1.0, 1.0

    def reset(self):
        self.state = self.rng.uniform(low=[-np.pi, -1], high=[np.pi, 1])
        self.t = 0
        return self._obs()

    def _obs(self):
        th, thdot = self.state
        return np.array([np.cos(th), np.sin(th), thdot], dtype=np.float32)

    def step(self, u):
        th, thdot = self.state
        u = np.clip(u, -self.max_torque, self.max_torque)[0]
        angle = ((th + np.pi) % (2 * np.pi)) - np.pi
        cost = angle ** 2 + 0.1 * thdot ** 2 + 0.001 * u ** 2
        # thdot' = thdot + (3 g / (2 l) sin th + 3 / (m l^2) u) dt, clipped; th' = th + thdot' dt
        accel = 3 * self.g / (2 * self.l) * np.sin(th) + 3.0 / (self.m * self.l ** 2) * u
        newthdot = thdot + accel * self.dt
        newthdot = np.clip(newthdot, -self.max_speed, self.max_speed)
        self.state = np.array([th + newthdot * self.dt, newthdot])
        self.t += 1
        return self._obs(), -cost, False, self.t >= 200, {}


def numpy_pendulum_sps(steps):
    env, u = NumpyPendulum(), np.zeros(1, np.float32)
    env.reset()
    t0 = time.perf_counter()
    for _ in range(steps):
        *_, trunc, _ = env.step(u)
        if trunc:
            env.reset()
    return steps / (time.perf_counter() - t0)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--exp", default=str(ROOT / "experiments/i210e/mwr.yaml"))
    p.add_argument("--num-envs", type=int, default=8)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--steps", type=int, default=400, help="steps per measurement (< 450: no reset)")
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--cpp", default=os.environ.get("LWRL_BENCH_VEC_ENV",
                                                   str(ROOT / "build/python/bench_vec_env")))
    a = p.parse_args()
    py, cpp = [], []
    for _ in range(a.repeats):  # alternated, so that both see the same load of the machine
        cpp.append(cpp_sps(a.cpp, a.exp, a.num_envs, a.threads, a.steps))
        py.append(python_sps(a.exp, a.num_envs, a.threads, a.steps))
    print(f"{Path(a.exp).name}: {a.num_envs} envs, {a.threads} threads, {a.steps} steps, "
          f"best of {a.repeats}")
    print(f"  C++ VecEnv      {max(cpp):9.0f} env steps/s  (median {np.median(cpp):.0f})")
    print(f"  Python lwrl     {max(py):9.0f} env steps/s  (median {np.median(py):.0f})")
    ratio = np.median(py) / np.median(cpp)
    print(f"  Python / C++    {max(py) / max(cpp):9.3f}  (medians {ratio:.3f})")

    pend = ROOT / "experiments/pendulum/ppo_clip.yaml"
    for n in (1, 8):
        sps = max(python_sps(str(pend), n, 1, 20000 // n) for _ in range(3))
        print(f"Pendulum, lwrl from Python, {n} env(s), 1 thread: {sps:9.0f} env steps/s")
    sps = max(numpy_pendulum_sps(20000) for _ in range(3))
    print(f"Pendulum-v1 in NumPy stepped from Python (Gymnasium's code path, no wrappers): "
          f"{sps:9.0f} env steps/s")


if __name__ == "__main__":
    main()
