#!/usr/bin/env python3
"""Cold-start parity of sweep timings, from sweeps of configs/bench/cold-start*.yaml run with
--jobs 1 (bench/cold-start.sh runs them):

1. the first run of each instance against the median of its other repeats (tnbe_ms, total_ms),
   per mode and round, then the median over rounds; with the minor page faults of the first run
   and of the repeats (medians; stats.page_faults), which do not depend on the machine's load. Repeats are records that differ only in
   label and time limit (the config's copies);
2. isolation: process against in-process: median over every run of each mode;
3. with --solve DIR: `mapfbench solve` in a fresh process (DIR/solve.jsonl, one record per line)
   against the in-process median.

--unpreempted leaves out runs that other processes preempted (stats.preemptions > 0): on a busy
machine a run that loses one scheduler tick takes 4 ms longer, which is not a cold start.

    bench/cold_start.py --in-process R1/none R2/none --process R1/process R2/process [--bar 1.3]

Exits 1 when a ratio of 1. or 2. is outside [1/BAR, BAR]. Uses the standard library only."""

import argparse
import json
import statistics
import sys
from pathlib import Path

METRICS = ("tnbe_ms", "total_ms")


def group_key(r):
    # The copies of one run share everything but their label and time limit.
    return (r["planner"], r["map_name"], Path(r["scen"]).name, r["agents"], r["seed"],
            json.dumps(r["params"], sort_keys=True), r["threads"])


UNPREEMPTED = False  # --unpreempted: leave out runs that other processes preempted
DROPPED = [0, 0]  # runs left out by --unpreempted, runs read


def read_records(path):
    out = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.strip():
                r = json.loads(line)
                if not (r.get("success") and r.get("valid")):
                    print(f"{path}: run {r['run_id']} failed ({r.get('error')}); left out", file=sys.stderr)
                    continue
                DROPPED[1] += 1
                if UNPREEMPTED and r["stats"].get("preemptions", 0) > 0:
                    DROPPED[0] += 1
                    continue
                out.append(r)
    return out


def groups_of(folder):
    """Records of one sweep by instance and label, in execution order."""
    groups = {}
    for r in read_records(Path(folder) / "results.jsonl"):
        groups.setdefault(group_key(r), []).append(r)
    return groups


def first_ratios(folders):
    """key -> metric -> median over folders of first / median(later repeats)."""
    per = {}
    for folder in folders:
        for key, runs in groups_of(folder).items():
            if len(runs) < 2:
                continue
            for m in METRICS:
                per.setdefault(key, {}).setdefault(m, []).append(
                    runs[0][m] / statistics.median(r[m] for r in runs[1:]))
    return {k: {m: statistics.median(v) for m, v in ms.items()} for k, ms in per.items()}


def first_faults(folders):
    """key -> (median over folders of the first run's page faults, median of the repeats')."""
    first, rest = {}, {}
    for folder in folders:
        for key, runs in groups_of(folder).items():
            faults = [r["stats"].get("page_faults", 0) for r in runs]
            first.setdefault(key, []).append(faults[0])
            rest.setdefault(key, []).extend(faults[1:])
    return {k: (statistics.median(first[k]), statistics.median(rest[k] or [0])) for k in first}


def pooled_medians(folders):
    """key -> metric -> median over every run of every folder."""
    pool = {}
    for folder in folders:
        for key, runs in groups_of(folder).items():
            for m in METRICS:
                pool.setdefault(key, {}).setdefault(m, []).extend(r[m] for r in runs)
    return {k: {m: statistics.median(v) for m, v in ms.items()} for k, ms in pool.items()}


def row(key):
    planner, map_name, _scen, agents = key[:4]
    return f"{planner:<8} {map_name:<24} {agents:>4}"


def spread(x):
    return max(x, 1 / x)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--in-process", nargs="+", required=True, metavar="DIR", help="sweep folders, isolation: none")
    ap.add_argument("--process", nargs="*", default=[], metavar="DIR", help="sweep folders, isolation: process")
    ap.add_argument("--solve", metavar="DIR", help="folder with solve.jsonl (records of `mapfbench solve`)")
    ap.add_argument("--bar", type=float, default=1.3, help="largest acceptable ratio (default 1.3)")
    ap.add_argument("--unpreempted", action="store_true",
                    help="use only runs with stats.preemptions == 0 (a busy machine's scheduler ticks "
                         "are not cold starts)")
    args = ap.parse_args()
    global UNPREEMPTED
    UNPREEMPTED = args.unpreempted
    worst = 1.0
    head = f"{'planner':<8} {'map':<24} {'N':>4}"

    for name, folders in (("in-process", args.in_process), ("isolation: process", args.process)):
        if not folders:
            continue
        ratios, med, faults = first_ratios(folders), pooled_medians(folders), first_faults(folders)
        print(f"\n{name}: first run / median of its repeats (median of {len(folders)} sweeps)")
        print(f"{head}  {'tnbe 1st/med':>12}  {'total 1st/med':>13}  {'tnbe ms':>9}  {'total ms':>9}  {'faults 1st':>10}  {'rep':>5}")
        for key, r in ratios.items():
            print(f"{row(key)}  {r['tnbe_ms']:>12.2f}  {r['total_ms']:>13.2f}  "
                  f"{med[key]['tnbe_ms']:>9.3f}  {med[key]['total_ms']:>9.3f}  "
                  f"{faults[key][0]:>10.0f}  {faults[key][1]:>5.0f}")
            worst = max([worst] + [spread(v) for v in r.values()])

    if args.process:
        a, b = pooled_medians(args.in_process), pooled_medians(args.process)
        print("\nisolation: process / in-process (medians over every run)")
        print(f"{head}  {'tnbe ratio':>10}  {'total ratio':>11}")
        for key in a:
            if key not in b:
                continue
            rs = [b[key][m] / a[key][m] for m in METRICS]
            print(f"{row(key)}  {rs[0]:>10.2f}  {rs[1]:>11.2f}")
            worst = max([worst] + [spread(v) for v in rs])

    if args.solve:
        a = pooled_medians(args.in_process)
        solve = {}
        for r in read_records(Path(args.solve) / "solve.jsonl"):
            for m in METRICS:
                solve.setdefault(group_key(r), {}).setdefault(m, []).append(r[m])
        print("\n`mapfbench solve` in a fresh process / in-process sweep (medians; for information)")
        print(f"{head}  {'tnbe ratio':>10}  {'total ratio':>11}")
        for key, ms in solve.items():
            if key in a:
                rs = [statistics.median(ms[m]) / a[key][m] for m in METRICS]
                print(f"{row(key)}  {rs[0]:>10.2f}  {rs[1]:>11.2f}")

    if UNPREEMPTED:
        print(f"\n--unpreempted: left out {DROPPED[0]} of {DROPPED[1]} run records (read once per table)")
    ok = worst <= args.bar
    print(f"\nworst ratio {worst:.2f}: {'within' if ok else 'OUTSIDE'} the bar of {args.bar}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
