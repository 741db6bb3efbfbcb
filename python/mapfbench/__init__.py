"""mapfbench for Python: the C++ planners, validator and sweeps of mapfbench, components written
in Python, and the analysis of result files on pandas.

    import mapfbench
    record, solution = mapfbench.solve("data/maps/random-32-32-10-seed1.map",
                                       "data/scen/random-32-32-10-seed1-random-1.scen",
                                       agents=50, planner="fhhf", params={"horizon": 5})

`solution` is a NumPy array (T + 1, N, 2) of (x, y) per timestep and agent; `record` is the
result record `mapfbench solve` prints (docs/result-schema.md). The analysis
(`mapfbench.analysis`) is pure Python and works without the compiled extension.
"""

import atexit as _atexit

__version__ = "0.1.0"

try:
    from mapfbench import _core
except ImportError as _e:  # a checkout used for the analysis only, or a build without bindings
    _core = None
    _CORE_ERROR = _e
else:
    _CORE_ERROR = None

# The names that need the compiled extension.
_CORE_NAMES = (
    "Error", "InvalidSolution", "Map", "Scenario", "Instance", "Violation", "SolveResult",
    "load_map", "load_scenario", "solve", "validate", "find_violation", "planners", "components",
    "catalog", "Sweep", "lifelong", "LifelongResult", "register", "unregister", "registered",
    "Registration", "git_revision",
)

if _core is not None:
    from mapfbench._core import Error, Instance, Map, Scenario, Violation  # noqa: F401
    from mapfbench._core import git_revision, load_map, load_scenario  # noqa: F401
    from mapfbench._api import (InvalidSolution, LifelongResult, SolveResult,  # noqa: F401
                                Sweep, catalog, components, find_violation, lifelong,
                                planners, solve, validate)
    from mapfbench._components import (Registration, register, registered,  # noqa: F401
                                      unregister)

    # Components registered from Python leave the C++ registries before the interpreter goes.
    _atexit.register(_core._unregister_all)

# Base classes of Python components; they need nothing compiled.
from mapfbench._components import (CongestionModule, Context, Grouper,  # noqa: F401,E402
                                  OnlinePlanner, Resolver)


def __getattr__(name):
    if name in _CORE_NAMES:
        raise ImportError(
            "mapfbench.%s needs the compiled extension mapfbench._core, which is not importable "
            "here (%s). Build it (cmake builds python/ by default; see README, Python) or "
            "`pip install --no-build-isolation .`; the analysis, mapfbench.analysis, works "
            "without it." % (name, _CORE_ERROR), name=name)
    raise AttributeError("module 'mapfbench' has no attribute %r" % name)
