"""Tests of the Python analysis (analysis/): run from the repo root with
build/mapfbench-python -m unittest discover -s tests/analysis -t .
(ctest runs them so; the figure tests skip where matplotlib is missing).
"""

import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ANALYSIS = os.path.join(REPO, "analysis")
DATA = os.path.join(REPO, "tests", "data", "analysis")
SAMPLE = os.path.join(DATA, "sample_results.jsonl")
SAMPLE_TORN = os.path.join(DATA, "sample_results_torn.jsonl")

# The scripts import their module from their own folder; the tests do the same.
if ANALYSIS not in sys.path:
    sys.path.insert(0, ANALYSIS)


def sample_lines(path=SAMPLE):
    """The sample's JSONL lines, without newlines."""
    with open(path, encoding="utf-8") as f:
        return f.read().splitlines()
