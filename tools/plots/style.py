"""Shared figure settings (off-screen Agg backend, resolution, density colormap) and the Writer
that saves each figure and prints its path."""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (after the backend is chosen)

from plots.errors import InputError  # noqa: E402

DPI = 100
TRAFFIC_CMAP = "RdYlGn_r"  # traffic style: green free flow, red congestion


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


def make_out_dir(path):
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as e:
        raise InputError(f"{path}: cannot create the output directory ({e.strerror})")
    return path
