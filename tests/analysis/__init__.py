"""Tests of the analysis (python/mapfbench/analysis, and the wrappers in analysis/): run from
the repository root with
build/mapfbench-python -m unittest discover -s tests/analysis -t .
(ctest runs them so). They import the package from python/ of the checkout, without the
compiled extension, as a laptop that never built anything does; the figure tests skip where
matplotlib is missing.
"""

import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ANALYSIS = os.path.join(REPO, "analysis")  # the wrapper scripts
PYTHON = os.path.join(REPO, "python")  # the package
DATA = os.path.join(REPO, "tests", "data", "analysis")
SAMPLE = os.path.join(DATA, "sample_results.jsonl")
SAMPLE_TORN = os.path.join(DATA, "sample_results_torn.jsonl")

if PYTHON not in sys.path:
    sys.path.insert(0, PYTHON)


def sample_lines(path=SAMPLE):
    """The sample's JSONL lines, without newlines."""
    with open(path, encoding="utf-8") as f:
        return f.read().splitlines()


def write_jsonl(directory, records, name="results.jsonl"):
    """Writes records (dicts) as a JSONL file in `directory`; returns its path."""
    import json
    path = os.path.join(directory, name)
    with open(path, "w", encoding="utf-8") as f:
        for r in records:
            f.write(json.dumps(r) + "\n")
    return path
