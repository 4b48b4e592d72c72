"""learning_curve.png: AverageReturn +- StdReturn of one run against EnvSteps, MeanKL and Entropy,
VHT per iteration when logged; compare.png: the learning curves of several runs on one figure."""

import numpy as np

from plots.quantities import moving_mean
from plots.style import plt
from plots.tables import require_values


def training_x(table):
    """EnvSteps when logged, else Iteration, else the row number."""
    for name, label in (("EnvSteps", "environment steps"), ("Iteration", "iteration")):
        if table.has(name):
            return table.col(name), label
    return np.arange(table.rows, dtype=float), "iteration"


def plot_learning_curve(progress, w):
    ret = require_values(progress, "AverageReturn")
    x, xlabel = training_x(progress)
    panels = ["return"]
    if progress.has("MeanKL") or progress.has("Entropy"):
        panels.append("kl")
    if progress.has("VHT"):
        panels.append("vht")
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 2.6 * len(panels) + 0.6), squeeze=False,
                             constrained_layout=True)
    axes = axes[:, 0]
    ax = axes[0]
    ax.plot(x, ret, color="C0", label="AverageReturn")
    if progress.has("StdReturn"):
        std = np.nan_to_num(progress.col("StdReturn"))
        ax.fill_between(x, ret - std, ret + std, color="C0", alpha=0.25, label="+- StdReturn")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("average return")
    ax.set_title("learning curve")
    ax.legend(loc="best", fontsize="small")
    ax.grid(alpha=0.3)
    i = 1
    if "kl" in panels:
        ax = axes[i]
        i += 1
        lines = []
        if progress.has("MeanKL"):
            lines += ax.plot(x, progress.col("MeanKL"), color="C1", label="MeanKL")
            ax.set_ylabel("mean KL")
        if progress.has("Entropy"):
            ax2 = ax.twinx() if progress.has("MeanKL") else ax
            lines += ax2.plot(x, progress.col("Entropy"), color="C2", label="Entropy")
            ax2.set_ylabel("entropy")
        ax.legend(lines, [l.get_label() for l in lines], loc="best", fontsize="small")
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
    if "vht" in panels:
        ax = axes[i]
        it = progress.col("Iteration") if progress.has("Iteration") else np.arange(progress.rows)
        ax.plot(it, progress.col("VHT"), color="C3", marker=".", label="VHT")
        ax.set_xlabel("iteration")
        ax.set_ylabel("VHT (veh.h)")
        ax.grid(alpha=0.3)
    w.save(fig, "learning_curve.png")


def plot_compare(runs, smooth, title, w):
    """runs: list of (label, progress Table); smooth: moving mean over this many iterations."""
    use_steps = all(t.has("EnvSteps") for _, t in runs)
    fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
    for k, (label, t) in enumerate(runs):
        x = t.col("EnvSteps") if use_steps else (
            t.col("Iteration") if t.has("Iteration") else np.arange(t.rows, dtype=float))
        ret = moving_mean(t.col("AverageReturn"), smooth)
        c = f"C{k % 10}"
        ax.plot(x, ret, color=c, label=label)
        if t.has("StdReturn"):
            std = moving_mean(np.nan_to_num(t.col("StdReturn")), smooth)
            ax.fill_between(x, ret - std, ret + std, color=c, alpha=0.15)
    ax.set_xlabel("environment steps" if use_steps else "iteration")
    ax.set_ylabel("average return" + (f" ({smooth}-iteration mean)" if smooth > 1 else ""))
    ax.set_title(title or "learning curves (+- StdReturn)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best")
    w.save(fig, "compare.png")
