"""Tables of the numbers behind the figures, as Markdown and/or LaTeX (booktabs): per map, N x H
of the online planner against the baseline (when the results hold both), then a table per map
of every planner and label present.

    python3 -m mapfbench.analysis tables DIR [DIR...] [--format markdown|latex|both] [--out FILE]
        [--online NAME] [--baseline NAME] [--level 0.95] [--interval log-t|bootstrap]
"""

import argparse
import math
import os
import re
import sys

from mapfbench.analysis import paper
from mapfbench.analysis.results import (ResultsError, exclusion_lines, load_results, sort_key,
                                        unique_runs, warn)
from mapfbench.analysis.stats import METHODS, describe_method


class Table:
    """A titled grid of already formatted cells; `data` keeps the raw numbers of each row so
    callers (and tests) can check values without parsing text."""

    def __init__(self, title, label, columns):
        self.title = title
        self.label = label
        self.columns = columns  # [(markdown header, latex header, align 'l'|'r')]
        self.rows = []
        self.data = []
        self.breaks = set()  # row indices that start a new block (e.g. a new N)
        self.notes = []

    def add(self, cells, data, new_block=False):
        if new_block and self.rows:
            self.breaks.add(len(self.rows))
        self.rows.append(cells)
        self.data.append(data)


def fmt_num(x, digits=3):
    """About `digits` significant figures, never scientific notation for table-sized numbers."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    ax = abs(x)
    if ax == 0:
        return "0"
    decimals = max(0, digits - 1 - int(math.floor(math.log10(ax))))
    return "%.*f" % (decimals, x)


def fmt_interval(s, digits=3, n=None):
    """'center (lo–hi)' with the bounds at the centre's precision; ', n=K' when the statistic
    rests on another number of instances than the row's n."""
    if s.n == 0:
        return "–"
    center = fmt_num(s.center, digits)
    decimals = len(center.split(".")[1]) if "." in center else 0
    text = center
    if math.isfinite(s.lo) and math.isfinite(s.hi):
        text = "%s (%.*f–%.*f)" % (center, decimals, s.lo, decimals, s.hi)
    if n is not None and s.n != n:
        text += ", n=%d" % s.n
    return text


def pct(x):
    return fmt_num(100.0 * x, 3) + "%" if x == x else "–"


def paper_table(ms, online_name, baseline_name):
    on, base = paper.pretty(online_name), paper.pretty(baseline_name)
    series_header = "series" if ms.multiple_labels else "H"
    columns = [
        ("N", "$N$", "r"),
        (series_header, "$H$" if not ms.multiple_labels else "series", "r"),
        ("runs", "runs", "r"),
        ("n", "$n$", "r"),
        ("success %s" % on, "succ.\\ %s" % on, "r"),
        ("success %s" % base, "succ.\\ %s" % base, "r"),
        ("TNBE %s [ms]" % on, "TNBE %s [ms]" % on, "r"),
        ("TNBE %s [ms]" % base, "TNBE %s [ms]" % base, "r"),
        ("TNBE ratio", "TNBE ratio", "r"),
        ("step p50 [ms]", "step p50 [ms]", "r"),
        ("step p99 [ms]", "step p99 [ms]", "r"),
        ("SOC/LB %s" % on, "SOC/LB %s" % on, "r"),
        ("SOC/LB %s" % base, "SOC/LB %s" % base, "r"),
    ]
    table = Table("%s: %s vs %s" % (ms.map_name, on, base),
                  "tab:%s-%s-vs-%s" % (ms.map_name, online_name, baseline_name), columns)
    entries = [(n, key, cell) for key, cells in ms.cells.items() for n, cell in cells.items()]
    entries.sort(key=lambda e: (e[0], sort_key(e[1][0]), sort_key(e[1][1])))
    last_n = None
    for n, key, cell in entries:
        label = key[1] if not ms.multiple_labels else ms.series_label(key)
        k = cell.instances
        table.add([
            str(n), "–" if label is None else str(label), str(cell.runs), str(k),
            pct(cell.success_rate), pct(cell.base_success_rate),
            fmt_interval(cell.tnbe_online, n=k), fmt_interval(cell.tnbe_base, n=k),
            fmt_interval(cell.tnbe_ratio, n=k),
            fmt_num(cell.step_p50.center), fmt_num(cell.step_p99.center),
            fmt_interval(cell.soc_online, 4, n=k), fmt_interval(cell.soc_base, 4, n=k),
        ], {
            "agents": n, "label": key[0], "horizon": key[1], "runs": cell.runs, "ok": cell.ok,
            "n": k, "success_rate": cell.success_rate,
            "base_success_rate": cell.base_success_rate, "tnbe_online": cell.tnbe_online,
            "tnbe_base": cell.tnbe_base, "tnbe_ratio": cell.tnbe_ratio,
            "step_p50": cell.step_p50, "step_p99": cell.step_p99,
            "soc_online": cell.soc_online, "soc_base": cell.soc_base,
        }, new_block=(last_n is not None and n != last_n))
        last_n = n
    unpaired = len(ms.unpaired) + len(ms.ambiguous)
    if unpaired:
        table.notes.append("%d %s runs had no %s partner and are missing from the %s columns."
                           % (unpaired, on, base, base))
    return table


