"""Lifelong MAPF results: throughput tables and throughput-against-team-size figures.

Reads the JSONL records of `mapfbench lifelong` and of lifelong sweeps (records with
"mode": "lifelong"; others are ignored), groups them by instance (the LoRR problem, or the map
the tasks were generated on), team size and planner label, and reports medians over the runs of
a group (seeds, repeats), with n stated.

    python3 analysis/lifelong.py table RESULTS...            # markdown, one row per group
    python3 analysis/lifelong.py table RESULTS... --wide     # one row per instance and N
    python3 analysis/lifelong.py figure RESULTS... --out throughput.png
    python3 analysis/lifelong.py trips --map MAP --solution SOL.txt --events EVENTS.jsonl
    python3 analysis/lifelong.py seeds RESULTS... --base pibt --other fhhf

`seeds` compares two planners over a family of generated problems (the same map and N, many
tasks seeds): one row per tasks seed with both throughputs and their ratio, then per N the
mean and median of each, the median and geometric mean of the per-seed ratio, and the sign
count (seeds where the other planner is ahead / behind / equal) with its two-sided sign-test
p-value. Only seeds both planners completed are paired; the rest are counted as unpaired.

`trips` reads one run's executed solution and finished errands (`mapfbench lifelong --output
SOL.txt --events EVENTS.jsonl`) and compares every trip (from an agent's previous finished
errand, or t = 0, to the next) with the shortest distance from where it began: how far the
scheduler sent the agents, and how many steps the planner lost on the way.

RESULTS are sweep output folders (their results.jsonl) or .jsonl files. Standard library only,
except the figure, which needs matplotlib.
"""

import argparse
import heapq
import json
import math
import os
import statistics
import sys

RESULTS_FILE = "results.jsonl"


class LifelongError(Exception):
    """Bad input; the message names the file (and line)."""


def _path_of(path):
    if os.path.isdir(path):
        candidate = os.path.join(path, RESULTS_FILE)
        if not os.path.isfile(candidate):
            raise LifelongError("%s: directory has no %s" % (path, RESULTS_FILE))
        return candidate
    if os.path.isfile(path):
        return path
    raise LifelongError("%s: no such file or directory" % path)


def load(paths):
    """Every lifelong record of the given folders or files. A torn last line (a killed sweep) is
    skipped with a warning; a bad line anywhere else is an error naming it."""
    records = []
    for p in paths:
        path = _path_of(p)
        with open(path, "r", encoding="utf-8") as f:
            lines = f.read().split("\n")
        while lines and not lines[-1].strip():
            lines.pop()
        for i, line in enumerate(lines):
            if not line.strip():
                continue
            try:
                r = json.loads(line)
            except ValueError:
                if i == len(lines) - 1:
                    print("warning: %s:%d: torn last line skipped" % (path, i + 1), file=sys.stderr)
                    continue
                raise LifelongError("%s:%d: not a JSON record" % (path, i + 1))
            if isinstance(r, dict) and r.get("mode") == "lifelong":
                r["_where"] = "%s:%d" % (path, i + 1)
                records.append(r)
    return records


def instance_of(r):
    """The LoRR problem's name, or the map's name for generated tasks."""
    problem = r.get("problem")
    if problem:
        base = os.path.basename(problem)
        return base[:-5] if base.endswith(".json") else base
    return r.get("map_name") or "unknown"


def _median(values):
    values = [v for v in values if isinstance(v, (int, float)) and not isinstance(v, bool)]
    return statistics.median(values) if values else None


def summarize(records):
    """One row per (instance, agents, label): medians over the group's runs."""
    groups = {}
    for r in records:
        key = (instance_of(r), r.get("agents"), r.get("label") or r.get("planner"))
        groups.setdefault(key, []).append(r)
    rows = []
    for (inst, agents, label), rs in sorted(groups.items(), key=lambda kv: (kv[0][0], kv[0][1] or 0, kv[0][2])):
        ok = [r for r in rs if r.get("success")]
        rows.append({
            "instance": inst,
            "agents": agents,
            "label": label,
            "n": len(rs),
            "ok": len(ok),
            "steps": _median([r.get("steps") for r in rs]),
            "throughput": _median([r.get("throughput") for r in ok]),
            "tasks_finished": _median([r.get("tasks_finished") for r in ok]),
            "step_ms_p50": _median([r.get("step_ms_p50") for r in ok]),
            "step_ms_p99": _median([r.get("step_ms_p99") for r in ok]),
            "step_ms_max": _median([r.get("step_ms_max") for r in ok]),
            "step_overruns": _median([r.get("step_overruns") for r in ok]),
            "step_time_limit_ms": rs[0].get("step_time_limit_ms"),
        })
    return rows


