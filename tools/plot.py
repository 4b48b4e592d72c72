#!/usr/bin/python3
"""Figures of an lwrl run directory (docs/architecture.md, "Run directory").

    plot.py RUN_DIR [--out DIR] [--start-hour 12] [--cell-length-m L] [--smooth-min 5]
    plot.py compare DIR1 DIR2 ... [--labels A B ...] [--out DIR]

Run mode reads what the run directory holds and writes, next to it (or into --out):
  progress.csv          -> learning_curve.png  (AverageReturn +- StdReturn vs EnvSteps; MeanKL and
                                                Entropy; VHT per iteration when present)
  eval.csv              -> comparison.png      (VHT and VMT per approach with 95 % intervals, the
                                                paper's score table as a figure; return otherwise)
  <label>_trace.csv     -> day.png             (space-mean speed, vehicles in the network,
                                                cumulative VHT: the paper's I-210 figures)
                        -> actions_<label>.png (metering rates, ramps x time)
  <label>_timespace.csv -> timespace_<label>.png, timespace_all.png (density, common scale)
  target_timespace.csv  -> painter.png         (painter env: target next to the achieved density)
Compare mode draws the learning curves of several runs on one figure (compare.png), e.g. VPG,
TNPG, TRPO and PPO on the Bay Bridge (paper, "Comparison of different policy training
algorithms").

Every path written is printed on stdout. A missing or malformed input is reported on stderr with
the file (and line) named, and the exit code is 2; the figures that could be drawn are still
written in run mode.
"""

import argparse
import csv
import glob
import math
import os
import re
import sys

EXIT_BAD_INPUT = 2
EXIT_NO_MATPLOTLIB = 3

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FixedLocator, FuncFormatter
except ImportError as _e:  # pragma: no cover - depends on the machine
    np = None
    _IMPORT_ERROR = _e
else:
    _IMPORT_ERROR = None

DPI = 100
TRAFFIC_CMAP = "RdYlGn_r"  # traffic style: green free flow, red congestion


class InputError(Exception):
    """A missing or malformed input file; the message names the file."""


# ----------------------------------------------------------------------------------------------
# CSV reading (header row; empty cell = missing value)


class Table:
    def __init__(self, path, columns, numeric, text):
        self.path = path
        self.columns = columns
        self.numeric = numeric  # name -> np.ndarray of float (NaN = missing)
        self.text = text  # name -> list of str
        self.rows = len(next(iter(numeric.values()))) if numeric else len(next(iter(text.values())))

    def has(self, name):
        """True when the column exists and holds at least one finite value."""
        v = self.numeric.get(name)
        return v is not None and bool(np.isfinite(v).any())

    def col(self, name):
        return self.numeric.get(name)


def read_csv(path, required=(), text_columns=()):
    """Reads a CSV with a header row. Numeric columns become float arrays ('' -> NaN)."""
    if not os.path.exists(path):
        raise InputError(f"{path}: file not found")
    if not os.path.isfile(path):
        raise InputError(f"{path}: not a regular file")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            lines = []
            for row in reader:
                lines.append((reader.line_num, row))
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a UTF-8 text CSV file")
    except csv.Error as e:
        raise InputError(f"{path}: malformed CSV ({e})")
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})")
    lines = [(n, r) for n, r in lines if any(c.strip() for c in r)]
    if not lines:
        raise InputError(f"{path}: empty file, expected a header row")
    header = [h.strip() for h in lines[0][1]]
    if any(not h for h in header):
        raise InputError(f"{path} line {lines[0][0]}: empty column name in the header")
    dup = sorted({h for h in header if header.count(h) > 1})
    if dup:
        raise InputError(f"{path} line {lines[0][0]}: duplicate column(s) {', '.join(dup)}")
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(
            f"{path}: missing column(s) {', '.join(missing)} (header has: {', '.join(header)})")
    data = lines[1:]
    if not data:
        raise InputError(f"{path}: no data rows after the header")
    values = {h: [] for h in header}
    for n, row in data:
        if len(row) != len(header):
            raise InputError(
                f"{path} line {n}: {len(row)} values, but the header has {len(header)} columns")
        for h, cell in zip(header, row):
            cell = cell.strip()
            if h in text_columns:
                values[h].append(cell)
            elif cell == "":
                values[h].append(math.nan)
            else:
                try:
                    values[h].append(float(cell))
                except ValueError:
                    raise InputError(f"{path} line {n}, column {h}: '{cell}' is not a number")
    numeric = {h: np.asarray(v, dtype=float) for h, v in values.items() if h not in text_columns}
    text = {h: v for h, v in values.items() if h in text_columns}
    return Table(path, header, numeric, text)