def generic_table(series, map_name, level, method):
    columns = [
        ("planner", "planner", "l"),
        ("H", "$H$", "r"),
        ("N", "$N$", "r"),
        ("runs", "runs", "r"),
        ("n", "$n$", "r"),
        ("success", "success", "r"),
        ("TNBE [ms]", "TNBE [ms]", "r"),
        ("total [ms]", "total [ms]", "r"),
        ("step p99 [ms]", "step p99 [ms]", "r"),
        ("SOC/LB", "SOC/LB", "r"),
        ("makespan/LB", "makespan/LB", "r"),
    ]
    table = Table("%s: all planners" % map_name, "tab:%s-all" % map_name, columns)
    last = None
    for (label, horizon), cells in series.items():
        for agents in sorted(cells):
            cell = cells[agents]
            ok = cell.ok_rows
            total = paper.interval_of(ok, "total_ms", level, method)
            mk = paper.interval_of(ok, "makespan_ratio", level, method)
            k = cell.instances
            table.add([
                paper.pretty(label), "–" if horizon is None else str(horizon), str(agents),
                str(cell.runs), str(k), pct(cell.success_rate),
                fmt_interval(cell.tnbe_online, n=k), fmt_interval(total, n=k),
                fmt_num(cell.step_p99.center), fmt_interval(cell.soc_online, 4, n=k),
                fmt_interval(mk, 4, n=k),
            ], {
                "label": label, "horizon": horizon, "agents": agents, "runs": cell.runs,
                "ok": cell.ok, "n": k, "tnbe": cell.tnbe_online, "total": total,
                "step_p99": cell.step_p99, "soc": cell.soc_online, "makespan": mk,
            }, new_block=(last is not None and (label, horizon) != last))
            last = (label, horizon)
    return table


def build_tables(df, online=None, baseline=None, level=0.95, method="log-t", source="input"):
    """Paper tables (when the results hold an online planner and a baseline; chosen as the
    figures choose them when not named) then a generic table per map."""
    df = unique_runs(df)
    online, baseline = paper.choose_planners(df, online, baseline, source)
    tables = []
    if online is not None and baseline is not None:
        for ms in paper.paper_summaries(df, online, baseline, level, method):
            if len(ms.baseline):
                tables.append(paper_table(ms, online, baseline))
    else:
        warn("no %s in the results; only the per-planner tables are printed"
             % ("online planner" if online is None else "baseline"))
    for map_name, series in paper.series_summaries(df, level, method).items():
        tables.append(generic_table(series, map_name, level, method))
    return tables


# --------------------------------------------------------------------------------------------
# Rendering


def render_markdown(tables, preamble):
    out = [line for line in preamble] + [""]
    for t in tables:
        out.append("### %s" % t.title)
        out.append("")
        out.append("| " + " | ".join(c[0] for c in t.columns) + " |")
        out.append("|" + "|".join("---:" if c[2] == "r" else ":---" for c in t.columns) + "|")
        for row in t.rows:
            out.append("| " + " | ".join(cell.replace("|", "\\|") for cell in row) + " |")
        for note in t.notes:
            out.append("")
            out.append("_%s_" % note)
        out.append("")
    return "\n".join(out)


_LATEX_SPECIAL = {"&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_", "{": r"\{",
                  "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
                  "\\": r"\textbackslash{}"}