def _fmt(v, digits=None):
    """None as a dash; with `digits`, fixed decimals; else an integer unless it has a fraction
    (a median of two counts)."""
    if v is None:
        return "–"
    if digits is not None:
        return "%.*f" % (digits, v)
    if isinstance(v, float) and not v.is_integer():
        return "%.1f" % v
    return "%d" % v


def table(rows):
    out = ["| instance | N | planner | n (ok) | throughput | tasks | step p50 ms | step p99 ms "
           "| step max ms | overruns |",
           "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        out.append("| %s | %s | %s | %d (%d) | %s | %s | %s | %s | %s | %s |" % (
            r["instance"], _fmt(r["agents"]), r["label"], r["n"], r["ok"],
            _fmt(r["throughput"], 3), _fmt(r["tasks_finished"]), _fmt(r["step_ms_p50"], 2),
            _fmt(r["step_ms_p99"], 2), _fmt(r["step_ms_max"], 2), _fmt(r["step_overruns"])))
    return "\n".join(out)


def wide_table(rows):
    """One row per (instance, N); per planner 'throughput (p99 ms)'; the best throughput bold."""
    labels = sorted({r["label"] for r in rows})
    cells = {}
    for r in rows:
        cells[(r["instance"], r["agents"], r["label"])] = r
    keys = sorted({(r["instance"], r["agents"]) for r in rows}, key=lambda k: (k[0], k[1] or 0))
    out = ["| instance | N | " + " | ".join(labels) + " |",
           "|---|---:|" + "---:|" * len(labels)]
    for inst, agents in keys:
        present = [cells.get((inst, agents, l)) for l in labels]
        best = max([c["throughput"] for c in present if c and c["throughput"] is not None],
                   default=None)
        parts = []
        for c in present:
            if not c or c["throughput"] is None:
                parts.append("–")
                continue
            text = "%s (%s)" % (_fmt(c["throughput"], 3), _fmt(c["step_ms_p99"], 1))
            parts.append("**%s**" % text if c["throughput"] == best else text)
        out.append("| %s | %s | %s |" % (inst, _fmt(agents), " | ".join(parts)))
    return "\n".join(out)