def require_values(table, name):
    if not table.has(name):
        raise InputError(f"{table.path}: column {name} has no values")
    return table.col(name)


def require_time(table, name="time_s"):
    """The time column: present, finite and strictly increasing."""
    t = table.col(name)
    if t is None:
        raise InputError(f"{table.path}: missing column {name}")
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        raise InputError(f"{table.path}: {name} is empty or not finite in data row {bad[0] + 1}")
    if t.size > 1 and not np.all(np.diff(t) > 0):
        k = int(np.flatnonzero(np.diff(t) <= 0)[0])
        raise InputError(f"{table.path}: {name} must increase (data rows {k + 1} and {k + 2})")
    return t


def indexed_columns(table, prefix):
    """Columns prefix0..prefix{n-1} (e.g. cell_0.. or action_0..) ordered by index."""
    pat = re.compile(re.escape(prefix) + r"(\d+)$")
    found = {}
    for c in table.columns:
        m = pat.match(c)
        if m:
            found[int(m.group(1))] = c
    if found and sorted(found) != list(range(len(found))):
        raise InputError(
            f"{table.path}: columns {prefix}N must be numbered 0..{len(found) - 1} without gaps")
    return [found[i] for i in range(len(found))]


# ----------------------------------------------------------------------------------------------
# Quantities


def centred_sum(v, width):
    """Sum of v over the window of `width` entries centred on each entry (cut at the ends)."""
    v = np.asarray(v, dtype=float)
    half = width // 2
    cs = np.concatenate(([0.0], np.cumsum(v)))
    idx = np.arange(v.size)
    return cs[np.minimum(idx + half + 1, v.size)] - cs[np.maximum(idx - half, 0)]


def space_mean_speed(time_s, vmt_cum, vht_mainline_cum, window_s=300.0):
    """Space-mean speed of each interval, smoothed: sum dVMT / sum dVHT_mainline over a centred
    window of about window_s seconds (an odd number of intervals) (Edie's definition: distance travelled over time spent).
    The cumulative columns start from 0 before the first row (the trace's first row is the end
    of the first decision step). Units: VMT unit per VHT unit (mph for veh.mi / veh.h)."""
    time_s = np.asarray(time_s, dtype=float)
    d_vmt = np.diff(np.asarray(vmt_cum, dtype=float), prepend=0.0)
    d_vht = np.diff(np.asarray(vht_mainline_cum, dtype=float), prepend=0.0)
    ok = np.isfinite(d_vmt) & np.isfinite(d_vht)
    d_vmt = np.where(ok, d_vmt, 0.0)
    d_vht = np.where(ok, d_vht, 0.0)
    dt = float(np.median(np.diff(time_s))) if time_s.size > 1 else window_s
    width = max(1, int(round(window_s / dt))) if dt > 0 else 1
    width += 1 - width % 2  # an odd number of intervals, centred on each one
    s_vmt = centred_sum(d_vmt, width)
    s_vht = centred_sum(d_vht, width)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(s_vht > 0, s_vmt / s_vht, np.nan)


def clock_label(seconds, start_hour):
    """'HH:MM' of a time seconds after start_hour (a float hour of the day); None -> minutes."""
    if start_hour is None:
        return f"{seconds / 60.0:g}"
    minutes = int(round(start_hour * 60.0 + seconds / 60.0))
    return f"{(minutes // 60) % 24:02d}:{minutes % 60:02d}"


def time_ticks(t0_s, t1_s, start_hour):
    """Tick positions (seconds since start) on round clock times, 4 to 10 of them."""
    span = max(t1_s - t0_s, 1e-9)
    offset = 0.0 if start_hour is None else start_hour * 3600.0
    for step in (60, 120, 300, 600, 900, 1800, 3600, 7200, 10800, 21600, 43200, 86400):
        if span / step <= 8:
            break
    first = math.ceil((t0_s + offset) / step) * step - offset
    return list(np.arange(first, t1_s + 1e-6, step)) or [t0_s]


def set_time_axis(axis, t0_s, t1_s, start_hour):
    axis.set_major_locator(FixedLocator(time_ticks(t0_s, t1_s, start_hour)))
    axis.set_major_formatter(FuncFormatter(lambda s, _pos: clock_label(s, start_hour)))