def latex_escape(text):
    text = "".join(_LATEX_SPECIAL.get(ch, ch) for ch in text)
    return text.replace("±", r"$\pm$").replace("–", "--")


def render_latex(tables, preamble):
    out = ["% " + line for line in preamble]
    out.append("% Needs \\usepackage{booktabs}.")
    for t in tables:
        out.append("")
        # table*: 10-13 columns do not fit one column of a two-column paper.
        out.append("\\begin{table*}[t]")
        out.append("  \\centering")
        out.append("  \\caption{%s}" % latex_escape(t.title))
        out.append("  \\label{%s}" % re.sub(r"[^A-Za-z0-9:._-]", "-", t.label))
        out.append("  \\small")
        out.append("  \\begin{tabular}{%s}" % "".join(c[2] for c in t.columns))
        out.append("    \\toprule")
        # Headers are already LaTeX (math mode for N and H); only cells are escaped.
        out.append("    " + " & ".join(c[1] for c in t.columns) + " \\\\")
        out.append("    \\midrule")
        for i, row in enumerate(t.rows):
            if i in t.breaks:
                out.append("    \\addlinespace")
            out.append("    " + " & ".join(latex_escape(cell) for cell in row) + " \\\\")
        out.append("    \\bottomrule")
        out.append("  \\end{tabular}")
        for note in t.notes:
            out.append("  \\par\\smallskip{\\footnotesize %s}" % latex_escape(note))
        out.append("\\end{table*}")
    return "\n".join(out) + "\n"


def preamble_lines(df, level, method):
    what = describe_method(method, level)
    lines = ["%s over instances: n instances (map, scenario, agents, seed), each counted once as "
             "the median of its runs; only runs that are success && valid count for times and "
             "quality; runs counts every run." % (what[0].upper() + what[1:]),
             "TNBE ratio: per instance, online TNBE / paired baseline TNBE (matched budget, or "
             "the same instance), then their geometric mean."]
    lines += exclusion_lines(unique_runs(df))
    return lines


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m mapfbench.analysis tables",
                                 description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("dirs", nargs="+", metavar="DIR",
                    help="result directory (holding results.jsonl) or a .jsonl file")
    ap.add_argument("--format", choices=("markdown", "latex", "both"), default="both",
                    help="output format (default both)")
    ap.add_argument("--out", metavar="FILE", default=None,
                    help="write to FILE instead of stdout; with --format both, FILE's extension "
                         "is replaced by .md and .tex")
    ap.add_argument("--online", default=None,
                    help="online planner or label (default: fhhf, else the first online planner)")
    ap.add_argument("--baseline", default=None,
                    help="baseline planner or label (default: lacam_star, lacam or pibt, "
                         "whichever the results hold)")
    ap.add_argument("--level", type=float, default=0.95, help="confidence level (default 0.95)")
    ap.add_argument("--interval", choices=METHODS, default="log-t",
                    help="interval of the geometric means (default log-t)")
    args = ap.parse_args(argv)
    if not 0 < args.level < 1:
        ap.error("--level must be between 0 and 1")
    try:
        df = load_results(args.dirs)
        if len(df) == 0:
            raise ResultsError("%s: no results" % " ".join(args.dirs))
        tables = build_tables(df, args.online, args.baseline, args.level, args.interval,
                              " ".join(args.dirs))
    except ResultsError as e:
        print("error: %s" % e, file=sys.stderr)
        return 2
    pre = preamble_lines(df, args.level, args.interval)
    outputs = []
    if args.format in ("markdown", "both"):
        outputs.append((".md", render_markdown(tables, pre)))
    if args.format in ("latex", "both"):
        outputs.append((".tex", render_latex(tables, pre)))
    if args.out is None:
        sys.stdout.write("\n".join(text for _, text in outputs))
        return 0
    targets = [args.out] if len(outputs) == 1 else [
        os.path.splitext(args.out)[0] + ext for ext, _ in outputs]
    try:
        for path, (_, text) in zip(targets, outputs):
            if os.path.dirname(path):
                os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            print(path)
    except OSError as e:
        print("error: cannot write %s: %s" % (e.filename, e.strerror), file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BrokenPipeError:  # output piped into head: not an error of the tables
        sys.stderr.close()
        sys.exit(0)
