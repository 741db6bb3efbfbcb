#!/usr/bin/env python3
"""Draw the FHHF paper's figures from mapfbench sweep results, one set per map: TNBE ratio online /
baseline vs N (Fig. 2), SOC/SOC_LB vs N (Fig. 3), TNBE in ms, per-step planning time, success rate.

Usage: analysis/figures.py DIR [DIR...] [--out FIGDIR] [--baseline lacam_star]
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import mapfbench_results as mr  # noqa: E402

try:
    import matplotlib
except ImportError as e:  # the usual cause: a python3 on PATH that is not the one with matplotlib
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
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402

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


def n_range_text(cells):
    ns = [c for c in cells if c > 0]
    if not ns:
        return "no runs"
    lo, hi = min(ns), max(ns)
    return "n=%d" % lo if lo == hi else "n=%d–%d" % (lo, hi)


def line_with_band(ax, xs, summaries, color, label, linestyle="-", marker="o", band_alpha=0.18):
    """Mean line with a shaded CI band; points without a counted run are left out, and a point
    from a single run gets no band (an interval from one sample would be a lie)."""
    pts = [(x, s) for x, s in zip(xs, summaries) if s.n > 0]
    if not pts:
        return []
    px = [x for x, _ in pts]
    ax.plot(px, [s.mean for _, s in pts], color=color, linestyle=linestyle, marker=marker,
            label=label)
    lo = [s.lo if math.isfinite(s.lo) else float("nan") for _, s in pts]
    hi = [s.hi if math.isfinite(s.hi) else float("nan") for _, s in pts]
    ax.fill_between(px, lo, hi, color=color, alpha=band_alpha, linewidth=0)
    return [s.n for _, s in pts]


def agent_ticks(ax, agents):
    agents = sorted(set(agents))
    if len(agents) <= 12:
        ax.set_xticks(agents)
    ax.set_xlabel("number of agents $N$")


def legend(ax, counts, level):
    title = "mean, %g%% CI (%s per point)" % (100 * level, n_range_text(counts))
    entries = len(ax.get_legend_handles_labels()[0])
    if entries > 3:
        # Many series: inside the axes the legend would hide the lines it explains.
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False, title=title,
                  title_fontsize=7, alignment="left")
    else:
        ax.legend(loc="best", frameon=False, title=title, title_fontsize=7, alignment="left")


def plain_log_axis(ax):
    """Log scale labelled 1, 2, 5, 10, ... instead of powers of ten: readers compare values."""
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: "%g" % v))
    ax.yaxis.set_minor_formatter(NullFormatter())


def fig_tnbe_ratio(ms, online_name, baseline_name, colors, out_dir, written):
    fig, ax = plt.subplots(figsize=SINGLE)
    counts, agents = [], []
    for key, cells in ms.cells.items():
        xs = sorted(cells)
        counts += line_with_band(ax, xs, [cells[n].tnbe_ratio for n in xs], colors[key],
                                 ms.series_label(key))
        agents += xs
    if not any(counts):
        plt.close(fig)
        mr.warn("%s: no pair with both %s and %s counted; TNBE ratio figure skipped"
                % (ms.map_name, online_name, baseline_name))
        return
    ax.axhline(1.0, color="0.4", linestyle="--", linewidth=1.0, zorder=0)
    top = ax.get_ylim()[1]
    ax.set_ylim(0, max(top, 1.15))
    ax.annotate("below 1: %s executes sooner" % mr.pretty(online_name), xy=(1.0, 1.0),
                xycoords=("axes fraction", "data"), xytext=(-2, 3), textcoords="offset points",
                ha="right", va="bottom", fontsize=7, color="0.35")
    agent_ticks(ax, agents)
    ax.set_ylabel("TNBE ratio %s / %s (–)" % (mr.pretty(online_name), mr.pretty(baseline_name)))
    ax.set_title("%s: TNBE ratio %s / %s" % (ms.map_name, mr.pretty(online_name),
                                            mr.pretty(baseline_name)))
    legend(ax, counts, ms.level)
    save(fig, out_dir, "tnbe_ratio_%s" % ms.map_name, written)


def fig_tnbe_ms(ms, online_name, baseline_name, colors, out_dir, written):
    fig, ax = plt.subplots(figsize=SINGLE)
    counts, agents = [], []
    for key, cells in ms.cells.items():
        xs = sorted(cells)
        counts += line_with_band(ax, xs, [cells[n].tnbe_online for n in xs], colors[key],
                                 ms.series_label(key))
        agents += xs
    # A baseline's first solution does not depend on the budget it was matched to: pool it.
    xs = sorted(ms.baseline_pooled)
    counts += line_with_band(ax, xs, [ms.baseline_pooled[n]["tnbe"] for n in xs],
                             BASELINE_COLOR, mr.pretty(baseline_name), "--", "s")
    agents += xs
    if not any(counts):
        plt.close(fig)
        return
    plain_log_axis(ax)
    agent_ticks(ax, agents)
    ax.set_ylabel("TNBE [ms] (log scale)")
    ax.set_title("%s: time needed before execution" % ms.map_name)
    legend(ax, counts, ms.level)
    save(fig, out_dir, "tnbe_%s" % ms.map_name, written)


def fig_soc(ms, online_name, baseline_name, colors, out_dir, written):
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
                "%s, budget of %s" % (mr.pretty(baseline_name), ms.series_label(key)), "--", "s",
                band_alpha=0.08)
    else:
        xs = sorted(ms.baseline_pooled)
        counts += line_with_band(ax, xs, [ms.baseline_pooled[n]["soc"] for n in xs],
                                 BASELINE_COLOR, mr.pretty(baseline_name), "--", "s")
        agents += xs
    if not any(counts):
        plt.close(fig)
        mr.warn("%s: no solved run; SOC figure skipped" % ms.map_name)
        return
    agent_ticks(ax, agents)
    ax.set_ylabel("SOC / SOC$_{LB}$ (–, lower is better)")
    ax.set_title("%s: solution quality, %s vs %s" % (ms.map_name, mr.pretty(online_name),
                                                    mr.pretty(baseline_name)))
    legend(ax, counts, ms.level)
    save(fig, out_dir, "soc_ratio_%s" % ms.map_name, written)


def fig_step_times(ms, online_name, colors, out_dir, written):
    """Box plots over runs of each run's median and 99th-percentile step time, per N and H."""
    keys = ms.series()
    agents = sorted(set(n for cells in ms.cells.values() for n in cells))
    if not any(ms.cells[k][n].step_p50_values for k in keys for n in ms.cells[k]):
        mr.warn("%s: no per-step times recorded; step-time figure skipped" % ms.map_name)
        return
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 3.1), sharey=True)
    width = 0.8 / max(1, len(keys))
    all_values = []
    for ax, attr, title in ((axes[0], "step_p50_values", "median step per run (p50)"),
                            (axes[1], "step_p99_values", "99th-percentile step per run (p99)")):
        for j, key in enumerate(keys):
            data, pos = [], []
            for i, n in enumerate(agents):
                cell = ms.cells[key].get(n)
                if cell is not None and getattr(cell, attr):
                    data.append(getattr(cell, attr))
                    pos.append(i + (j - (len(keys) - 1) / 2.0) * width)
            if not data:
                continue
            all_values += [v for d in data for v in d]
            box = ax.boxplot(data, positions=pos, widths=width * 0.85, patch_artist=True,
                             manage_ticks=False, flierprops={"markersize": 2.5})
            for patch in box["boxes"]:
                patch.set_facecolor(colors[key])
                patch.set_alpha(0.55)
            for med in box["medians"]:
                med.set_color("black")
        ax.set_xticks(range(len(agents)))
        ax.set_xticklabels([str(n) for n in agents])
        ax.set_xlabel("number of agents $N$")
        ax.set_title(title)
        ax.grid(axis="x", visible=False)
    positive = [v for v in all_values if v > 0]
    if positive and max(positive) / min(positive) > 30:
        plain_log_axis(axes[0])
    axes[0].set_ylabel("planning time per step [ms]")
    handles = [Patch(facecolor=colors[k], alpha=0.55, label=ms.series_label(k)) for k in keys]
    axes[1].legend(handles=handles, frameon=False, loc="upper left")
    fig.suptitle("%s: %s per-step planning time (distribution over runs)"
                 % (ms.map_name, mr.pretty(online_name)), fontsize=9, y=1.03)
    save(fig, out_dir, "step_time_%s" % ms.map_name, written)


