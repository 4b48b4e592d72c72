"""Time axes on clock time: round-time ticks, 'HH:MM' labels (or minutes since the start), and
the time span a trace's rows cover."""

import math

import numpy as np
from matplotlib.ticker import FixedLocator, FuncFormatter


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


def step_extent(t):
    """Row k of a trace covers (t_k - dt, t_k]: the rows are written at the end of each step."""
    dt = float(np.median(np.diff(t))) if t.size > 1 else 1.0
    return t[0] - dt, t[-1]
