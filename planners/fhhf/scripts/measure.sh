#!/usr/bin/env bash
# Measures FHHF (and pibt, lacam, lacam_star when registered) with the CLI, one run at a time
# (never two timings at once), and prints one table per map: N x H -> success, TNBE, step
# p50/p99, SOC/LB, medians over scenarios. Raw records go to $OUT/results.jsonl.
#
#   planners/fhhf/scripts/measure.sh [BIN] [OUT]      (env: SCENS="1 2 3", THREADS=2,
#                                                       WAREHOUSE_N, RANDOM_N, HORIZONS,
#                                                       FHHF_SETS="resolver=prioritized ...",
#                                                       BASELINES=0 to skip pibt/lacam)
set -euo pipefail
BIN=${1:-build/mapfbench}
OUT=${2:-fhhf-measure}
DATA=${MAPF_BENCH_DIR:-$(cd "$(dirname "$0")/../../../.." && pwd)/shared/mapf-bench}
[ -d "$DATA" ] || { echo "measure.sh: no benchmark at $DATA; set MAPF_BENCH_DIR" >&2; exit 2; }
SCENS=${SCENS:-"1 2 3"}
THREADS=${THREADS:-2}
HORIZONS=${HORIZONS:-"5 10 15 20"}
WAREHOUSE_N=${WAREHOUSE_N:-"100 300 500 700 900 1000"}
RANDOM_N=${RANDOM_N:-"100 200 300 400 500"}
TIME_LIMIT=${TIME_LIMIT:-120}
FHHF_SETS=${FHHF_SETS:-}
BASELINES=${BASELINES:-1}
mkdir -p "$OUT"
RES="$OUT/results.jsonl"
: > "$RES"

registered() { "$BIN" list 2>/dev/null | grep -qw "$1"; }

run() {  # map scen N planner [sets...]
  local map=$1 scen=$2 n=$3 planner=$4
  shift 4
  local sets=() kv
  for kv in "$@"; do sets+=(--set "$kv"); done
  "$BIN" solve --map "$DATA/maps/$map.map" --scen "$DATA/scen/$map-random-$scen.scen" \
    --agents "$n" --planner "$planner" --threads "$THREADS" --time-limit "$TIME_LIMIT" \
    "${sets[@]}" 2>/dev/null | tail -1 >> "$RES" || true
}

echo "# $(date -u +%FT%TZ) host=$(hostname) git=$(git rev-parse --short HEAD 2>/dev/null) load=$(cut -d' ' -f1-3 /proc/loadavg)" | tee "$OUT/provenance.txt"
for map in warehouse-20-40-10-2-2 random-64-64-10; do
  ns=$WAREHOUSE_N
  [ "$map" = random-64-64-10 ] && ns=$RANDOM_N
  for n in $ns; do
    for s in $SCENS; do
      # shellcheck disable=SC2086  # FHHF_SETS is a list of key=value words
      for h in $HORIZONS; do run "$map" "$s" "$n" fhhf "horizon=$h" $FHHF_SETS; done
      [ "$BASELINES" = 1 ] || continue
      run "$map" "$s" "$n" pibt
      for p in lacam lacam_star; do if registered "$p"; then run "$map" "$s" "$n" "$p"; fi; done
    done
  done
done

python3 - "$RES" <<'PY'  # the standard library is enough here
import json, statistics as st, sys, collections
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
groups = collections.defaultdict(list)
for r in rows:
    h = r.get("horizon")
    groups[(r["map_name"], r["agents"], r["planner"], h)].append(r)
def med(xs):
    xs = [x for x in xs if x is not None]
    return st.median(xs) if xs else None
def fmt(x, p=1):
    return "-" if x is None else f"{x:.{p}f}"
for m in sorted({k[0] for k in groups}):
    print(f"\n## {m}\n")
    print("| N | planner | H | success | TNBE ms | step p50 ms | step p99 ms | SOC/LB | scen |")
    print("|---|---|---|---|---|---|---|---|---|")
    for k in sorted((k for k in groups if k[0] == m), key=lambda k: (k[1], k[2], k[3] or 0)):
        rs = groups[k]
        ok = [r for r in rs if r["success"]]
        ratio = [r["soc"] / r["soc_lb"] for r in ok if r["soc_lb"]]
        print(f"| {k[1]} | {k[2]} | {k[3] if k[3] is not None else '-'} | {len(ok)}/{len(rs)} | "
              f"{fmt(med([r['tnbe_ms'] for r in rs]))} | {fmt(med([r['step_ms_p50'] for r in rs]), 2)} | "
              f"{fmt(med([r['step_ms_p99'] for r in rs]), 2)} | {fmt(med(ratio), 3)} | "
              f"{','.join(r['scen'].rsplit('-', 1)[-1].split('.')[0] for r in rs)} |")
PY
