#!/usr/bin/env bash
# kill -9 a running sweep at random moments, resume each time, and check that the finished
# results.jsonl holds exactly one record per planned run (nothing lost, nothing duplicated), as
# many as --dry-run counts, and that every line is whole, valid JSON.
#   tests/scripts/sweep_kill_test.sh PATH/TO/mapfbench [KILLS [SECONDS [ISOLATION]]]
# ctest runs the short form (5 kills of a ~4 s sweep). The full check is
#   tests/scripts/sweep_kill_test.sh build/mapfbench 20 40           (a ~40 s sweep, 20 kills)
#   tests/scripts/sweep_kill_test.sh build/mapfbench 20 40 process   (the same, runs in children)
# Run from the source tree, as ctest does.
set -euo pipefail
bin="${1:?usage: $0 PATH/TO/mapfbench [KILLS [SECONDS [ISOLATION]]]}"
kills_wanted="${2:-5}"
seconds="${3:-4}"
isolation="${4:-none}"
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# About 12 ms per run here (most of it the fsync of each record): repeats scale the sweep.
repeats=$(( seconds * 10 ))
cat > "$tmp/kill.yaml" <<YAML
maps: [$src/data/maps/random-64-64-10-seed1.map]
scenarios: {files: '$src/data/scen/{map}-random-*.scen'}
agents: [60, 120]
repeats: $repeats
time_limit_s: 2
isolation: $isolation
planners:
  - planner: pibt
  - planner: pibt
    label: pibt-matched
    params: {max_steps: 50000}
    budget: {match: pibt}
YAML

planned="$("$bin" sweep "$tmp/kill.yaml" --out "$tmp/out" --dry-run | tail -1 | cut -d' ' -f1)"
[[ "$planned" -gt 0 ]] || { echo "FAIL: dry run planned no runs" >&2; exit 1; }

# A kill at a random moment in the first 1/KILLS of what is left, at least 50 ms in, so every
# kill interrupts a sweep that is running (and has written something, most of the time).
max_ms=$(( seconds * 1000 / kills_wanted ))
(( max_ms < 100 )) && max_ms=100
kills=0
takeovers=0
for ((k = 0; k < kills_wanted; ++k)); do
  "$bin" sweep "$tmp/kill.yaml" --out "$tmp/out" --resume --quiet 2>>"$tmp/err" &
  pid=$!
  ms=$(( 50 + RANDOM % max_ms ))
  sleep "$(printf '%d.%03d' $((ms / 1000)) $((ms % 1000)))"
  if kill -9 "$pid" 2>/dev/null; then kills=$((kills + 1)); fi
  wait "$pid" 2>/dev/null || true
done
"$bin" sweep "$tmp/kill.yaml" --out "$tmp/out" --resume --quiet 2>>"$tmp/err"
takeovers="$(grep -c 'was left by a sweep that is no longer running' "$tmp/err" || true)"
repairs="$(grep -c 'cut a torn last line' "$tmp/err" || true)"
if grep -q 'another sweep is writing this folder' "$tmp/err"; then
  echo "FAIL: a resume found the folder locked by a killed sweep:" >&2
  cat "$tmp/err" >&2
  exit 1
fi

"${MAPFBENCH_PYTHON:-python3}" - "$tmp/out" "$planned" "$kills" "$takeovers" "$repairs" <<'PY'
import json, sys
out, planned, kills, takeovers, repairs = sys.argv[1], *map(int, sys.argv[2:])
with open(out + "/results.jsonl", "rb") as f:
    data = f.read()
assert data.endswith(b"\n"), "last line is not whole"
ids = []
for n, line in enumerate(data.decode().splitlines(), 1):
    try:
        record = json.loads(line)
    except ValueError:
        raise SystemExit("FAIL: line %d is not valid JSON: %r" % (n, line[:80]))
    ids.append(record["run_id"])
plan = [json.loads(line)["run_id"] for line in open(out + "/plan.jsonl")]
dup = len(ids) - len(set(ids))
missing = set(plan) - set(ids)
extra = set(ids) - set(plan)
assert dup == 0, "%d duplicated records" % dup
assert not missing, "%d runs missing" % len(missing)
assert not extra, "%d records not in the plan" % len(extra)
assert len(ids) == planned, (len(ids), planned)
print("sweep_kill_test: OK: %d runs (as --dry-run counts), one valid JSON record each, after %d "
      "kill -9 (%d lock take-overs, %d torn lines repaired)" % (planned, kills, takeovers, repairs))
PY
