#!/usr/bin/env python3
"""Print the numbers behind the FHHF paper's figures as Markdown and/or LaTeX (booktabs) tables:
per map, N x H against the baseline, plus a generic table of every planner present.

Usage: analysis/tables.py DIR [DIR...] [--format markdown|latex|both] [--out FILE]
"""

import argparse
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import mapfbench_results as mr  # noqa: E402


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


def pct(x):
    return mr.fmt_num(100.0 * x, 3) + "%" if x == x else "–"


def paper_table(ms, online_name, baseline_name):
    on, base = mr.pretty(online_name), mr.pretty(baseline_name)
    series_header = "series" if ms.multiple_labels else "H"
    columns = [
        ("N", "$N$", "r"),
        (series_header, "$H$" if not ms.multiple_labels else "series", "r"),
        ("runs", "runs", "r"),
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
    entries = []
    for key, cells in ms.cells.items():
        for n, cell in cells.items():
            entries.append((n, key, cell))
    entries.sort(key=lambda e: (e[0], mr._sort_key(e[1][0]), mr._sort_key(e[1][1])))
    last_n = None
    for n, key, cell in entries:
        label = key[1] if not ms.multiple_labels else ms.series_label(key)
        table.add([
            str(n), "–" if label is None else str(label), str(cell.runs),
            pct(cell.success_rate), pct(cell.base_success_rate),
            mr.fmt_mean_ci(cell.tnbe_online), mr.fmt_mean_ci(cell.tnbe_base),
            mr.fmt_mean_ci(cell.tnbe_ratio),
            mr.fmt_num(cell.step_p50.mean), mr.fmt_num(cell.step_p99.mean),
            mr.fmt_mean_ci(cell.soc_online, 4), mr.fmt_mean_ci(cell.soc_base, 4),
        ], {
            "agents": n, "label": key[0], "horizon": key[1], "runs": cell.runs, "ok": cell.ok,
            "success_rate": cell.success_rate, "base_success_rate": cell.base_success_rate,
            "tnbe_online": cell.tnbe_online, "tnbe_base": cell.tnbe_base,
            "tnbe_ratio": cell.tnbe_ratio, "step_p50": cell.step_p50, "step_p99": cell.step_p99,
            "soc_online": cell.soc_online, "soc_base": cell.soc_base,
        }, new_block=(last_n is not None and n != last_n))
        last_n = n
    unpaired = len(ms.unpaired) + len(ms.ambiguous)
    if unpaired:
        table.notes.append("%d %s runs had no %s partner and are missing from the %s columns."
                           % (unpaired, on, base, base))
    return table


def generic_table(records, map_name):
    columns = [
        ("planner", "planner", "l"),
        ("H", "$H$", "r"),
        ("N", "$N$", "r"),
        ("runs", "runs", "r"),
        ("success", "success", "r"),
        ("TNBE [ms]", "TNBE [ms]", "r"),
        ("total [ms]", "total [ms]", "r"),
        ("step p99 [ms]", "step p99 [ms]", "r"),
        ("SOC/LB", "SOC/LB", "r"),
        ("makespan/LB", "makespan/LB", "r"),
    ]
    table = Table("%s: all planners" % map_name, "tab:%s-all" % map_name, columns)
    last = None
    for (label, horizon, agents), group in mr.group_by(records, ("label", "horizon",
                                                                 "agents")).items():
        ok = [r for r in group if mr.is_ok(r)]
        tnbe = mr.mean_ci(mr.values(ok, "tnbe_ms"))
        total = mr.mean_ci(mr.values(ok, "total_ms"))
        p99 = mr.mean_ci(mr.values(ok, "step_ms_p99"))
        soc = mr.mean_ci([mr.ratio(r, "soc", "soc_lb") for r in ok])
        mk = mr.mean_ci([mr.ratio(r, "makespan", "makespan_lb") for r in ok])
        table.add([
            mr.pretty(label), "–" if horizon is None else str(horizon), str(agents),
            str(len(group)), pct(mr.rate(group)), mr.fmt_mean_ci(tnbe), mr.fmt_mean_ci(total),
            mr.fmt_num(p99.mean), mr.fmt_mean_ci(soc, 4), mr.fmt_mean_ci(mk, 4),
        ], {
            "label": label, "horizon": horizon, "agents": agents, "runs": len(group),
            "ok": len(ok), "tnbe": tnbe, "total": total, "step_p99": p99, "soc": soc,
            "makespan": mk,
        }, new_block=(last is not None and (label, horizon) != last))
        last = (label, horizon)
    return table


def build_tables(records, online_name="fhhf", baseline_name="lacam_star", level=0.95):
    """Paper tables (when both planners are present) then generic tables, per map."""
    records = mr.unique_runs(records)
    tables = []
    have_online = any(mr.matches_name(r, online_name) for r in records)
    have_base = any(mr.matches_name(r, baseline_name) for r in records)
    if have_online and have_base:
        for ms in mr.paper_summaries(records, online_name, baseline_name, level):
            if ms.baseline:
                tables.append(paper_table(ms, online_name, baseline_name))
    else:
        mr.warn("no %s runs%s; only the per-planner tables are printed"
                % (online_name if not have_online else baseline_name,
                   "" if have_online or have_base else " nor %s runs" % baseline_name))
    for (map_name,), group in mr.group_by(records, ("map_name",)).items():
        tables.append(generic_table(group, map_name))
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
        # table*: 10-12 columns do not fit one column of a two-column paper.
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


def preamble_lines(records, level):
    lines = ["Mean ± %g%% confidence interval (Student t) over runs; only runs that are "
             "success && valid count for times and quality." % (100 * level),
             "TNBE ratio is the mean of per-instance ratios of paired runs (matched budget, or "
             "the same map/scenario/agents/seed)."]
    lines += mr.exclusion_lines(mr.unique_runs(records))
    return lines


def main(argv=None):
    ap = argparse.ArgumentParser(description=" ".join(
        line.strip() for line in __doc__.split("\n\n")[0].splitlines()))
    ap.add_argument("dirs", nargs="+", metavar="DIR",
                    help="result directory (holding results.jsonl) or a .jsonl file")
    ap.add_argument("--format", choices=("markdown", "latex", "both"), default="both",
                    help="output format (default both)")
    ap.add_argument("--out", metavar="FILE", default=None,
                    help="write to FILE instead of stdout; with --format both, FILE's extension "
                         "is replaced by .md and .tex")
    ap.add_argument("--online", default="fhhf", help="online planner or label (default fhhf)")
    ap.add_argument("--baseline", default="lacam_star",
                    help="baseline planner or label (default lacam_star)")
    ap.add_argument("--level", type=float, default=0.95,
                    help="confidence level (default 0.95)")
    args = ap.parse_args(argv)
    if not 0 < args.level < 1:
        ap.error("--level must be between 0 and 1")
    try:
        records = mr.load(args.dirs)
        if not records:
            raise mr.ResultsError("%s: no results" % " ".join(args.dirs))
        tables = build_tables(records, args.online, args.baseline, args.level)
    except mr.ResultsError as e:
        print("error: %s" % e, file=sys.stderr)
        return 2
    pre = preamble_lines(records, args.level)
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