def fig_success(map_name, records, out_dir, written):
    """Success rate of every planner on the map, drawn only when some run did not count. Bars,
    not lines: series at 100% would hide each other."""
    if all(mr.is_ok(r) for r in records):
        return
    groups = mr.group_by(records, ("label", "horizon"))
    keys = list(groups)
    multiple = len(set(r["label"] for r in records)) > 1
    colors = series_colors(keys)
    agents = sorted(set(r["agents"] for r in records))
    width = 0.8 / len(keys)
    fig, ax = plt.subplots(figsize=(max(SINGLE[0], 1.2 + 0.35 * len(keys) * len(agents)),
                                    SINGLE[1]))
    for j, key in enumerate(keys):
        by_n = mr.group_by(groups[key], ("agents",))
        xs, ys, ns = [], [], []
        for i, n in enumerate(agents):
            group = by_n.get((n,))
            if group:
                xs.append(i + (j - (len(keys) - 1) / 2.0) * width)
                ys.append(100.0 * mr.rate(group))
                ns.append(len(group))
        bars = ax.bar(xs, ys, width=width * 0.9, color=colors[key],
                      label=mr.series_name(mr.pretty(key[0]), key[1], multiple))
        for bar, y, n in zip(bars, ys, ns):
            if y < 100.0:
                ax.annotate("%.0f%%\n(%d runs)" % (y, n), (bar.get_x() + bar.get_width() / 2, y),
                            xytext=(0, 2), textcoords="offset points", ha="center",
                            va="bottom", fontsize=6)
    ax.set_xticks(range(len(agents)))
    ax.set_xticklabels([str(n) for n in agents])
    ax.set_xlabel("number of agents $N$")
    ax.set_ylim(0, 112)
    ax.set_ylabel("success rate (solved and valid) [%]")
    ax.set_title("%s: success rate" % map_name)
    ax.grid(axis="x", visible=False)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
    save(fig, out_dir, "success_rate_%s" % map_name, written)


