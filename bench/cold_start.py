#!/usr/bin/env python3
"""Cold-start parity of sweep timings: is the first run of an instance timed like its repeats,
and do in-process and process-isolated sweeps time the same work alike?

    bench/cold_start.py DIR [DIR2]

DIR (and DIR2) are sweep output folders of configs/bench/cold-start*.yaml run with --jobs 1, so
results.jsonl is in execution order. For every (label, map, scenario, agents) the script prints
first / median(other repeats) of tnbe_ms and total_ms; with DIR2 also median(DIR2) / median(DIR)
per group. It exits 1 when a ratio is outside [1/BAR, BAR] (BAR = 1.3, or --bar)."""

import argparse
import json
import statistics
import sys
from pathlib import Path

METRICS = ("tnbe_ms", "total_ms")


def read_groups(folder):
    """Records of one sweep, grouped by instance and label, in execution order."""
    groups = {}
    with open(Path(folder) / "results.jsonl", encoding="utf-8") as f:
        for line in f:
            if not line.strip():
                continue
            r = json.loads(line)
            if not (r.get("success") and r.get("valid")):
                print(f"{folder}: run {r['run_id']} failed ({r.get('error')}); skipped", file=sys.stderr)
                continue
            key = (r["label"], r["map_name"], Path(r["scen"]).name, r["agents"])
            groups.setdefault(key, []).append(r)
    return groups


def first_ratios(groups):
    """(key, metric) -> first run / median of the later repeats."""
    out = {}
    for key, runs in groups.items():
        if len(runs) < 2:
            continue
        for m in METRICS:
            rest = [r[m] for r in runs[1:]]
            out[key, m] = runs[0][m] / statistics.median(rest)
    return out


def medians(groups):
    return {(key, m): statistics.median(r[m] for r in runs) for key, runs in groups.items() for m in METRICS}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dirs", nargs="+", help="one or two sweep output folders")
    ap.add_argument("--bar", type=float, default=1.3, help="largest acceptable ratio (default 1.3)")
    args = ap.parse_args()
    if len(args.dirs) > 2:
        ap.error("give one or two folders")
    all_groups = [read_groups(d) for d in args.dirs]
    worst = 1.0
    header = f"{'label':<10} {'map':<24} {'N':>4}  " + "  ".join(f"{m + ' 1st/med':>16}" for m in METRICS)
    for folder, groups in zip(args.dirs, all_groups):
        print(f"\n{folder}: first run / median of its repeats")
        print(header + "  " + "  ".join(f"{m + ' med':>12}" for m in METRICS))
        ratios, med = first_ratios(groups), medians(groups)
        for key in groups:
            if (key, METRICS[0]) not in ratios:
                continue
            label, map_name, _scen, agents = key
            cells = "  ".join(f"{ratios[key, m]:>16.2f}" for m in METRICS)
            meds = "  ".join(f"{med[key, m]:>12.3f}" for m in METRICS)
            print(f"{label:<10} {map_name:<24} {agents:>4}  {cells}  {meds}")
            worst = max([worst] + [max(ratios[key, m], 1 / ratios[key, m]) for m in METRICS])
    if len(all_groups) == 2:
        a, b = (medians(g) for g in all_groups)
        print(f"\nmedian({args.dirs[1]}) / median({args.dirs[0]})")
        print(f"{'label':<10} {'map':<24} {'N':>4}  " + "  ".join(f"{m + ' ratio':>16}" for m in METRICS))
        for key in all_groups[0]:
            if (key, METRICS[0]) not in b:
                continue
            label, map_name, _scen, agents = key
            rs = [b[key, m] / a[key, m] for m in METRICS]
            print(f"{label:<10} {map_name:<24} {agents:>4}  " + "  ".join(f"{r:>16.2f}" for r in rs))
            worst = max([worst] + [max(r, 1 / r) for r in rs])
    verdict = "within" if worst <= args.bar else "OUTSIDE"
    print(f"\nworst ratio {worst:.2f}: {verdict} the bar of {args.bar}")
    return 0 if worst <= args.bar else 1


if __name__ == "__main__":
    sys.exit(main())
