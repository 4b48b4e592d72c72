"""`plot.py compare DIR...`: the learning curves of several runs on one figure (compare.png),
e.g. VPG, TNPG, TRPO and PPO on the Bay Bridge (paper, "Comparison of different policy training
algorithms"). Nothing is drawn unless every run's progress.csv reads."""

import os
import sys

from plots.errors import EXIT_BAD_INPUT, InputError
from plots.learning_curve import plot_compare
from plots.style import Writer, make_out_dir
from plots.tables import read_csv, require_values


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
    try:
        plot_compare(runs, opts.smooth, opts.title, w)
    except InputError as e:
        print(f"plot.py: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0
