#!/usr/bin/env python3
"""The quality tables of docs/quality.md from sweep results (configs/quality/): per map and N,
each planner's success, medians of SOC/LB, TNBE, total time and step p99, then the paired
figures: fhhf_plus (and each fhhf_plus-... variant a lacam_star run was matched to) minus its
matched lacam_star in SOC/LB, and its TNBE over lacam's first solution, per instance, medians.

Usage: planners/fhhf/scripts/quality_table.py DIR [DIR...]   (each holding results.jsonl)
"""

import collections
import json
import os
import statistics
import sys


def med(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def fmt(x, p=3):
    return "-" if x is None else f"{x:.{p}f}"


def main(dirs):
    rows = []
    for d in dirs:
        with open(os.path.join(d, "results.jsonl")) as f:
            rows += [json.loads(line) for line in f if line.strip()]
    by = collections.defaultdict(list)
    for r in rows:
        by[(r["map_name"], r["agents"])].append(r)
    ratio = lambda r: r["soc"] / r["soc_lb"] if r["success"] and r["soc_lb"] else None  # noqa
    for (m, n) in sorted(by):
        rs = by[(m, n)]
        print(f"\n### {m}, N = {n}\n")
        print("| planner | H | success | SOC/LB | TNBE ms | total ms | step p99 ms |")
        print("|---|---|---|---|---|---|---|")
        for label in ["fhhf_plus", "lacam_star", "fhhf", "lacam"] + sorted(
                {r["label"] for r in rs} - {"fhhf_plus", "lacam_star", "fhhf", "lacam"}):
            g = [r for r in rs if r["label"] == label]
            if not g:
                continue
            h = g[0]["horizon"]
            print(f"| {label} | {h if h is not None else '-'} | "
                  f"{sum(r['success'] for r in g)}/{len(g)} | {fmt(med([ratio(r) for r in g]))} | "
                  f"{fmt(med([r['tnbe_ms'] for r in g]), 0)} | "
                  f"{fmt(med([r['total_ms'] for r in g]), 0)} | "
                  f"{fmt(med([r['step_ms_p99'] for r in g]), 1)} |")
        # Every fhhf_plus variant (label fhhf_plus or fhhf_plus-...) that a lacam_star run was
        # matched to gets its own paired line.
        runs = {r["run_id"]: r for r in rs if r["label"].startswith("fhhf_plus")}
        for name in sorted({r["label"] for r in runs.values()}):
            plus = {k: r for k, r in runs.items() if r["label"] == name}
            diffs, tnbe = [], []
            for r in rs:
                p = plus.get(r.get("matched_run_id"))
                if r["label"] == "lacam_star" and p and ratio(p) and ratio(r):
                    diffs.append(ratio(p) - ratio(r))
            lacam = {r["scen"]: r for r in rs if r["label"] == "lacam" and r["success"]}
            for p in plus.values():
                q = lacam.get(p["scen"])
                if q and p["tnbe_ms"] is not None and q["tnbe_ms"]:
                    tnbe.append(p["tnbe_ms"] / q["tnbe_ms"])
            if not diffs and name != "fhhf_plus":
                continue
            line = (f"\n{name} − lacam_star (matched), SOC/LB, per instance: median "
                    f"{fmt(med(diffs))} over {len(diffs)} pairs"
                    f" ({', '.join(fmt(x) for x in diffs)})")
            if tnbe:
                line += f"; {name} TNBE / lacam TNBE: median {fmt(med(tnbe), 2)} over {len(tnbe)}"
            print(line + ".")

if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
