"""The analysis of mapfbench results on pandas: results into one flat DataFrame, and the
paper's figures, tables and the nightly comparison as functions over it (and as commands:
`python3 -m mapfbench.analysis figures|tables|compare ...`).

    from mapfbench.analysis import load_results, summarize
    df = load_results("results/demo")          # one row per run; params.*, stats.* columns
    summarize(df, "tnbe_ms", by=["map_name", "label", "horizon", "agents"])

Pure Python on pandas, numpy and scipy (matplotlib for the figures): it needs neither the
compiled extension nor a build, so results can be analysed anywhere. The names below are
imported on first use, so a missing dependency is reported by name when it is needed.
"""

import importlib
import sys

# name -> submodule that defines it
_EXPORTS = {
    "load_results": "results", "records_frame": "results", "unique_runs": "results",
    "exclusions": "results", "ResultsError": "results", "INSTANCE": "results",
    "summarize": "stats", "positive_interval": "stats", "per_instance": "stats",
    "pair_runs": "paper", "choose_planners": "paper", "paper_summaries": "paper",
    "series_summaries": "paper",
    "build_tables": "tables", "render_markdown": "tables", "render_latex": "tables",
    "compare_runs": "compare",
    "make_figures": "figures",
}
__all__ = sorted(_EXPORTS)


def _require():
    """Imports pandas and scipy, or raises an ImportError that says what to install."""
    try:
        import pandas  # noqa: F401
        import scipy  # noqa: F401
    except ImportError as e:
        raise ImportError(
            "the analysis needs pandas and scipy, which %s cannot import (%s); install "
            "python3-pandas and python3-scipy, or use an interpreter that has them, e.g. the "
            "build's mapfbench-python" % (sys.executable, e), name=e.name) from e


def __getattr__(name):
    if name not in _EXPORTS:
        raise AttributeError("module 'mapfbench.analysis' has no attribute %r" % name)
    _require()
    value = getattr(importlib.import_module("mapfbench.analysis." + _EXPORTS[name]), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(list(globals()) + __all__)
