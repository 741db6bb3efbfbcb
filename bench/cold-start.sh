#!/usr/bin/env bash
# Cold-start parity, measured: configs/bench/cold-start.yaml (FHHF, LaCAM, PIBT, five copies of
# each run) in process and with isolation: process, ROUNDS times each in alternating order, one
# run at a time; `mapfbench solve` on each instance in fresh processes; then
# bench/cold_start.py prints first-run / repeat and process / in-process ratios (exit 1 when one
# is outside 1.3). WARMUP=false measures the harness without its warm-up (the cold starts);
# THREADS=1 runs FHHF and LaCAM single-threaded too (on a machine with few cores and other
# load, a 2-thread run's time depends on when its second thread gets a core).
#   bash bench/cold-start.sh [OUT]        (default /tmp/mapfbench-cold-start; ROUNDS=3)
# Run it from a Release build on a quiet machine: these are wall-clock times of ms-long runs,
# and a run that loses one scheduler tick to another process takes 4 ms longer (the records
# count such preemptions). On a shared machine, give the measurement its own scheduling group
# with priority (as root):
#   setsid bash -c 'echo -15 >/proc/self/autogroup; exec nice -n -15 bash bench/cold-start.sh'
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bin="${MAPFBENCH_BIN:-$root/build/mapfbench}"
out="${1:-/tmp/mapfbench-cold-start}"
rounds="${ROUNDS:-3}"
warmup="${WARMUP:-true}"
threads="${THREADS:-}"
py="${MAPFBENCH_PYTHON:-python3}"
[[ -x "$bin" ]] || { echo "cold-start.sh: no $bin (build first, or set MAPFBENCH_BIN)" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out"

# The shipped configs, with the warm-up switched as asked (a layer on top of each).
for mode in none process; do
  src="$root/configs/bench/cold-start.yaml"
  [[ $mode == process ]] && src="$root/configs/bench/cold-start-process.yaml"
  printf 'include: %s\nwarmup: %s\n' "$src" "$warmup" >"$out/$mode.yaml"
  if [[ -n "$threads" ]]; then printf 'threads: %s\n' "$threads" >>"$out/$mode.yaml"; fi
done

in_process=() process=()
for ((r = 1; r <= rounds; ++r)); do
  order=(none process)
  ((r % 2 == 0)) && order=(process none)
  for mode in "${order[@]}"; do
    echo "cold-start.sh: round $r/$rounds, isolation $mode" >&2
    "$bin" sweep "$out/$mode.yaml" --out "$out/round-$r/$mode" --quiet
  done
  in_process+=("$out/round-$r/none")
  process+=("$out/round-$r/process")
done

# `solve` in a fresh process, three times per instance and planner, as a user would.
nowarm=()
[[ "$warmup" == false ]] && nowarm=(--no-warmup)
"$py" - "$out/round-1/none/results.jsonl" >"$out/solve-commands" <<'EOF'
import json, shlex, sys
seen = set()
for line in open(sys.argv[1]):
    r = json.loads(line)
    key = (r["planner"], r["map"], r["scen"], r["agents"])
    if r["seed"] != 0 or key in seen:
        continue
    seen.add(key)
    sets = " ".join(f"--set {shlex.quote(k + '=' + json.dumps(v) if not isinstance(v, str) else k + '=' + v)}"
                    for k, v in r["params"].items())
    print(f"--map {shlex.quote(r['map'])} --scen {shlex.quote(r['scen'])} --agents {r['agents']} "
          f"--planner {r['planner']} --threads {r['threads']} "
          f"--time-limit {r['time_limit_s']} {sets}")
EOF
mkdir -p "$out/solve"
: >"$out/solve/solve.jsonl"
echo "cold-start.sh: mapfbench solve, 3 fresh processes per instance" >&2
while read -r line; do
  for _ in 1 2 3; do
    eval "\"$bin\" solve $line ${nowarm[*]:-}" | tail -n 1 >>"$out/solve/solve.jsonl"
  done
done <"$out/solve-commands"

"$py" "$root/bench/cold_start.py" --in-process "${in_process[@]}" --process "${process[@]}" \
  --solve "$out/solve"
