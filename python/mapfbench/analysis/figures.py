"""Figures from mapfbench results, one set per map, PNG (150 dpi) and PDF.

With an online planner and a baseline in the results (by default FHHF and LaCAM*, else what the
results hold): the FHHF paper's TNBE ratio online / baseline vs N (Fig. 2), SOC/SOC_LB vs N
(Fig. 3), TNBE in ms and per-step planning times. Without such a pair (e.g. no online planner):
the absolute figures of every planner (TNBE, SOC/SOC_LB, step times of online planners). A
success-rate panel is added where some run did not count.

Every point is the geometric mean over instances (one observation per instance) with its
confidence interval; every legend entry says its n.

    python3 -m mapfbench.analysis figures DIR [DIR...] [--out FIGDIR] [--online NAME]
        [--baseline NAME] [--level 0.95] [--interval log-t|bootstrap]
"""

import argparse
import os
import sys

try:
    import matplotlib
except ImportError as e:  # the usual cause: a python3 that is not the one with matplotlib
    _MISSING = ("matplotlib is not importable by %s (%s); install python3-matplotlib and "
                "python3-numpy, or run this with an interpreter that has them, e.g. the build's "
                "mapfbench-python" % (sys.executable, e))
    if __name__ == "__main__":  # as a command: one line and exit 2, like any other bad setup
        print("error: " + _MISSING, file=sys.stderr)
        sys.exit(2)
    # As a module: an ImportError the importer can handle (the tests skip on it), never an exit.
    raise ImportError(_MISSING, name="matplotlib") from e

matplotlib.use("Agg")  # headless: CI and batch nodes have no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402

from mapfbench.analysis import paper  # noqa: E402
from mapfbench.analysis.results import (ResultsError, exclusion_lines,  # noqa: E402
                                        load_results, py, series_name, sort_key, unique_runs,
                                        warn)
from mapfbench.analysis.stats import METHODS, describe_method  # noqa: E402

STYLE = {
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "lines.linewidth": 1.4,
    "lines.markersize": 4,
    # Type 42 (TrueType) fonts: publishers reject the Type 3 fonts matplotlib embeds by default.
    "pdf.fonttype": 42,
    "ps.fonttype": 42,
}
SINGLE = (4.6, 3.1)  # readable at one column width after scaling
BASELINE_COLOR = "0.2"
DPI = 150


def series_colors(keys):
    cmap = plt.get_cmap("tab10")
    return {k: cmap(i % 10) for i, k in enumerate(keys)}


def save(fig, out_dir, stem, written):
    os.makedirs(out_dir, exist_ok=True)
    for ext in ("png", "pdf"):
        path = os.path.join(out_dir, "%s.%s" % (stem, ext))
        # No creation date, so re-running on the same results gives the same file.
        meta = {"CreationDate": None} if ext == "pdf" else {"Software": None}
        fig.savefig(path, dpi=DPI, bbox_inches="tight", metadata=meta)
        written.append(path)
    plt.close(fig)


def n_text(counts):
    ns = [c for c in counts if c > 0]
    if not ns:
        return "no runs"
    lo, hi = min(ns), max(ns)
    return "n=%d" % lo if lo == hi else "n=%d–%d" % (lo, hi)


def line_with_band(ax, xs, summaries, color, label, linestyle="-", marker="o", band_alpha=0.18):
    """Geometric-mean line with its interval as a band; points without a counted instance are
    left out, and a point from one instance gets no band (no interval from one value). The
    legend entry says the n (instances per point)."""
    pts = [(x, s) for x, s in zip(xs, summaries) if s.n > 0]
    if not pts:
        return []
    px = [x for x, _ in pts]
    counts = [s.n for _, s in pts]
    ax.plot(px, [s.center for _, s in pts], color=color, linestyle=linestyle, marker=marker,
            label="%s (%s)" % (label, n_text(counts)))
    ax.fill_between(px, [s.lo for _, s in pts], [s.hi for _, s in pts], color=color,
                    alpha=band_alpha, linewidth=0)
    return counts


