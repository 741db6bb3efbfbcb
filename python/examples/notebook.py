"""A notebook session in one file: solve an instance, prototype an FHHF stage in Python and swap
it in, run a small sweep on it, and draw a figure. Run it from the repository root after the
build (it is also a test: tests/python/test_example.py):

    PYTHONPATH=build/python build/mapfbench-python python/examples/notebook.py [OUT_DIR]

Each block below is one notebook cell.
"""

import os
import sys
import tempfile

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

import mapfbench
from mapfbench.analysis import load_results, summarize

out = sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp(prefix="mapfbench-notebook-")
MAP, SCEN = "data/maps/warehouse-small.map", "data/scen/warehouse-small-random-1.scen"

# --- 1. Solve one instance with FHHF ------------------------------------------------------------
record, solution = mapfbench.solve(MAP, SCEN, agents=100, planner="fhhf",
                                   params={"horizon": 5}, seed=1, threads=2)
print("fhhf: %s, SOC %d (lower bound %d), TNBE %.2f ms, %d timesteps"
      % (record["status"], record["soc"], record["soc_lb"], record["tnbe_ms"],
         solution.shape[0] - 1))
# solution[t, i] is agent i's (x, y) at timestep t; the validator checks it independently.
instance = mapfbench.Instance(MAP, SCEN, 100)
print("validated:", mapfbench.validate(instance, solution))


# --- 2. A grouper prototyped in Python: conflict components with scipy ---------------------------
class ScipyComponents(mapfbench.Grouper):
    """agents linked by detected conflicts share a group (scipy connected components)"""

    def group(self, ctx, agents, conflicts):
        index = np.searchsorted(agents, conflicts)  # conflicts are among `agents`
        graph = coo_matrix((np.ones(len(index)), (index[:, 0], index[:, 1])),
                           shape=(len(agents), len(agents)))
        return connected_components(graph, directed=False)[1]  # one label per agent


mapfbench.register("grouper", "scipy_components", ScipyComponents, replace=True)
mine = mapfbench.solve(MAP, SCEN, 100, "fhhf", {"horizon": 5, "grouper": "scipy_components"},
                       seed=1, threads=2)
twin = mapfbench.solve(MAP, SCEN, 100, "fhhf", {"horizon": 5, "grouper": "conflict_components"},
                       seed=1, threads=2)
print("python grouper: SOC %d, its C++ twin: SOC %d, same solution: %s"
      % (mine.record["soc"], twin.record["soc"], np.array_equal(mine.solution, twin.solution)))
assert np.array_equal(mine.solution, twin.solution)

# --- 3. The same sweep on it: the paper's grouper against the prototype -----------------------
sweep = mapfbench.Sweep({
    "name": "notebook",
    "maps": [MAP],
    "scenarios": {"files": "data/scen/warehouse-small-random-*.scen"},
    "agents": [25, 50, 100],
    "seeds": [0, 1],
    "horizons": [5],
    "time_limit_s": 30,
    "threads": 2,
    "planners": [
        {"planner": "fhhf", "label": "fhhf-reachability"},
        {"planner": "fhhf", "label": "fhhf-scipy", "params": {"grouper": "scipy_components"}},
        {"planner": "pibt"},
    ],
})
results_dir = os.path.join(out, "results")
summary = sweep.run(results_dir, resume=True,
                    progress=lambda rec, done, total: print(
                        "  [%2d/%d] %-10s N=%-3d seed=%d %s" % (done, total, rec["label"],
                                                               rec["agents"], rec["seed"],
                                                               rec["status"])))
print("sweep: %d runs, %d failed, %.1f s" % (summary["ran"], summary["failed"],
                                            summary["seconds"]))

# --- 4. Analysis on pandas, and one figure -------------------------------------------------------
df = load_results(results_dir)  # one row per run; params.*, stats.*, components.* columns
table = summarize(df, "tnbe_ms", by=["label", "agents"])  # one observation per instance
print(table.to_string(index=False))

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, ax = plt.subplots(figsize=(4.6, 3.1))
for label, rows in table.groupby("label"):
    ax.plot(rows["agents"], rows["gmean"], marker="o", label="%s (n=%d)" % (label, rows["n"].min()))
    ax.fill_between(rows["agents"], rows["lo"], rows["hi"], alpha=0.2)
ax.set_yscale("log")
ax.set_xlabel("number of agents $N$")
ax.set_ylabel("TNBE [ms]")
ax.legend(title="geometric mean, 95% CI", frameon=False)
figure = os.path.join(out, "tnbe.png")
fig.savefig(figure, dpi=150, bbox_inches="tight")
print("figure:", figure)
