"""Regenerate the synthetic sample results used by the analysis tests (fixed seed, so the output
is byte-identical on every run). Run it only on purpose: tests assert numbers derived from it.

    python3 tests/data/analysis/make_sample.py

Writes sample_results.jsonl and sample_results_torn.jsonl (the same plus a torn last line, as a
sweep killed mid-write leaves it) next to this script.
"""

import hashlib
import json
import math
import os
import random

SEED = 20240501
HERE = os.path.dirname(os.path.abspath(__file__))

# (map name, mean start-goal distance, map speed factor): the warehouse is larger, so distances
# and per-agent work are larger.
MAPS = [("random-32-32-10", 22.0, 1.0), ("warehouse-10-20-10-2-1", 78.0, 1.6)]
AGENTS = [50, 100, 150]
HORIZONS = [5, 10]
SEEDS = [0, 1, 2]
# The one failed run the tests look for: FHHF hits its step limit on this instance.
FAILED = ("random-32-32-10", 150, 5, 2)

COMMON = {"git_rev": "3f9c2ab", "host": "bench-01", "build_type": "Release"}


def run_id(entry):
    blob = json.dumps(entry, sort_keys=True, separators=(",", ":")).encode()
    return hashlib.sha1(blob).hexdigest()[:16]


def noisy(rng, value, sigma=0.08):
    return value * math.exp(rng.gauss(0.0, sigma))


def base_record(planner, params, components, map_name, agents, seed, threads, time_limit_s,
                matched_run_id=None):
    scen_no = seed + 1
    rec = {
        "run_id": None,
        "planner": planner,
        "label": planner,
        "components": components,
        "params": params,
        "map": "data/maps/%s.map" % map_name,
        "map_name": map_name,
        "scen": "data/scen/%s-random-%d.scen" % (map_name, scen_no),
        "agents": agents,
        "seed": seed,
        "horizon": params.get("horizon"),
        "threads": threads,
        "time_limit_s": time_limit_s,
        "matched_run_id": matched_run_id,
    }
    # A matched baseline exists once per matched run, so the match is part of its identity.
    rec["run_id"] = run_id({k: rec[k] for k in ("planner", "label", "params", "map", "scen",
                                                "agents", "seed", "threads", "matched_run_id")})
    return rec


def instance_bounds(rng, dist, agents):
    soc_lb = int(round(agents * noisy(rng, dist, 0.04)))
    makespan_lb = int(round(noisy(rng, 2.3 * dist, 0.05)))
    return soc_lb, makespan_lb


def solved(rec, soc, soc_lb, makespan, makespan_lb):
    rec.update(success=True, valid=True, status="solved", error=None, soc=soc, soc_lb=soc_lb,
               makespan=makespan, makespan_lb=makespan_lb)


def fhhf(rng, map_name, dist, speed, agents, horizon, seed, soc_lb, makespan_lb):
    params = {"horizon": horizon, "individual": "balanced_greedy", "detector": "spatial_hash",
              "grouper": "reachability", "resolver": "pibt", "congestion": "enlarge",
              "congestion.max_rounds": 3, "step_limit": 1024}
    components = {k: params[k] for k in ("individual", "detector", "grouper", "resolver",
                                         "congestion")}
    rec = base_record("fhhf", params, components, map_name, agents, seed, 2, 60.0)
    density = agents / 100.0
    p50 = noisy(rng, 0.0025 * agents * horizon * speed)
    rec["tnbe_ms"] = round(noisy(rng, 1.5 * speed + 0.004 * agents * horizon * speed), 3)
    rec["step_ms_p50"] = round(p50, 4)
    rec["step_ms_p99"] = round(p50 * noisy(rng, 2.2, 0.1), 4)
    rec["step_ms_max"] = round(p50 * noisy(rng, 3.5, 0.15), 4)
    if (map_name, agents, horizon, seed) == FAILED:
        steps = 1024
        rec.update(success=False, valid=False, status="failed",
                   error="step limit 1024 reached: 3 of %d agents not at their goal" % agents,
                   soc=None, soc_lb=soc_lb, makespan=None, makespan_lb=makespan_lb)
    else:
        quality = 1.0 + (0.08 if "random" in map_name else 0.04) * density * (1 - 0.03 * horizon)
        soc = int(round(soc_lb * noisy(rng, quality, 0.01)))
        makespan = int(round(makespan_lb * noisy(rng, 1.08 + 0.02 * density, 0.02)))
        steps = makespan
        solved(rec, max(soc, soc_lb), soc_lb, max(makespan, makespan_lb), makespan_lb)
    rec["steps"] = steps
    rec["total_ms"] = round(rec["tnbe_ms"] + steps * p50 * 1.15, 3)
    rec["stats"] = {"groups_mean": round(noisy(rng, 0.6 * density * horizon), 3),
                    "largest_group": int(round(noisy(rng, 3 + 2 * density * horizon))),
                    "congestion_events": int(rng.random() * 4 * density)}
    rec.update(COMMON)
    return rec