def agent_ticks(ax, agents):
    agents = sorted(set(agents))
    if len(agents) <= 12:
        ax.set_xticks(agents)
    ax.set_xlabel("number of agents $N$")


def legend(ax, level, method, loc="best"):
    title = "%s; n = instances" % describe_method(method, level)
    entries = len(ax.get_legend_handles_labels()[0])
    if entries > 3:
        # Many series: inside the axes the legend would hide the lines it explains.
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False, title=title,
                  title_fontsize=7, alignment="left")
    else:
        ax.legend(loc=loc, frameon=False, title=title, title_fontsize=7, alignment="left")


def plain_log_axis(ax):
    """Log scale labelled 1, 2, 5, 10, ... instead of powers of ten: readers compare values."""
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: "%g" % v))
    ax.yaxis.set_minor_formatter(NullFormatter())


class Figures:
    """The figures of one result set, written into `out_dir`."""

    def __init__(self, out_dir, level, method):
        self.out_dir = out_dir
        self.level = level
        self.method = method
        self.written = []

    # -- the paper's comparison -------------------------------------------------------------

    def tnbe_ratio(self, ms, online, baseline, colors):
        fig, ax = plt.subplots(figsize=SINGLE)
        counts, agents = [], []
        for key, cells in ms.cells.items():
            xs = sorted(cells)
            counts += line_with_band(ax, xs, [cells[n].tnbe_ratio for n in xs], colors[key],
                                     ms.series_label(key))
            agents += xs
        if not any(counts):
            plt.close(fig)
            warn("%s: no pair with both %s and %s counted; TNBE ratio figure skipped"
                 % (ms.map_name, online, baseline))
            return
        ax.axhline(1.0, color="0.4", linestyle="--", linewidth=1.0, zorder=0)
        plain_log_axis(ax)
        lo, hi = ax.get_ylim()
        ax.set_ylim(min(lo, 0.9), max(hi, 1.15))
        ax.annotate("below 1: %s executes sooner" % paper.pretty(online), xy=(1.0, 1.0),
                    xycoords=("axes fraction", "data"), xytext=(-2, 3),
                    textcoords="offset points", ha="right", va="bottom", fontsize=7, color="0.35")
        agent_ticks(ax, agents)
        ax.set_ylabel("TNBE ratio %s / %s (–, log scale)"
                      % (paper.pretty(online), paper.pretty(baseline)))
        ax.set_title("%s: TNBE ratio %s / %s" % (ms.map_name, paper.pretty(online),
                                                paper.pretty(baseline)))
        # Not "best": matplotlib would not see the annotation at the line y = 1.
        legend(ax, self.level, self.method, loc="lower left")
        save(fig, self.out_dir, "tnbe_ratio_%s" % ms.map_name, self.written)

    def tnbe_paper(self, ms, baseline, colors):
        fig, ax = plt.subplots(figsize=SINGLE)
        counts, agents = [], []
        for key, cells in ms.cells.items():
            xs = sorted(cells)
            counts += line_with_band(ax, xs, [cells[n].tnbe_online for n in xs], colors[key],
                                     ms.series_label(key))
            agents += xs
        # A baseline's first solution does not depend on the budget it was matched to: its
        # copies of an instance are one observation.
        xs = sorted(ms.baseline_pooled)
        counts += line_with_band(ax, xs, [ms.baseline_pooled[n]["tnbe"] for n in xs],
                                 BASELINE_COLOR, paper.pretty(baseline), "--", "s")
        agents += xs
        if not any(counts):
            plt.close(fig)
            return
        self._tnbe_axes(ax, agents, ms.map_name)
        save(fig, self.out_dir, "tnbe_%s" % ms.map_name, self.written)

    def soc_paper(self, ms, online, baseline, colors):
        fig, ax = plt.subplots(figsize=SINGLE)
        counts, agents = [], []
        for key, cells in ms.cells.items():
            xs = sorted(cells)
            counts += line_with_band(ax, xs, [cells[n].soc_online for n in xs], colors[key],
                                     ms.series_label(key))
            agents += xs
        if ms.baseline_per_series:
            for key, cells in ms.cells.items():
                xs = sorted(cells)
                counts += line_with_band(
                    ax, xs, [cells[n].soc_base for n in xs], colors[key],
                    "%s, budget of %s" % (paper.pretty(baseline), ms.series_label(key)), "--",
                    "s", band_alpha=0.08)
        else:
            xs = sorted(ms.baseline_pooled)
            counts += line_with_band(ax, xs, [ms.baseline_pooled[n]["soc"] for n in xs],
                                     BASELINE_COLOR, paper.pretty(baseline), "--", "s")
            agents += xs
        if not any(counts):
            plt.close(fig)
            warn("%s: no solved run; SOC figure skipped" % ms.map_name)
            return
        agent_ticks(ax, agents)
        ax.set_ylabel("SOC / SOC$_{LB}$ (–, lower is better)")
        ax.set_title("%s: solution quality, %s vs %s" % (ms.map_name, paper.pretty(online),
                                                        paper.pretty(baseline)))
        legend(ax, self.level, self.method)
        save(fig, self.out_dir, "soc_ratio_%s" % ms.map_name, self.written)

    # -- any sweep ----------------------------------------------------------------------------

    def tnbe_all(self, map_name, series, colors, multiple):
        fig, ax = plt.subplots(figsize=SINGLE)
        counts, agents = [], []
        for key, cells in series.items():
            xs = sorted(cells)
            counts += line_with_band(ax, xs, [cells[n].tnbe_online for n in xs], colors[key],
                                     series_name(paper.pretty(key[0]), key[1], multiple))
            agents += xs
        if not any(counts):
            plt.close(fig)
            warn("%s: no solved run; TNBE figure skipped" % map_name)
            return
        self._tnbe_axes(ax, agents, map_name)
        save(fig, self.out_dir, "tnbe_%s" % map_name, self.written)

    def soc_all(self, map_name, series, colors, multiple):
        fig, ax = plt.subplots(figsize=SINGLE)
        counts, agents = [], []
        for key, cells in series.items():
            xs = sorted(cells)
            counts += line_with_band(ax, xs, [cells[n].soc_online for n in xs], colors[key],
                                     series_name(paper.pretty(key[0]), key[1], multiple))
            agents += xs
        if not any(counts):
            plt.close(fig)
            warn("%s: no solved run; SOC figure skipped" % map_name)
            return
        agent_ticks(ax, agents)
        ax.set_ylabel("SOC / SOC$_{LB}$ (–, lower is better)")
        ax.set_title("%s: solution quality" % map_name)
        legend(ax, self.level, self.method)
        save(fig, self.out_dir, "soc_ratio_%s" % map_name, self.written)

    def _tnbe_axes(self, ax, agents, map_name):
        plain_log_axis(ax)
        agent_ticks(ax, agents)
        ax.set_ylabel("TNBE [ms] (log scale)")
        ax.set_title("%s: time needed before execution" % map_name)
        legend(ax, self.level, self.method)

    def step_times(self, map_name, series, colors, label_of, planner):
        """Strip plots: one dot per instance (the median of its runs' p50 / p99 step time), a
        bar at the median, per N and series. A box plot of three values would pretend to show a
        distribution."""
        keys = [k for k, cells in series.items()
                if any(c.step_p50_values for c in cells.values())]
        if not keys:
            warn("%s: no per-step times recorded; step-time figure skipped" % map_name)
            return
        agents = sorted(set(n for k in keys for n in series[k]))
        fig, axes = plt.subplots(1, 2, figsize=(7.0, 3.1), sharey=True)
        width = 0.8 / max(1, len(keys))
        all_values = []
        for ax, attr, title in ((axes[0], "step_p50_values", "median step per instance (p50)"),
                                (axes[1], "step_p99_values",
                                 "99th-percentile step per instance (p99)")):
            for j, key in enumerate(keys):
                first = True
                for i, n in enumerate(agents):
                    cell = series[key].get(n)
                    values = getattr(cell, attr) if cell is not None else []
                    if not values:
                        continue
                    all_values += values
                    x0 = i + (j - (len(keys) - 1) / 2.0) * width
                    # Deterministic jitter: the same results give the same picture.
                    offsets = (np.linspace(-0.3, 0.3, len(values)) * width
                               if len(values) > 1 else np.zeros(1))
                    ns = [len(getattr(c, attr)) for c in series[key].values()]
                    ax.scatter(x0 + offsets, values, s=9, color=colors[key], alpha=0.8,
                               linewidths=0, zorder=3,
                               label="%s (%s)" % (label_of(key), n_text(ns)) if first else None)
                    ax.hlines(float(np.median(values)), x0 - 0.4 * width, x0 + 0.4 * width,
                              color="black", linewidth=1.0, zorder=4)
                    first = False
            ax.set_xticks(range(len(agents)))
            ax.set_xticklabels([str(n) for n in agents])
            ax.set_xlabel("number of agents $N$")
            ax.set_title(title)
            ax.grid(axis="x", visible=False)
        positive = [v for v in all_values if v > 0]
        if positive and max(positive) / min(positive) > 30:
            plain_log_axis(axes[0])
        axes[0].set_ylabel("planning time per step [ms]")
        axes[1].legend(frameon=False, loc="upper left", title="dot: one instance; bar: median",
                       title_fontsize=7)
        fig.suptitle("%s: %s per-step planning time" % (map_name, planner), fontsize=9, y=1.03)
        save(fig, self.out_dir, "step_time_%s" % map_name, self.written)

    def success(self, map_name, df):
        """Success rate of every series on the map, drawn only when some run did not count.
        Bars, not lines: series at 100% would hide each other."""
        if df["ok"].all():
            return
        keys = sorted(set((r["label"], py(r["horizon"])) for _, r in df.iterrows()),
                      key=lambda k: tuple(sort_key(v) for v in k))
        multiple = len(set(df["label"])) > 1
        colors = series_colors(keys)
        agents = sorted(set(int(a) for a in df["agents"]))
        width = 0.8 / len(keys)
        fig, ax = plt.subplots(figsize=(max(SINGLE[0], 1.2 + 0.35 * len(keys) * len(agents)),
                                        SINGLE[1]))
        for j, key in enumerate(keys):
            label, horizon = key
            in_series = (df["label"] == label) & (
                df["horizon"].isna() if horizon is None else df["horizon"] == horizon)
            rows = df[in_series.fillna(False).astype(bool)]
            xs, ys, ns = [], [], []
            for i, n in enumerate(agents):
                group = rows[rows["agents"] == n]
                if len(group):
                    xs.append(i + (j - (len(keys) - 1) / 2.0) * width)
                    ys.append(100.0 * float(group["ok"].mean()))
                    ns.append(len(group))
            lo, hi = min(ns), max(ns)
            runs = "%d" % lo if lo == hi else "%d–%d" % (lo, hi)
            bars = ax.bar(xs, ys, width=width * 0.9, color=colors[key],
                          label="%s (%s runs per N)" % (series_name(paper.pretty(label), horizon,
                                                                    multiple), runs))
            for bar, y, n in zip(bars, ys, ns):
                if y < 100.0:
                    ax.annotate("%.0f%%\n(%d runs)" % (y, n),
                                (bar.get_x() + bar.get_width() / 2, y), xytext=(0, 2),
                                textcoords="offset points", ha="center", va="bottom", fontsize=6)
        ax.set_xticks(range(len(agents)))
        ax.set_xticklabels([str(n) for n in agents])
        ax.set_xlabel("number of agents $N$")
        ax.set_ylim(0, 112)
        ax.set_ylabel("success rate (solved and valid) [%]")
        ax.set_title("%s: success rate" % map_name)
        ax.grid(axis="x", visible=False)
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
        save(fig, self.out_dir, "success_rate_%s" % map_name, self.written)


