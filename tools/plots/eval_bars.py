"""comparison.png: the evaluation table (eval.csv, or compare.csv of `lwrl compare`) as bars, VHT
and VMT per approach with 95 % intervals and the change vs NoRM; the mean return otherwise."""

import numpy as np

from plots.style import plt
from plots.tables import require_values


def plot_comparison(ev, w):
    names = ev.text["approach"]
    pos = np.arange(len(names))

    def bars(ax, mean_col, ci_col, ylabel, change_col=None):
        mean = ev.col(mean_col)
        ci = np.nan_to_num(ev.col(ci_col)) if ev.has(ci_col) else None
        colors = [f"C{k % 10}" for k in range(len(names))]
        ax.bar(pos, np.nan_to_num(mean), yerr=ci, capsize=4, color=colors, alpha=0.85)
        for k, m in enumerate(mean):
            if not np.isfinite(m):
                continue
            text = f"{m:,.0f}" if abs(m) >= 1000 else f"{m:.4g}"
            if change_col and ev.has(change_col) and np.isfinite(ev.col(change_col)[k]):
                text += f"\n{ev.col(change_col)[k]:+.1f} %"
            ax.annotate(text, (k, m), xytext=(0, 3), textcoords="offset points", ha="center",
                        va="bottom", fontsize="x-small")
        ax.set_xticks(pos)
        ax.set_xticklabels(names, rotation=20 if len(names) > 4 else 0)
        ax.set_ylabel(ylabel)
        ax.grid(axis="y", alpha=0.3)
        ax.margins(y=0.15)

    if ev.has("vht_mean"):
        specs = [("vht_mean", "vht_ci95", "VHT (veh.h)", "vht_change_pct")]
        if ev.has("vmt_mean"):
            specs.append(("vmt_mean", "vmt_ci95", "VMT (veh.mi)", "vmt_change_pct"))
        fig, axes = plt.subplots(1, len(specs), figsize=(4.5 * len(specs), 4), squeeze=False,
                                 constrained_layout=True)
        for ax, spec in zip(axes[0], specs):
            bars(ax, *spec)
        fig.suptitle("evaluation: mean and 95 % interval (change vs NoRM)")
    else:
        require_values(ev, "return_mean")
        fig, ax = plt.subplots(figsize=(5, 4), constrained_layout=True)
        bars(ax, "return_mean", "return_ci95", "return")
        ax.set_title("evaluation: mean return and 95 % interval")
    w.save(fig, "comparison.png")