def time_axis_label(start_hour):
    return "time (min since start)" if start_hour is None else "time of day"


# ----------------------------------------------------------------------------------------------
# Figures


class Writer:
    def __init__(self, out_dir):
        self.out_dir = out_dir
        self.written = []

    def save(self, fig, name):
        path = os.path.join(self.out_dir, name)
        try:
            fig.savefig(path, dpi=DPI)
        except OSError as e:
            raise InputError(f"{path}: cannot write ({e.strerror})")
        finally:
            plt.close(fig)
        self.written.append(path)
        print(path, flush=True)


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


def step_extent(t):
    """Row k of a trace covers (t_k - dt, t_k]: the rows are written at the end of each step."""
    dt = float(np.median(np.diff(t))) if t.size > 1 else 1.0
    return t[0] - dt, t[-1]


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


class Density:
    def __init__(self, table):
        self.path = table.path
        self.t = require_time(table)
        cols = indexed_columns(table, "cell_")
        if not cols:
            raise InputError(f"{table.path}: no cell_N columns (expected time_s,cell_0,...)")
        self.rho = np.ma.masked_invalid(np.vstack([table.col(c) for c in cols]).T)  # time x cell


def density_range(densities):
    hi = max((float(d.rho.max()) for d in densities if d.rho.count()), default=1.0)
    lo = min((float(d.rho.min()) for d in densities if d.rho.count()), default=0.0)
    lo = min(lo, 0.0)
    return lo, hi if hi > lo else lo + 1.0


def draw_timespace(fig, panels, opts, vmin, vmax, title):
    """panels: list of (title, Density) side by side on a common colour scale."""
    axes = fig.subplots(1, len(panels), sharey=True, squeeze=False)[0]
    im = None
    for ax, (name, d) in zip(axes, panels):
        n = d.rho.shape[1]
        x1 = n * opts.cell_length_m / 1000.0 if opts.cell_length_m else n
        t0, t1 = step_extent(d.t)
        im = ax.imshow(d.rho, aspect="auto", origin="lower", interpolation="nearest",
                       cmap=opts.cmap, vmin=vmin, vmax=vmax, extent=(0, x1, t0, t1))
        ax.set_title(name)
        ax.set_xlabel("position (km)" if opts.cell_length_m else "cell")
        set_time_axis(ax.yaxis, t0, t1, opts.start_hour)
    axes[0].set_ylabel(time_axis_label(opts.start_hour))
    fig.colorbar(im, ax=list(axes), label="density")
    if title:
        fig.suptitle(title)


def plot_timespace(spaces, opts, w, shown=str):
    """spaces: list of (file label, Density); shown(label) is the name in the titles."""
    vmin, vmax = density_range([d for _, d in spaces])
    for label, d in spaces:
        fig = plt.figure(figsize=(5, 5), constrained_layout=True)
        draw_timespace(fig, [(shown(label), d)], opts, vmin, vmax, "time-space diagram")
        w.save(fig, f"timespace_{label}.png")
    fig = plt.figure(figsize=(1.0 + 3.4 * len(spaces), 5), constrained_layout=True)
    draw_timespace(fig, [(shown(l), d) for l, d in spaces], opts, vmin, vmax,
                   "time-space diagrams (common density scale)")
    w.save(fig, "timespace_all.png")


def plot_painter(target, spaces, opts, w, shown=str):
    if not spaces:
        raise InputError(f"{target.path}: a target image but no <label>_timespace.csv to compare")
    panels = [("target", target)] + [(f"achieved: {shown(l)}", d) for l, d in spaces]
    vmin, vmax = density_range([d for _, d in panels])
    fig = plt.figure(figsize=(1.0 + 3.4 * len(panels), 5), constrained_layout=True)
    draw_timespace(fig, panels, opts, vmin, vmax, "painter: target and achieved density")
    w.save(fig, "painter.png")


# ----------------------------------------------------------------------------------------------
# Modes


def guarded(errors, path, fn, *args):
    """Runs one figure; a bad input (or anything it makes fail) is recorded with its file."""
    try:
        return fn(*args)
    except InputError as e:
        errors.append(str(e))
    except Exception as e:  # malformed values that slipped through must not give a traceback
        errors.append(f"{path}: could not plot ({type(e).__name__}: {e})")
    return None