def make_figures(df, out_dir, online=None, baseline=None, level=0.95, source="input",
                 method="log-t"):
    """Writes every figure of the results `df` (load_results) into `out_dir`; returns the
    written paths. `online`/`baseline` name the compared planners (planner or label); left out,
    they are chosen from what the results hold. Raises ResultsError on unusable input."""
    if len(df) == 0:
        raise ResultsError("%s: no results" % source)
    df = unique_runs(df)
    online, baseline = paper.choose_planners(df, online, baseline, source)
    figs = Figures(out_dir, level, method)
    with plt.rc_context(STYLE):
        if online is not None and baseline is not None:
            print("figures: %s against %s" % (online, baseline), file=sys.stderr)
            summaries = paper.paper_summaries(df, online, baseline, level, method)
            for ms in summaries:
                paper.warn_pairing(ms, online, baseline)
                colors = series_colors(ms.series())
                if len(ms.baseline):
                    figs.tnbe_ratio(ms, online, baseline, colors)
                else:
                    warn("%s: no %s runs on this map; TNBE ratio figure skipped"
                         % (ms.map_name, baseline))
                figs.tnbe_paper(ms, baseline, colors)
                figs.soc_paper(ms, online, baseline, colors)
                figs.step_times(ms.map_name, ms.cells, colors, ms.series_label,
                                paper.pretty(online))
            maps_done = set(ms.map_name for ms in summaries)
        else:
            print("figures: no %s in the results; the absolute figures of every planner"
                  % ("online planner" if online is None else "baseline"), file=sys.stderr)
            maps_done = set()
        # Maps without the pair (or every map, without one): the absolute figures.
        for map_name, series in paper.series_summaries(df, level, method).items():
            if map_name in maps_done:
                continue
            multiple = len(set(k[0] for k in series)) > 1
            colors = series_colors(list(series))
            figs.tnbe_all(map_name, series, colors, multiple)
            figs.soc_all(map_name, series, colors, multiple)
            figs.step_times(map_name, series, colors,
                            lambda k, m=multiple: series_name(paper.pretty(k[0]), k[1], m),
                            "online planners'")
        for map_name in sorted(set(df["map_name"])):
            figs.success(map_name, df[df["map_name"] == map_name])
    return figs.written


