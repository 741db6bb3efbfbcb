#!/usr/bin/env python3
"""FHHF against LaCAM on every map and at every density: the scale benchmark (docs/fhhf.md).

Runs one solve at a time (never two timings at once) and alternates the planners on every
instance (the first planner of one instance runs last on the next), so both see the same load.
Each record is the CLI's JSON result plus `load1` (the 1-minute load average read just before the
run) and is appended to OUT/results.jsonl; the tables (markdown) go to stdout and OUT/tables.md.

  bench/scale/measure.py maps    --out OUT [--lacam2 BIN]     # 30 maps, N = 10 % of free cells
  bench/scale/measure.py density --out OUT                    # warehouse, 10k scenarios
  bench/scale/measure.py paper   --out OUT                    # warehouse N = 900, H = 10
  bench/scale/measure.py tables  --out OUT                    # tables of an earlier run

--lacam2 BIN also runs an upstream LaCAM2 binary (Kei18/lacam2's `main`, built by you outside
the repository) on the same instances, in the same rotation, and reads its result file
(`solved=`, `comp_time=`: its clock, like ours, starts after the instance is loaded).
The data come from $MAPF_BENCH_DIR (default: ../shared/mapf-bench beside the repository).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

DENSITY_MAP = "warehouse-20-40-10-2-2"
PAPER_MAP = "warehouse-20-40-10-2-2"


def parse_list(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out.extend(range(int(a), int(b) + 1))
        elif part:
            out.append(int(part))
    return out


def free_cells(path):
    with open(path) as f:
        lines = f.read().splitlines()
    body = lines[4:]  # type, height, width, "map"
    return sum(row.count(".") + row.count("G") + row.count("S") for row in body)


def ten_percent(path):
    return min(1000, free_cells(path) // 10)


def load1():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def run_ours(args, planner, mp, scen, n, sets):
    cmd = [args.binary, "solve", "--map", mp, "--scen", scen, "--agents", str(n),
           "--planner", planner, "--threads", str(args.threads),
           "--time-limit", str(args.time_limit), "--seed", str(args.seed)]
    for kv in sets:
        cmd += ["--set", kv]
    if args.no_warmup:
        cmd += ["--no-warmup"]
    if args.step_time_limit and planner.startswith("fhhf"):
        cmd += ["--step-time-limit", str(args.step_time_limit)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    lines = [ln for ln in p.stdout.splitlines() if ln.startswith("{")]
    if not lines:
        return {"planner": planner, "success": False, "status": "error", "tnbe_ms": None,
                "error": p.stderr.strip()[-300:]}
    return json.loads(lines[-1])


def run_lacam2(args, mp, scen, n):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "result.txt")
        limit = max(1, int(round(args.time_limit)))
        cmd = [args.lacam2, "-m", mp, "-i", scen, "-N", str(n), "-s", str(args.seed),
               "-t", str(limit), "-o", out]
        subprocess.run(cmd, capture_output=True, text=True)
        fields = {}
        if os.path.exists(out):
            with open(out) as f:
                for ln in f:
                    if "=" in ln and not ln.startswith(("starts", "goals", "solution")):
                        k, v = ln.rstrip("\n").split("=", 1)
                        fields[k] = v
    solved = fields.get("solved") == "1"
    ms = float(fields["comp_time"]) if "comp_time" in fields else None
    return {"planner": "lacam2-upstream", "success": solved, "status":
            "solved" if solved else "timeout", "tnbe_ms": ms if solved else None,
            "total_ms": ms, "soc": int(fields["soc"]) if solved else None,
            "soc_lb": int(fields["soc_lb"]) if "soc_lb" in fields else None}


def planners_of(args):
    out = []
    for spec in args.planners.split(";"):
        spec = spec.strip()
        if not spec:
            continue
        label, _, rest = spec.partition(":")
        name, *sets = rest.split() if rest else [label]
        out.append((label, name, sets))
    return out


def instances(args):
    bench = args.bench
    if args.mode == "maps":
        maps = args.maps.split(",") if args.maps else sorted(
            f[:-4] for f in os.listdir(os.path.join(bench, "maps")) if f.endswith(".map"))
        for m in maps:
            mp = os.path.join(bench, "maps", m + ".map")
            n = ten_percent(mp)
            for s in parse_list(args.scens):
                yield m, mp, os.path.join(bench, "scen", f"{m}-random-{s}.scen"), s, n
    elif args.mode == "density":
        mp = os.path.join(bench, "maps", DENSITY_MAP + ".map")
        for n in parse_list(args.agents or "2000,4000,7000,10000"):
            for s in parse_list(args.scens):
                scen = os.path.join(bench, "scen-10k", f"{DENSITY_MAP}-10000agents-{s}.scen")
                yield DENSITY_MAP, mp, scen, s, n
    elif args.mode == "paper":
        mp = os.path.join(bench, "maps", PAPER_MAP + ".map")
        for n in parse_list(args.agents or "900"):
            for s in parse_list(args.scens):
                yield PAPER_MAP, mp, os.path.join(bench, "scen", f"{PAPER_MAP}-random-{s}.scen"), s, n


def measure(args):
    os.makedirs(args.out, exist_ok=True)
    res = os.path.join(args.out, "results.jsonl")
    plans = planners_of(args)
    if args.lacam2:
        plans.append(("lacam2-upstream", None, []))
    k = 0
    with open(res, "a") as out:
        for m, mp, scen, s, n in instances(args):
            for rep in range(args.repeats):
                rot = k % len(plans)
                k += 1
                for label, name, sets in plans[rot:] + plans[:rot]:
                    before = load1()
                    if name is None:
                        r = run_lacam2(args, mp, scen, n)
                    else:
                        r = run_ours(args, name, mp, scen, n, sets)
                    r.update({"label": label, "map_name": m, "scen_index": s, "agents": n,
                              "repeat": rep, "load1": before})
                    out.write(json.dumps(r) + "\n")
                    out.flush()
                    print(f"{m} N={n} s={s} {label}: {r.get('status')} tnbe={r.get('tnbe_ms')} "
                          f"load={before}", file=sys.stderr)


def med(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def fmt(x, nd=1):
    if x is None:
        return "–"
    if isinstance(x, float):
        return f"{x:.{nd}f}"
    return str(x)


def p99(rec):
    return rec.get("step_ms_p99")


def tables(args):
    recs = []
    with open(os.path.join(args.out, "results.jsonl")) as f:
        recs = [json.loads(ln) for ln in f if ln.strip()]
    labels = []
    for r in recs:
        if r["label"] not in labels:
            labels.append(r["label"])
    online = [lb for lb in labels if lb.startswith("fhhf")]
    offline = [lb for lb in labels if lb not in online]
    ref = "lacam" if "lacam" in labels else (offline[0] if offline else None)
    by = {}
    for r in recs:
        by.setdefault((r["map_name"], r["agents"]), {}).setdefault(r["label"], []).append(r)
    lines = []
    loads = [r["load1"] for r in recs if r.get("load1") is not None]
    if loads:
        lines.append(f"load average (1 min) before each run: median {statistics.median(loads):.1f}, "
                     f"range {min(loads):.1f}–{max(loads):.1f}; {len(recs)} runs\n")
    head = ["map", "N"]
    for lb in labels:
        head += [f"{lb} ok", f"{lb} TNBE ms"]
    # Under a step time limit, how far and how often the steps went past it.
    limited = any(r.get("step_time_limit_ms") for r in recs)
    for lb in online:
        head += [f"{lb} step p99 ms", f"{lb} SOC/LB"]
        if limited:
            head += [f"{lb} step max ms", f"{lb} overruns / steps"]
        if ref:
            head += [f"{lb}/{ref} TNBE (median of ratios)", "max ratio"]
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|" + "---|" * len(head))
    for (m, n), d in by.items():
        row = [m, str(n)]
        for lb in labels:
            rs = d.get(lb, [])
            ok = sum(1 for r in rs if r.get("success"))
            row += [f"{ok}/{len(rs)}", fmt(med(r.get("tnbe_ms") for r in rs if r.get("success")))]
        for lb in online:
            rs = d.get(lb, [])
            row += [fmt(med(p99(r) for r in rs if r.get("success")), 2)]
            socs = [r["soc"] / r["soc_lb"] for r in rs if r.get("success") and r.get("soc_lb")]
            row += [fmt(med(socs), 3)]
            if limited:
                ok_rs = [r for r in rs if r.get("success")]
                row += [fmt(med(r.get("step_ms_max") for r in ok_rs), 1),
                        " ".join(f"{r.get('step_overruns')}/{r.get('steps')}" for r in ok_rs)]
            if ref:
                # Pair by scenario and repeat; an unsolved reference counts as its time limit.
                ratios = []
                for r in rs:
                    for q in d.get(ref, []):
                        if (q["scen_index"], q["repeat"]) == (r["scen_index"], r["repeat"]):
                            if r.get("tnbe_ms") is not None and q.get("tnbe_ms"):
                                ratios.append(r["tnbe_ms"] / q["tnbe_ms"])
                row += [fmt(med(ratios), 3), fmt(max(ratios) if ratios else None, 3)]
        lines.append("| " + " | ".join(row) + " |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "tables.md"), "w") as f:
        f.write(text)
    print(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("mode", choices=["maps", "density", "paper", "tables"])
    ap.add_argument("--out", required=True)
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "mapfbench"))
    ap.add_argument("--bench", default=os.environ.get(
        "MAPF_BENCH_DIR", os.path.join(ROOT, "..", "shared", "mapf-bench")))
    ap.add_argument("--lacam2", default="", help="upstream LaCAM2 binary to run beside ours")
    ap.add_argument("--planners", default="",
                    help="'label:planner key=v ...; ...' (default per mode: fhhf and lacam)")
    ap.add_argument("--maps", default="", help="comma list (maps mode; default all 30)")
    ap.add_argument("--agents", default="", help="comma list (density, paper)")
    ap.add_argument("--scens", default="", help="scenario numbers, e.g. 1-5")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=0)
    ap.add_argument("--step-time-limit", type=float, default=0, help="ms, fhhf runs only")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--no-warmup", action="store_true",
                    help="cold starts (no untimed warm-up solve): halves the time of a sweep "
                         "that asks only whether a planner solves")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    if args.mode == "tables":
        tables(args)
        return
    defaults = {"maps": ("1-5", 120.0, "fhhf:fhhf; lacam:lacam"),
                "density": ("1", 300.0, "fhhf:fhhf; lacam:lacam"),
                "paper": ("1-5", 120.0, "fhhf:fhhf horizon=10; lacam:lacam")}
    scens, limit, plans = defaults[args.mode]
    args.scens = args.scens or scens
    args.time_limit = args.time_limit or limit
    args.planners = args.planners or plans
    measure(args)
    tables(args)


if __name__ == "__main__":
    main()
