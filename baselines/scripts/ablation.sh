#!/usr/bin/env bash
# Each Engineering LaCAM* option measured on/off (docs/baselines.md, "Options measured"):
# vanilla `lacam` with one option switched on (first solution), and `lacam_star` at 10 s with one
# option switched off. One run at a time; medians over scenarios 1-3 (override with SCENS=1-5).
set -euo pipefail
cd "$(dirname "$0")/../.."
SCENS=${SCENS:-1-3}
OUT=${OUT:-/tmp/lacam_ablation.jsonl}
M=(--maps warehouse-20-40-10-2-2,random-64-64-10 --agents 500 --scens "$SCENS")
run() {  # label, measure.py args...
  local label=$1
  shift
  echo "## $label"
  python3 baselines/scripts/measure.py "$@" --out "$OUT" 2>/dev/null
}
# N = 500 on both maps: the densest random-64-64-10 row of the comparison table.
run "lacam (vanilla)" --planner lacam "${M[@]}" --time-limit 30
run "lacam + swap" --planner lacam --set swap=true "${M[@]}" --time-limit 30
run "lacam + scatter" --planner lacam --set scatter=true "${M[@]}" --time-limit 30
run "lacam + pibt_runs=10" --planner lacam --set pibt_runs=10 "${M[@]}" --time-limit 30
run "lacam_star (all on)" --planner lacam_star "${M[@]}" --time-limit 10
run "lacam_star - swap" --planner lacam_star --set swap=false "${M[@]}" --time-limit 10
run "lacam_star - scatter" --planner lacam_star --set scatter=false "${M[@]}" --time-limit 10
run "lacam_star - pibt_runs (1)" --planner lacam_star --set pibt_runs=1 "${M[@]}" --time-limit 10
run "lacam_star - random insertion (0)" --planner lacam_star \
  --set random_insert_prob=0 "${M[@]}" --time-limit 10
run "lacam_star - refine" --planner lacam_star --set refine=false "${M[@]}" --time-limit 10
