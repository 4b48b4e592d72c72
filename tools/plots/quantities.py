"""Quantities drawn from the traces: centred window sums and means, and the space-mean speed
(Edie's definition: distance travelled over time spent)."""

import numpy as np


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



def moving_mean(v, n):
    """Mean of v over the window of n entries centred on each entry, NaN entries left out."""
    if n <= 1 or v.size == 0:
        return v
    ok = np.isfinite(v)
    s = centred_sum(np.where(ok, v, 0.0), n)
    c = centred_sum(ok.astype(float), n)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(c > 0, s / c, np.nan)