def lacam_star(rng, map_name, dist, speed, agents, seed, soc_lb, makespan_lb, matched):
    params = {"pibt_swap": True, "refine": True, "budget.match": "fhhf"}
    rec = base_record("lacam_star", params, {}, map_name, agents, seed, 1,
                      round(matched["total_ms"] / 1000.0, 6), matched["run_id"])
    density = agents / 100.0
    tnbe = noisy(rng, 0.02 * agents ** 1.4 * speed)
    # A larger matched budget lets the anytime search refine a little further.
    gain = 0.01 * math.log1p(matched["total_ms"] / 100.0)
    quality = 1.0 + (0.13 if "random" in map_name else 0.07) * density - gain
    soc = max(soc_lb, int(round(soc_lb * noisy(rng, quality, 0.012))))
    makespan = max(makespan_lb, int(round(makespan_lb * noisy(rng, 1.15 + 0.04 * density, 0.03))))
    solved(rec, soc, soc_lb, makespan, makespan_lb)
    rec.update(tnbe_ms=round(tnbe, 3), total_ms=round(matched["total_ms"], 3), steps=makespan,
               step_ms_p50=None, step_ms_p99=None, step_ms_max=None)
    improvements, t, s = [], tnbe, int(round(soc_lb * (quality + 0.05)))
    while t < rec["total_ms"] and s > soc:
        improvements.append([round(t, 3), s])
        t *= 1.8
        s = max(soc, s - int(soc_lb * 0.01) - 1)
    improvements.append([round(min(t, rec["total_ms"]), 3), soc])
    rec["stats"] = {"nodes": int(noisy(rng, 400 * agents)), "improvements": improvements}
    rec.update(COMMON)
    return rec


def pibt(rng, map_name, dist, speed, agents, seed, soc_lb, makespan_lb):
    rec = base_record("pibt", {"swap": True}, {}, map_name, agents, seed, 1, 60.0)
    density = agents / 100.0
    t = round(noisy(rng, 0.006 * agents ** 1.2 * speed), 3)
    soc = max(soc_lb, int(round(soc_lb * noisy(rng, 1.0 + 0.2 * density, 0.02))))
    makespan = max(makespan_lb, int(round(makespan_lb * noisy(rng, 1.25 + 0.05 * density, 0.03))))
    solved(rec, soc, soc_lb, makespan, makespan_lb)
    rec.update(tnbe_ms=t, total_ms=t, steps=makespan, step_ms_p50=None, step_ms_p99=None,
               step_ms_max=None, stats={})
    rec.update(COMMON)
    return rec


def generate():
    rng = random.Random(SEED)
    records = []
    for map_name, dist, speed in MAPS:
        for agents in AGENTS:
            for seed in SEEDS:
                soc_lb, makespan_lb = instance_bounds(rng, dist, agents)
                for horizon in HORIZONS:
                    online = fhhf(rng, map_name, dist, speed, agents, horizon, seed, soc_lb,
                                  makespan_lb)
                    # The sweep runs the matched run first, then the baseline with its budget.
                    records.append(online)
                    records.append(lacam_star(rng, map_name, dist, speed, agents, seed, soc_lb,
                                              makespan_lb, online))
                records.append(pibt(rng, map_name, dist, speed, agents, seed, soc_lb,
                                    makespan_lb))
    return records


def main():
    lines = [json.dumps(r, sort_keys=False) for r in generate()]
    with open(os.path.join(HERE, "sample_results.jsonl"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    # A kill -9 mid-write leaves part of the next record and no newline.
    torn = lines[0].replace(json.loads(lines[0])["run_id"], "ffffffffffffffff")
    with open(os.path.join(HERE, "sample_results_torn.jsonl"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n" + torn[: len(torn) * 3 // 5])
    print("wrote %d records" % len(lines))


if __name__ == "__main__":
    main()
