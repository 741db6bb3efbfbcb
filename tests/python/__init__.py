"""Tests of the Python bindings (python/): the package staged in the build folder, imported
with PYTHONPATH=<build>/python (ctest sets it, and MAPFBENCH_BINARY to the CLI the results are
compared with). From the repository root:
PYTHONPATH=build/python build/mapfbench-python -m unittest discover -s tests/python -t .
"""

import os
import subprocess

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(REPO, "tests", "data")
EMPTY_MAP = os.path.join("tests", "data", "empty-8-8.map")
EMPTY_SCEN = os.path.join("tests", "data", "empty-8-8-random-1.scen")
WAREHOUSE_MAP = os.path.join("data", "maps", "warehouse-small.map")
WAREHOUSE_SCEN = os.path.join("data", "scen", "warehouse-small-random-1.scen")
RANDOM_MAP = os.path.join("data", "maps", "random-32-32-10-seed1.map")
RANDOM_SCEN = os.path.join("data", "scen", "random-32-32-10-seed1-random-1.scen")

# The tests name files relative to the repository root, as a user pasting the README does.
os.chdir(REPO)


def binary():
    return os.environ.get("MAPFBENCH_BINARY") or os.path.join(REPO, "build", "mapfbench")


def cli(*args, timeout=600):
    """Runs the mapfbench CLI; returns the CompletedProcess (text)."""
    return subprocess.run([binary()] + [str(a) for a in args], capture_output=True, text=True,
                          timeout=timeout)


def read_lacam(path):
    """The solution of a LaCAM-format file as an array (T + 1, N, 2) of (x, y)."""
    rows = []
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    body = lines[lines.index("solution=") + 1:]
    for line in body:
        if not line.strip():
            continue
        _, cells = line.split(":", 1)
        pairs = [p for p in cells.replace("(", "").split("),") if p.strip()]
        rows.append([[int(v) for v in p.split(",")] for p in pairs])
    return np.array(rows, dtype=np.int32)


# What differs between two runs of the same configuration: the clock, and the build/machine.
VOLATILE = ("tnbe_ms", "total_ms", "warmup_ms", "step_ms_p50", "step_ms_p99", "step_ms_max", "git_rev",
            "host")


def stable(record):
    """A record without its timings (stats included: they hold per-stage times)."""
    out = {k: v for k, v in record.items() if k not in VOLATILE and k != "stats"}
    return out