def labelled_files(run_dir, suffix):
    """{label: path} of <label><suffix> files, label as written (lower case)."""
    out = {}
    for p in sorted(glob.glob(os.path.join(glob.escape(run_dir), "*" + suffix))):
        label = os.path.basename(p)[: -len(suffix)]
        if label:
            out[label] = p
    return out


def ordered(labels, approaches):
    """Labels in the order of eval.csv's approaches where known, the others after, sorted."""
    order = {a.lower(): k for k, a in enumerate(approaches)}
    return sorted(labels, key=lambda l: (order.get(l, len(order)), l))


def run_plot(opts):
    run_dir = opts.run_dir
    if not os.path.isdir(run_dir):
        raise InputError(f"{run_dir}: run directory not found")
    w = Writer(make_out_dir(opts.out or run_dir))
    errors = []
    progress_path = os.path.join(run_dir, "progress.csv")
    eval_path = os.path.join(run_dir, "eval.csv")
    if not os.path.exists(eval_path):  # `lwrl compare` writes the same table as compare.csv
        eval_path = os.path.join(run_dir, "compare.csv")
    traces = labelled_files(run_dir, "_trace.csv")
    spaces = labelled_files(run_dir, "_timespace.csv")
    target_path = spaces.pop("target", None)
    if not (os.path.exists(progress_path) or os.path.exists(eval_path) or traces or spaces
            or target_path):
        raise InputError(f"{progress_path}: file not found (nor eval.csv, *_trace.csv or "
                         f"*_timespace.csv in {run_dir}): nothing to plot")

    if os.path.exists(progress_path):
        guarded(errors, progress_path,
                lambda: plot_learning_curve(read_csv(progress_path, ["AverageReturn"]), w))
    else:
        print(f"plot.py: note: no {progress_path}, no learning curve", file=sys.stderr)

    approaches = []
    if os.path.exists(eval_path):
        def comparison():
            ev = read_csv(eval_path, ["approach", "return_mean"], text_columns=["approach"])
            approaches.extend(ev.text["approach"])
            plot_comparison(ev, w)
        guarded(errors, eval_path, comparison)

    names = {a.lower(): a for a in approaches}

    def shown(label):
        """The approach's name as eval.csv spells it (files use lower case)."""
        return names.get(label, label)

    loaded = []
    for label in ordered(traces, approaches):
        tr = guarded(errors, traces[label], read_csv, traces[label], ["time_s"])
        if tr is None:
            continue
        if guarded(errors, tr.path, plot_actions, label, tr, opts, w,
                   shown(label)) is False:
            print(f"plot.py: note: {tr.path} has no action_N columns, no actions_{label}.png",
                  file=sys.stderr)
        if all(tr.has(c) for c in ("VMT", "VHT_mainline", "VHT", "Vehicles")):
            loaded.append((label, tr))
        else:
            print(f"plot.py: note: {tr.path} has no VMT/VHT/Vehicles values (not a traffic env), "
                  f"left out of day.png", file=sys.stderr)
    if loaded:
        guarded(errors, " / ".join(t.path for _, t in loaded), plot_day,
                [(shown(l), t) for l, t in loaded], opts, w)

    densities = []
    for label in ordered(spaces, approaches):
        d = guarded(errors, spaces[label], lambda p=spaces[label]: Density(read_csv(p, ["time_s"])))
        if d is not None:
            densities.append((label, d))
    if densities:
        guarded(errors, "timespace", plot_timespace, densities, opts, w, shown)
    if target_path:
        target = guarded(errors, target_path, lambda: Density(read_csv(target_path, ["time_s"])))
        if target is not None:
            guarded(errors, target_path, plot_painter, target, densities, opts, w, shown)

    for e in errors:
        print(f"plot.py: error: {e}", file=sys.stderr)
    return EXIT_BAD_INPUT if errors else 0


def moving_mean(v, n):
    if n <= 1 or v.size == 0:
        return v
    ok = np.isfinite(v)
    s = centred_sum(np.where(ok, v, 0.0), n)
    c = centred_sum(ok.astype(float), n)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(c > 0, s / c, np.nan)