def figure(rows, out_path):
    """Throughput (top) and step p99 (bottom) against N, one column per instance."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise LifelongError("the figure needs matplotlib (Debian: python3-matplotlib)")
    instances = sorted({r["instance"] for r in rows})
    labels = sorted({r["label"] for r in rows})
    fig, axes = plt.subplots(2, len(instances), figsize=(4.2 * len(instances), 6.4), squeeze=False)
    for col, inst in enumerate(instances):
        for label in labels:
            pts = sorted((r["agents"], r) for r in rows
                         if r["instance"] == inst and r["label"] == label
                         and r["throughput"] is not None)
            if not pts:
                continue
            n = min(r["ok"] for _, r in pts)
            xs = [a for a, _ in pts]
            axes[0][col].plot(xs, [r["throughput"] for _, r in pts], marker="o",
                              label="%s (n=%d)" % (label, n))
            axes[1][col].plot(xs, [r["step_ms_p99"] for _, r in pts], marker="o", label=label)
        axes[0][col].set_title(inst)
        axes[0][col].set_ylabel("throughput (tasks / step)")
        axes[1][col].set_ylabel("step p99 (ms)")
        axes[1][col].set_yscale("log")
        for ax in axes[:, col]:
            ax.set_xlabel("agents N")
            ax.grid(True, alpha=0.3)
        axes[0][col].legend(fontsize=8)
        limit = next((r["step_time_limit_ms"] for r in rows
                      if r["instance"] == inst and r["step_time_limit_ms"]), None)
        if limit:
            axes[1][col].axhline(limit, color="grey", linestyle="--", linewidth=1)
    fig.tight_layout()
    fig.savefig(out_path, dpi=120)
    plt.close(fig)


def read_map(path):
    """A MovingAI (or LoRR) map as (width, height, passable rows); 'E' cells are free."""
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise LifelongError("%s: %s" % (path, e.strerror))
    try:
        height = int(lines[1].split()[1])
        width = int(lines[2].split()[1])
        rows = lines[4:4 + height]
    except (IndexError, ValueError):
        raise LifelongError("%s: not a MovingAI map (type, height, width, map lines)" % path)
    if len(rows) != height or any(len(r) < width for r in rows):
        raise LifelongError("%s: fewer map rows or columns than its header says" % path)
    return width, height, [[c in ".GSE" for c in r[:width]] for r in rows]


def read_solution(path):
    """The configurations of a LaCAM-format solution: a list of [(x, y)] per timestep."""
    configs, in_solution = [], False
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if line == "solution=":
                in_solution = True
            elif in_solution and line:
                _, _, cells = line.partition(":")
                try:
                    pairs = [p.strip(",") for p in cells.replace("(", "").split(")")]
                    configs.append([tuple(int(v) for v in p.split(",")) for p in pairs if p])
                except ValueError:
                    raise LifelongError("%s:%d: expected 't:(x,y),...'" % (path, n))
    if not configs:
        raise LifelongError("%s: no 'solution=' section" % path)
    return configs


def distance(passable, width, height, a, b):
    """Shortest 4-connected distance from a to b (A* with the Manhattan distance), or None."""
    def h(c):
        return abs(c[0] - b[0]) + abs(c[1] - b[1])
    best = {a: 0}
    frontier = [(h(a), 0, a)]
    while frontier:
        _, g, c = heapq.heappop(frontier)
        if c == b:
            return g
        if g > best[c]:
            continue
        x, y = c
        for n in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if 0 <= n[0] < width and 0 <= n[1] < height and passable[n[1]][n[0]] \
                    and g + 1 < best.get(n, g + 2):
                best[n] = g + 1
                heapq.heappush(frontier, (g + 1 + h(n), g + 1, n))
    return None


def trips(map_path, solution_path, events_path):
    """Every trip of a run: (agent, began, ended, steps, shortest distance at its start)."""
    width, height, passable = read_map(map_path)
    configs = read_solution(solution_path)
    last, out = {}, []
    with open(events_path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            try:
                e = json.loads(line)
                agent, t, goal = e["agent"], e["t"], (e["x"], e["y"])
            except (ValueError, KeyError, TypeError):
                raise LifelongError("%s:%d: expected an event {t, agent, x, y, ...}"
                                    % (events_path, n))
            began = last.get(agent, 0)
            last[agent] = t
            if t >= len(configs) or agent >= len(configs[0]):
                raise LifelongError("%s:%d: agent %d at t=%d is not in %s"
                                    % (events_path, n, agent, t, solution_path))
            d = distance(passable, width, height, configs[began][agent], goal)
            out.append((agent, began, t, t - began, d))
    return out


def trip_summary(rows):
    """Markdown: trips, mean steps, mean distance at the start, mean excess, share with excess."""
    if not rows:
        raise LifelongError("no finished errands")
    steps = [r[3] for r in rows]
    dist = [r[4] for r in rows if r[4] is not None]
    excess = [r[3] - r[4] for r in rows if r[4] is not None]
    late = sum(1 for e in excess if e > 0)
    return ("| trips | steps mean | distance mean | excess mean | trips with excess |\n"
            "|---:|---:|---:|---:|---:|\n"
            "| %d | %.3f | %.3f | %.4f | %.2f %% |"
            % (len(rows), statistics.fmean(steps), statistics.fmean(dist),
               statistics.fmean(excess), 100.0 * late / len(excess)))


def pair_seeds(records, base, other):
    """{(instance, agents): [(tasks_seed, base throughput, other throughput)]}, sorted by seed,
    and how many records found no completed partner. Records are paired on instance, N, tasks
    seed and planner seed; a label listed twice for one key is an error (rerun into a fresh
    folder, or give one of the runs another label)."""
    runs = {}
    for r in records:
        label = r.get("label") or r.get("planner")
        if label not in (base, other) or r.get("tasks_seed") is None:
            continue
        key = (instance_of(r), r.get("agents"), r.get("tasks_seed"), r.get("seed"))
        slot = runs.setdefault(key, {})
        if label in slot:
            raise LifelongError("%s: a second %s run for %s N=%s tasks seed %s seed %s (first at %s)"
                                % (r.get("_where", "record"), label, key[0],
                                   key[1], key[2], key[3], slot[label].get("_where", "?")))
        slot[label] = r
    families, unpaired = {}, 0
    for (inst, agents, tseed, _), slot in sorted(runs.items(),
                                                 key=lambda kv: (kv[0][0], kv[0][1] or 0,
                                                                 kv[0][2], kv[0][3] or 0)):
        b, o = slot.get(base), slot.get(other)
        if not (b and o and b.get("success") and o.get("success")
                and b.get("throughput") and o.get("throughput") is not None):
            unpaired += len(slot)
            continue
        families.setdefault((inst, agents), []).append((tseed, b["throughput"], o["throughput"]))
    return families, unpaired


def sign_test_p(ahead, behind):
    """Two-sided exact sign-test p-value (ties dropped): how often a fair coin gives a split at
    least this uneven."""
    n = ahead + behind
    if n == 0:
        return 1.0
    k = min(ahead, behind)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def seeds_summary(rows):
    """The family figures of [(tasks_seed, base, other)]."""
    ratios = [o / b for _, b, o in rows]
    ahead = sum(1 for _, b, o in rows if o > b)
    behind = sum(1 for _, b, o in rows if o < b)
    return {
        "n": len(rows),
        "base_mean": statistics.fmean(b for _, b, _ in rows),
        "other_mean": statistics.fmean(o for _, _, o in rows),
        "base_median": statistics.median(b for _, b, _ in rows),
        "other_median": statistics.median(o for _, _, o in rows),
        "ratio_median": statistics.median(ratios),
        "ratio_geomean": math.exp(statistics.fmean(math.log(r) for r in ratios)),
        "ahead": ahead,
        "behind": behind,
        "equal": len(rows) - ahead - behind,
        "p": sign_test_p(ahead, behind),
    }


def seeds_tables(families, base, other, unpaired=0):
    """Markdown: per family a per-seed table, then one summary table over the families."""
    if not families:
        raise LifelongError("no tasks seed has completed runs of both %s and %s" % (base, other))
    out = []
    for (inst, agents), rows in sorted(families.items(), key=lambda kv: (kv[0][0], kv[0][1] or 0)):
        out.append("%s, N = %s" % (inst, _fmt(agents)))
        out.append("")
        out.append("| tasks seed | %s | %s | %s / %s |" % (base, other, other, base))
        out.append("|---:|---:|---:|---:|")
        for tseed, b, o in rows:
            out.append("| %d | %.4f | %.4f | %.4f |" % (tseed, b, o, o / b))
        out.append("")
    out.append("| instance | N | seeds | %s mean | %s mean | %s median | %s median | ratio median "
               "| ratio geomean | %s ahead / behind / equal | sign-test p |"
               % (base, other, base, other, other))
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|")
    for (inst, agents), rows in sorted(families.items(), key=lambda kv: (kv[0][0], kv[0][1] or 0)):
        s = seeds_summary(rows)
        out.append("| %s | %s | %d | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %d / %d / %d | %.3f |"
                   % (inst, _fmt(agents), s["n"], s["base_mean"], s["other_mean"],
                      s["base_median"], s["other_median"], s["ratio_median"], s["ratio_geomean"],
                      s["ahead"], s["behind"], s["equal"], s["p"]))
    if unpaired:
        out.append("")
        out.append("%d run(s) without a completed partner left out." % unpaired)
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    t = sub.add_parser("table", help="markdown table of medians")
    t.add_argument("results", nargs="+")
    t.add_argument("--wide", action="store_true", help="one row per instance and N")
    f = sub.add_parser("figure", help="throughput and step p99 against N")
    f.add_argument("results", nargs="+")
    f.add_argument("--out", required=True, help="image file (.png, .pdf, .svg)")
    r = sub.add_parser("trips", help="one run's trips against the shortest distances")
    r.add_argument("--map", required=True)
    r.add_argument("--solution", required=True, help="mapfbench lifelong --output")
    r.add_argument("--events", required=True, help="mapfbench lifelong --events")
    s = sub.add_parser("seeds", help="two planners over tasks seeds: per seed, mean, median, signs")
    s.add_argument("results", nargs="+")
    s.add_argument("--base", required=True, help="the planner label compared against")
    s.add_argument("--other", required=True, help="the planner label compared")
    args = ap.parse_args(argv)
    try:
        if args.command == "trips":
            print(trip_summary(trips(args.map, args.solution, args.events)))
            return 0
        records = load(args.results)
        if not records:
            raise LifelongError("no lifelong records in %s" % ", ".join(args.results))
        if args.command == "seeds":
            families, unpaired = pair_seeds(records, args.base, args.other)
            print(seeds_tables(families, args.base, args.other, unpaired))
            return 0
        rows = summarize(records)
        if args.command == "table":
            print(wide_table(rows) if args.wide else table(rows))
        else:
            figure(rows, args.out)
            print("wrote %s" % args.out)
    except LifelongError as e:
        print("error: %s" % e, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
