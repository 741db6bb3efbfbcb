#!/usr/bin/env bash
# Every measurement of docs/baselines.md, one run at a time: the lacam table (first solution,
# 30 s limit), the lacam_star table (10 s), and the 30 s success bar over all 25 scenarios at
# every N up to 1000 (warehouse) / 500 (random). The success runs of lacam_star use
# anytime=false: the search up to the first solution is the same as with anytime on (the
# anytime-only parts start after it), so they measure the same time to first solution without
# spending the rest of the 30 s refining. Records go to $OUT_DIR/*.jsonl.
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT_DIR=${OUT_DIR:-/tmp/lacam_measure}
mkdir -p "$OUT_DIR"
M=baselines/scripts/measure.py
echo "load before: $(uptime)"
python3 $M --planner lacam --time-limit 30 --out "$OUT_DIR/lacam.jsonl" 2>/dev/null
python3 $M --planner lacam_star --time-limit 10 --out "$OUT_DIR/lacam_star.jsonl" 2>/dev/null
for planner in lacam lacam_star; do
  python3 $M --planner $planner --set anytime=false --scens 1-25 --time-limit 30 \
    --maps warehouse-20-40-10-2-2 --agents 100,300,500,700,900,1000 \
    --out "$OUT_DIR/success_$planner.jsonl" 2>/dev/null
  python3 $M --planner $planner --set anytime=false --scens 1-25 --time-limit 30 \
    --maps random-64-64-10 --agents 100,200,300,400,500 \
    --out "$OUT_DIR/success_$planner.jsonl" 2>/dev/null
done
echo "load after: $(uptime)"