def make_figures(records, out_dir, online_name="fhhf", baseline_name="lacam_star", level=0.95,
                 source="input"):
    """Write every figure; returns the written paths. Raises ResultsError on unusable input."""
    if not records:
        raise mr.ResultsError("%s: no results" % source)
    records = mr.unique_runs(records)
    mr.select_or_fail(records, online_name, "online", source)
    mr.select_or_fail(records, baseline_name, "baseline", source)
    written = []
    with plt.rc_context(STYLE):
        for ms in mr.paper_summaries(records, online_name, baseline_name, level):
            if ms.unpaired:
                mr.warn("%s: %d %s runs without a %s partner (left out of the TNBE ratio)"
                        % (ms.map_name, len(ms.unpaired), online_name, baseline_name))
            if ms.ambiguous:
                mr.warn("%s: %d %s runs with several unmatched %s runs on their instance; "
                        "pick one entry with --baseline LABEL"
                        % (ms.map_name, len(ms.ambiguous), online_name, baseline_name))
            colors = series_colors(ms.series())
            if ms.baseline:
                fig_tnbe_ratio(ms, online_name, baseline_name, colors, out_dir, written)
            else:
                mr.warn("%s: no %s runs on this map; TNBE ratio figure skipped"
                        % (ms.map_name, baseline_name))
            fig_tnbe_ms(ms, online_name, baseline_name, colors, out_dir, written)
            fig_soc(ms, online_name, baseline_name, colors, out_dir, written)
            fig_step_times(ms, online_name, colors, out_dir, written)
        for (map_name,), group in mr.group_by(records, ("map_name",)).items():
            fig_success(map_name, group, out_dir, written)
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0] + " " +
                                 __doc__.splitlines()[1].strip())
    ap.add_argument("dirs", nargs="+", metavar="DIR",
                    help="result directory (holding results.jsonl) or a .jsonl file")
    ap.add_argument("--out", default=None, metavar="FIGDIR",
                    help="output folder (default: DIR/figures of the first DIR)")
    ap.add_argument("--online", default="fhhf", help="online planner or label (default fhhf)")
    ap.add_argument("--baseline", default="lacam_star",
                    help="baseline planner or label (default lacam_star)")
    ap.add_argument("--level", type=float, default=0.95,
                    help="confidence level of the bands (default 0.95)")
    args = ap.parse_args(argv)
    if not 0 < args.level < 1:
        ap.error("--level must be between 0 and 1")
    out = args.out
    if out is None:
        first = args.dirs[0]
        out = os.path.join(first if os.path.isdir(first) else os.path.dirname(first) or ".",
                           "figures")
    try:
        records = mr.load(args.dirs)
        written = make_figures(records, out, args.online, args.baseline, args.level,
                               " ".join(args.dirs))
    except mr.ResultsError as e:
        print("error: %s" % e, file=sys.stderr)
        return 2
    for line in mr.exclusion_lines(records):
        print(line)
    for path in written:
        print(path)
    return 0 if written else 2


if __name__ == "__main__":
    sys.exit(main())