def main(argv=None):
    doc = __doc__.split("\n\n")
    ap = argparse.ArgumentParser(prog="python3 -m mapfbench.analysis figures",
                                 description=" ".join(doc[0].split()),
                                 epilog=" ".join(doc[2].split()))
    ap.add_argument("dirs", nargs="+", metavar="DIR",
                    help="result directory (holding results.jsonl) or a .jsonl file")
    ap.add_argument("--out", default=None, metavar="FIGDIR",
                    help="output folder (default: DIR/figures of the first DIR)")
    ap.add_argument("--online", default=None,
                    help="online planner or label (default: fhhf, else the first online planner)")
    ap.add_argument("--baseline", default=None,
                    help="baseline planner or label (default: lacam_star, lacam or pibt, "
                         "whichever the results hold)")
    ap.add_argument("--level", type=float, default=0.95,
                    help="confidence level of the bands (default 0.95)")
    ap.add_argument("--interval", choices=METHODS, default="log-t",
                    help="interval of the geometric means: t on logs (default) or percentile "
                         "bootstrap")
    args = ap.parse_args(argv)
    if not 0 < args.level < 1:
        ap.error("--level must be between 0 and 1")
    out = args.out
    if out is None:
        first = args.dirs[0]
        out = os.path.join(first if os.path.isdir(first) else os.path.dirname(first) or ".",
                           "figures")
    try:
        df = load_results(args.dirs)
        written = make_figures(df, out, args.online, args.baseline, args.level,
                               " ".join(args.dirs), args.interval)
    except ResultsError as e:
        print("error: %s" % e, file=sys.stderr)
        return 2
    for line in exclusion_lines(df):
        print(line)
    for path in written:
        print(path)
    return 0 if written else 2


if __name__ == "__main__":
    sys.exit(main())
