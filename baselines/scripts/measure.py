#!/usr/bin/env python3
"""Reproduces docs/baselines.md's comparison table for `lacam` / `lacam_star` with the CLI.

Runs one solve at a time (never two timings at once), appends every JSON record to a JSONL
file, and prints per (map, N) medians: time to first solution (tnbe_ms), SOC/LB at the first
solution (from stats.improvements[0]), SOC/LB at the end of the budget, and the success rate.

  python3 baselines/scripts/measure.py --planner lacam --time-limit 30
  python3 baselines/scripts/measure.py --planner lacam_star --time-limit 10
  python3 baselines/scripts/measure.py --planner lacam --maps warehouse-20-40-10-2-2 \
      --agents 1000 --scens 1-25 --time-limit 30        # the success bar
Re-run on a quiet machine: the numbers are wall-clock medians.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

DEFAULT_AGENTS = {
    "warehouse-20-40-10-2-2": [100, 300, 500, 700, 900],
    "random-64-64-10": [100, 200, 300, 400, 500],
}


def parse_range(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out.extend(range(int(a), int(b) + 1))
        else:
            out.append(int(part))
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--binary", default=os.path.join(root, "build", "mapfbench"))
    ap.add_argument("--bench", default=os.environ.get("MAPF_BENCH_DIR",
                                                      os.path.join(root, "..", "shared", "mapf-bench")))
    ap.add_argument("--planner", default="lacam")
    ap.add_argument("--maps", default=",".join(DEFAULT_AGENTS))
    ap.add_argument("--agents", default="", help="comma list; default: docs/baselines.md's N per map")
    ap.add_argument("--scens", default="1-5", help="scenario numbers, e.g. 1-5 or 1,3,7")
    ap.add_argument("--time-limit", type=float, default=30.0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--set", action="append", default=[], help="planner parameter key=value")
    ap.add_argument("--out", default="", help="JSONL file to append the records to")
    args = ap.parse_args()

    rows = []
    out = open(args.out, "a") if args.out else None
    for m in args.maps.split(","):
        ns = [int(x) for x in args.agents.split(",")] if args.agents else DEFAULT_AGENTS[m]
        for n in ns:
            recs = []
            for s in parse_range(args.scens):
                cmd = [args.binary, "solve", "--map", f"{args.bench}/maps/{m}.map",
                       "--scen", f"{args.bench}/scen/{m}-random-{s}.scen", "--agents", str(n),
                       "--planner", args.planner, "--time-limit", str(args.time_limit),
                       "--threads", str(args.threads), "--seed", str(args.seed)]
                for kv in args.set:
                    cmd += ["--set", kv]
                p = subprocess.run(cmd, capture_output=True, text=True)
                lines = [l for l in p.stdout.splitlines() if l.startswith("{")]
                if not lines:
                    print(f"# {m} N={n} scen {s}: no record ({p.stderr.strip()})", file=sys.stderr)
                    continue
                r = json.loads(lines[-1])
                recs.append(r)
                if out:
                    out.write(json.dumps(r) + "\n")
                    out.flush()
                imp = r["stats"].get("improvements") or []
                first = imp[0][1] / r["soc_lb"] if imp and r["soc_lb"] else None
                end = r["soc"] / r["soc_lb"] if r["success"] else None
                print(f"# {m} N={n} scen {s}: {r['status']} tnbe={r['tnbe_ms']} "
                      f"first={first} end={end}", file=sys.stderr)
            ok = [r for r in recs if r["success"]]
            med = lambda xs: statistics.median(xs) if xs else float("nan")
            rows.append((m, n, len(recs), len(ok),
                         med([r["tnbe_ms"] for r in ok]),
                         med([r["stats"]["improvements"][0][1] / r["soc_lb"] for r in ok
                              if r["stats"].get("improvements")]),
                         med([r["soc"] / r["soc_lb"] for r in ok])))
    print(f"| map | N | first solution ms | SOC/LB first | SOC/LB at end ({args.time_limit:g} s) "
          f"| success |")
    print("|---|---|---|---|---|---|")
    for m, n, total, ok, t, first, end in rows:
        print(f"| {m} | {n} | {t:.0f} | {first:.4f} | {end:.4f} | {ok}/{total} |")


if __name__ == "__main__":
    main()
