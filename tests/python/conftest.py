"""Shared helpers of the Python tests: the source tree, the lwrl command (to compare with) and
the BeATS scenarios when present. ctest sets PYTHONPATH, LWRL_SOURCE_DIR and LWRL_CLI."""
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("LWRL_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("LWRL_CLI", str(SOURCE / "build" / "tools" / "lwrl" / "lwrl"))


def experiment(rel):
    return str(SOURCE / "experiments" / rel)


def run_cli(*args, cwd=None):
    """Runs the lwrl command; returns (exit code, stdout, stderr)."""
    p = subprocess.run([CLI, "--log-level", "warn", *map(str, args)], capture_output=True,
                       text=True, cwd=cwd, timeout=240)
    return p.returncode, p.stdout, p.stderr


def beats_dir():
    d = os.environ.get("LWRL_BEATS_DIR") or str(SOURCE.parent / "shared" / "data" / "beats")
    return Path(d) if Path(d).is_dir() else None


@pytest.fixture
def cli():
    if not os.access(CLI, os.X_OK):
        pytest.fail(f"the lwrl command is not built at {CLI}")
    return run_cli


@pytest.fixture
def beats():
    d = beats_dir()
    if d is None:
        pytest.skip("BeATS scenarios not found (set LWRL_BEATS_DIR)")
    return d
