#!/usr/bin/env bash
# kill -9 a running sweep several times at arbitrary moments, resume each time, and check that
# the finished results.jsonl holds exactly one record per planned run (nothing lost, nothing
# duplicated) and that every line is whole.
#   tests/scripts/sweep_kill_test.sh PATH/TO/mapfbench   (run from the source tree, as ctest does)
set -euo pipefail
bin="${1:?usage: $0 PATH/TO/mapfbench}"
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

cat > "$tmp/kill.yaml" <<YAML
maps: [$src/data/maps/random-64-64-10-seed1.map]
scenarios: {files: '$src/data/scen/{map}-random-*.scen'}
agents: [60, 120]
repeats: 15
time_limit_s: 2
planners:
  - planner: pibt
  - planner: pibt
    label: pibt-matched
    params: {max_steps: 50000}
    budget: {match: pibt}
YAML

planned="$("$bin" sweep "$tmp/kill.yaml" --out "$tmp/out" --dry-run | tail -1 | cut -d' ' -f1)"
[[ "$planned" -gt 0 ]] || { echo "FAIL: dry run planned no runs" >&2; exit 1; }

kills=0
for delay in 0.3 0.7 0.5; do
  "$bin" sweep "$tmp/kill.yaml" --out "$tmp/out" --resume --quiet &
  pid=$!
  sleep "$delay"
  if kill -9 "$pid" 2>/dev/null; then kills=$((kills + 1)); fi
  wait "$pid" 2>/dev/null || true
done
"$bin" sweep "$tmp/kill.yaml" --out "$tmp/out" --resume --quiet

"${MAPFBENCH_PYTHON:-python3}" - "$tmp/out" "$planned" "$kills" <<'PY'
import json, sys
out, planned, kills = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
with open(out + "/results.jsonl", "rb") as f:
    data = f.read()
assert data.endswith(b"\n"), "last line is not whole"
ids = [json.loads(line)["run_id"] for line in data.decode().splitlines()]
plan = [json.loads(line)["run_id"] for line in open(out + "/plan.jsonl")]
dup = len(ids) - len(set(ids))
missing = set(plan) - set(ids)
extra = set(ids) - set(plan)
assert dup == 0, "%d duplicated records" % dup
assert not missing, "%d runs missing" % len(missing)
assert not extra, "%d records not in the plan" % len(extra)
assert len(ids) == planned, (len(ids), planned)
print("sweep_kill_test: OK: %d runs, one record each, after %d kill -9" % (planned, kills))
PY
