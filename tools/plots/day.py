"""Over-the-day traces (<label>_trace.csv): day.png, space-mean speed, vehicles in the network and
cumulative VHT of every approach (the paper's I-210 figures); actions_<label>.png, the metering
rates as ramps x time."""

import math

import numpy as np

from plots.quantities import space_mean_speed
from plots.style import plt
from plots.tables import indexed_columns, require_time, require_values
from plots.time_axis import set_time_axis, step_extent, time_axis_label


def plot_day(traces, opts, w):
    """traces: list of (label, Table). Speed, vehicles in the network and cumulative VHT."""
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True, constrained_layout=True)
    t_lo, t_hi = math.inf, -math.inf
    for k, (label, tr) in enumerate(traces):
        t = require_time(tr)
        t0, t1 = step_extent(t)
        t_lo, t_hi = min(t_lo, t0), max(t_hi, t1)
        c = f"C{k % 10}"
        speed = space_mean_speed(t, require_values(tr, "VMT"), require_values(tr, "VHT_mainline"),
                                 opts.smooth_min * 60.0)
        axes[0].plot(t, speed, color=c, label=label)
        veh = require_values(tr, "Vehicles")
        queue = np.nan_to_num(tr.col("QueueVehicles")) if tr.has("QueueVehicles") else 0.0
        axes[1].plot(t, veh + queue, color=c, label=label)
        axes[2].plot(t, require_values(tr, "VHT"), color=c, label=label)
    axes[0].set_ylabel(f"speed (mph, {opts.smooth_min:g} min mean)")
    axes[0].set_title("space-mean speed on the freeway")
    axes[1].set_ylabel("vehicles")
    axes[1].set_title("vehicles in the network (freeway + ramp queues)")
    axes[2].set_ylabel("VHT (veh.h)")
    axes[2].set_title("cumulative vehicle hours travelled")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize="small")
    axes[2].set_xlim(t_lo, t_hi)
    set_time_axis(axes[2].xaxis, t_lo, t_hi, opts.start_hour)
    axes[2].set_xlabel(time_axis_label(opts.start_hour))
    w.save(fig, "day.png")


def plot_actions(label, tr, opts, w, name=None):
    cols = indexed_columns(tr, "action_")
    if not cols:
        return False
    t = require_time(tr)
    a = np.vstack([tr.col(c) for c in cols])  # ramps x time
    a = np.ma.masked_invalid(a)
    t0, t1 = step_extent(t)
    fig, ax = plt.subplots(figsize=(8, 1.5 + 0.12 * len(cols) + 1.5), constrained_layout=True)
    im = ax.imshow(a, aspect="auto", origin="lower", interpolation="nearest", cmap="viridis",
                   extent=(t0, t1, -0.5, len(cols) - 0.5))
    fig.colorbar(im, ax=ax, label="metering rate (action)")
    ax.set_ylabel("ramp (action index)")
    set_time_axis(ax.xaxis, t0, t1, opts.start_hour)
    ax.set_xlabel(time_axis_label(opts.start_hour))
    ax.set_title(f"actions of {name or label}")
    w.save(fig, f"actions_{label}.png")
    return True