def run_compare(opts):
    labels = opts.labels or [os.path.basename(os.path.normpath(d)) for d in opts.dirs]
    if len(labels) != len(opts.dirs):
        raise InputError(f"--labels: {len(labels)} labels for {len(opts.dirs)} run directories")
    runs, errors = [], []
    for d, label in zip(opts.dirs, labels):
        path = os.path.join(d, "progress.csv")
        if not os.path.isdir(d):
            errors.append(f"{d}: run directory not found")
            continue
        try:
            t = read_csv(path, ["AverageReturn"])
            require_values(t, "AverageReturn")
            runs.append((label, t))
        except InputError as e:
            errors.append(str(e))
    if errors:
        for e in errors:
            print(f"plot.py: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    w = Writer(make_out_dir(opts.out))
    use_steps = all(t.has("EnvSteps") for _, t in runs)
    fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
    for k, (label, t) in enumerate(runs):
        x = t.col("EnvSteps") if use_steps else (
            t.col("Iteration") if t.has("Iteration") else np.arange(t.rows, dtype=float))
        ret = moving_mean(t.col("AverageReturn"), opts.smooth)
        c = f"C{k % 10}"
        ax.plot(x, ret, color=c, label=label)
        if t.has("StdReturn"):
            std = moving_mean(np.nan_to_num(t.col("StdReturn")), opts.smooth)
            ax.fill_between(x, ret - std, ret + std, color=c, alpha=0.15)
    ax.set_xlabel("environment steps" if use_steps else "iteration")
    ax.set_ylabel("average return" + (f" ({opts.smooth}-iteration mean)" if opts.smooth > 1 else ""))
    ax.set_title(opts.title or "learning curves (+- StdReturn)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best")
    try:
        w.save(fig, "compare.png")
    except InputError as e:
        print(f"plot.py: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0


def make_out_dir(path):
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as e:
        raise InputError(f"{path}: cannot create the output directory ({e.strerror})")
    return path


def positive(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got '{text}'")
    if not (v > 0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"expected a positive number, got '{text}'")
    return v


def hour_of_day(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an hour of the day, got '{text}'")
    if not 0 <= v < 24:
        raise argparse.ArgumentTypeError(f"expected an hour in [0, 24), got '{text}'")
    return v


def positive_int(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got '{text}'")
    if v < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got '{text}'")
    return v


def parse(argv):
    if argv and argv[0] == "compare":
        p = argparse.ArgumentParser(prog="plot.py compare",
                                    description="Learning curves of several runs on one figure.")
        p.add_argument("dirs", nargs="+", metavar="RUN_DIR")
        p.add_argument("--labels", nargs="+", help="one label per run (default: folder names)")
        p.add_argument("--out", default=".", help="output folder (default: .)")
        p.add_argument("--smooth", type=positive_int, default=1,
                       help="moving mean over this many iterations (default 1: none)")
        p.add_argument("--title", default="")
        opts = p.parse_args(argv[1:])
        opts.mode = "compare"
        return opts
    p = argparse.ArgumentParser(prog="plot.py", description=__doc__.split("\n\n")[0],
                                epilog="See also: plot.py compare --help")
    p.add_argument("run_dir", metavar="RUN_DIR")
    p.add_argument("--out", help="output folder (default: RUN_DIR)")
    p.add_argument("--start-hour", type=hour_of_day, default=12.0,
                   help="clock time of time_s = 0, for the time axes (default 12)")
    p.add_argument("--elapsed", action="store_true",
                   help="label time axes in minutes since the start instead of clock time")
    p.add_argument("--cell-length-m", type=positive, default=None,
                   help="cell length; time-space x axis in km instead of cell index")
    p.add_argument("--smooth-min", type=positive, default=5.0,
                   help="window of the space-mean speed in day.png, minutes (default 5)")
    p.add_argument("--cmap", default=TRAFFIC_CMAP, help=f"density colormap (default {TRAFFIC_CMAP})")
    opts = p.parse_args(argv)
    if opts.cmap not in plt.colormaps():
        p.error(f"--cmap: unknown colormap '{opts.cmap}'")
    if opts.elapsed:
        opts.start_hour = None
    opts.mode = "run"
    return opts


def main(argv=None):
    if _IMPORT_ERROR is not None:
        print(f"plot.py: error: needs numpy and matplotlib ({_IMPORT_ERROR}); run it with "
              f"/usr/bin/python3", file=sys.stderr)
        return EXIT_NO_MATPLOTLIB
    opts = parse(sys.argv[1:] if argv is None else argv)
    try:
        return run_compare(opts) if opts.mode == "compare" else run_plot(opts)
    except InputError as e:
        print(f"plot.py: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())
