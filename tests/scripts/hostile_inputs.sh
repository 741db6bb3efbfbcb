#!/usr/bin/env bash
# Every hostile input known to have got past the guards once, through the command line as a user
# meets it: each is now a one-line located error (exit 2), or works as documented. Prints one
# line per input with what happens; fails on any other outcome.
#   tests/scripts/hostile_inputs.sh PATH/TO/mapfbench   (run from the source tree, as ctest does)
set -euo pipefail
bin="${1:?usage: $0 PATH/TO/mapfbench}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "hostile_inputs: FAIL: $*" >&2; exit 1; }
py="${MAPFBENCH_PYTHON:-python3}"
sd=tests/data/sweep
scen8=(--scen tests/data/empty-8-8-random-1.scen --agents 2 --planner pibt)

# expect CODE MESSAGE WHAT CMD...: exit CODE; with CODE 2, MESSAGE is the whole stderr (one line).
expect() {
  local code="$1" msg="$2" what="$3"
  shift 3
  set +e
  timeout 60 "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  set -e
  [[ $rc -eq $code ]] || fail "$what: exit $rc, expected $code: $(head -c 400 "$tmp/err")"
  if [[ $code -eq 2 ]]; then
    [[ "$(cat "$tmp/err")" == "$msg" ]] || fail "$what: expected '$msg', got '$(cat "$tmp/err")'"
    echo "$what -> $msg"
  fi
}
# A sweep config in $tmp/NAME.yaml: the tiny map and its two scenarios, then LINES.
config() {
  printf 'maps: [%s/tiny-10-10.map]\nscenarios: {files: "%s/tiny-10-10-random-*.scen"}\n%b\n' \
    "$PWD/$sd" "$PWD/$sd" "$2" >"$tmp/$1.yaml"
}

printf 'type octile\nheight 100000\nwidth 100000\nmap\n' >"$tmp/huge.map"
expect 2 "error: $tmp/huge.map:3: map is 100000 x 100000 = 10000000000 cells; at most 100000000 cells are supported" \
  "map header 100000 x 100000, no rows" "$bin" solve --map "$tmp/huge.map" "${scen8[@]}"
printf 'type octile\nheight 30000\nwidth 30000\nmap\n' >"$tmp/big.map"
expect 2 "error: $tmp/big.map:3: map is 30000 x 30000 = 900000000 cells; at most 100000000 cells are supported" \
  "map header 30000 x 30000, no rows" "$bin" solve --map "$tmp/big.map" "${scen8[@]}"
printf 'type octile\nheight 9000\nwidth 9000\nmap\n' >"$tmp/rowless.map"
expect 2 "error: $tmp/rowless.map:5: map has 0 rows, header says height 9000" \
  "map header 9000 x 9000 (under the maximum), no rows" "$bin" solve --map "$tmp/rowless.map" "${scen8[@]}"
sed 's/\t4\t2\t5\t5\t/\t4294967296\t2\t5\t5\t/' tests/data/empty-8-8-random-1.scen >"$tmp/wrap.scen"
expect 2 "error: $tmp/wrap.scen:2: start x 4294967296 is out of range (expects an int in [0, 2147483647])" \
  "scenario coordinate 4294967296" \
  "$bin" solve --map tests/data/empty-8-8.map --scen "$tmp/wrap.scen" --agents 2 --planner pibt
sed 's/\t4\t2\t5\t5\t/\t8\t2\t5\t5\t/' tests/data/empty-8-8-random-1.scen >"$tmp/outside.scen"
expect 2 "error: $tmp/outside.scen:2: start (8,2) is outside the 8x8 map this line names" \
  "scenario coordinate outside the map" \
  "$bin" solve --map tests/data/empty-8-8.map --scen "$tmp/outside.scen" --agents 2 --planner pibt

config agents-huge 'agents: {from: 1, to: 2000000000}\nplanners: [{planner: pibt}]'
expect 2 "error: $tmp/agents-huge.yaml:3: 'agents' range from 1 to 2000000000 step 1 has 2000000000 values, so the sweep would have more than max_runs (1000000) runs; raise max_runs (the key, or --max-runs) if you mean it" \
  "agents: {from: 1, to: 2000000000}" "$bin" sweep "$tmp/agents-huge.yaml" --dry-run
config agents-max 'agents: {from: 2147483600, to: 2147483647, step: 100}\nplanners: [{planner: pibt}]'
expect 2 "error: $tmp/agents-max.yaml:2: map 'tiny-10-10': scenario '$PWD/$sd/tiny-10-10-random-1.scen' has 10 agents, but 'agents' asks for 2147483600" \
  "agents: {from: 2147483600, to: 2147483647, step: 100}" "$bin" sweep "$tmp/agents-max.yaml" --dry-run
config seeds-max 'agents: [2]\nseeds: {from: 9223372036854775807, count: 2}\nplanners: [{planner: pibt}]'
expect 0 "" "seeds from 2^63-1" "$bin" sweep "$tmp/seeds-max.yaml" --dry-run
grep -q "seed=9223372036854775808 " "$tmp/out" || fail "seeds from 2^63-1: no seed 2^63 in the plan"
echo "seeds: {from: 9223372036854775807, count: 2} -> 4 runs, seeds 9223372036854775807 and 9223372036854775808"
config seeds-top 'agents: [2]\nseeds: {from: 18446744073709551615, count: 2}\nplanners: [{planner: pibt}]'
expect 2 "error: $tmp/seeds-top.yaml:4: 'seeds' from 18446744073709551615 with count 2 goes past the largest seed 18446744073709551615" \
  "seeds: {from: 18446744073709551615, count: 2}" "$bin" sweep "$tmp/seeds-top.yaml" --dry-run
config product "agents: [2]\nseeds: {from: 0, count: 1000000}\nplanners:\n  - planner: pibt\n    params: {max_steps: [$(seq -s, 1 1000)]}"
expect 2 "error: $tmp/product.yaml: the sweep expands to 2000000000 runs = 1 map x 1 agent count x 2 scenarios x 1000000 seeds x 1000 planner variants, more than max_runs (1000000); raise max_runs (the key, or --max-runs) if you mean it" \
  "seeds: {from: 0, count: 1000000} x 1000 values" "$bin" sweep "$tmp/product.yaml" --dry-run
expect 2 "error: $tmp/product.yaml: the sweep expands to 2000000000 runs = 1 map x 1 agent count x 2 scenarios x 1000000 seeds x 1000 planner variants, more than max_runs (1999999999); raise max_runs (the key, or --max-runs) if you mean it" \
  "the same with --max-runs 1999999999" "$bin" sweep "$tmp/product.yaml" --dry-run --max-runs 1999999999
{
  echo "a0: &a0 [x, x, x, x, x, x, x, x, x, x]"
  for i in 1 2 3 4 5 6 7 8 9; do
    echo "a$i: &a$i [$(printf "*a$((i - 1)), %.0s" 1 2 3 4 5 6 7 8 9)*a$((i - 1))]"
  done
} >"$tmp/laughs.yaml"
expect 2 "error: $tmp/laughs.yaml:1: the file expands to more than 1000000 YAML nodes (counting each use of an alias); a sweep configuration is far smaller, so this looks like nested aliases" \
  "nested aliases (billion laughs)" "$bin" sweep "$tmp/laughs.yaml" --dry-run

map=(--map tests/data/empty-8-8.map --scen tests/data/empty-8-8-random-1.scen --agents 2)
expect 0 "" "--set grouper.radius=-1" "$bin" solve "${map[@]}" --planner fhhf --set grouper.radius=-1
echo "--set grouper.radius=-1 (fhhf's default) -> accepted, solved"
expect 2 "error: --set max_steps: planner 'pibt': parameter 'max_steps' expects an int >= 1, got -1" \
  "--set max_steps=-1" "$bin" solve "${map[@]}" --planner pibt --set max_steps=-1
expect 2 "error: --time-limit: expects a finite float in (0, 1000000], got nan" \
  "--time-limit nan" "$bin" solve "${map[@]}" --planner pibt --time-limit nan
expect 2 "error: --time-limit: expects a float in (0, 1000000], got 1e300" \
  "--time-limit 1e300" "$bin" solve "${map[@]}" --planner pibt --time-limit 1e300
config inf 'agents: [2]\ntime_limit_s: .inf\nplanners: [{planner: pibt}]'
expect 2 "error: $tmp/inf.yaml:4: 'time_limit_s' expects a finite float in (0, 1000000], got .inf" \
  "time_limit_s: .inf" "$bin" sweep "$tmp/inf.yaml" --dry-run
config mem 'agents: [2]\nisolation: process\nmemory_limit_mb: 4294967296\nplanners: [{planner: pibt}]'
expect 2 "error: $tmp/mem.yaml:5: 'memory_limit_mb' expects an int in [0, 16777216], got 4294967296" \
  "memory_limit_mb: 4294967296" "$bin" sweep "$tmp/mem.yaml" --dry-run
expect 0 "" "--threads 1000" "$bin" solve "${map[@]}" --planner pibt --threads 1000
used="$("$py" -c "import json,sys; r=json.loads(open(sys.argv[1]).read().splitlines()[-1]); print(r['threads'], r['threads_used'])" "$tmp/out")"
[[ "$used" == "1000 "[0-9]* ]] || fail "--threads 1000 recorded '$used'"
(( ${used#* } <= $(nproc --all) )) || fail "--threads 1000: threads_used ${used#* } is more than the machine has"
echo "--threads 1000 -> accepted; the record says threads 1000, threads_used ${used#* }"
expect 2 "error: --threads: expects an int in [1, 1024], got 2000" \
  "--threads 2000" "$bin" solve "${map[@]}" --planner pibt --threads 2000
expect 2 "error: --seed: expects an int >= 0, got -1" "--seed -1" "$bin" solve "${map[@]}" --planner pibt --seed -1
config dup 'agents: [2]\nagents: [3]\nplanners: [{planner: pibt}]'
expect 2 "error: $tmp/dup.yaml:4: duplicate key 'agents' (first at line 3); give each key once" \
  "a duplicate YAML key" "$bin" sweep "$tmp/dup.yaml" --dry-run

printf '\xef\xbb\xbftype octile\nheight 8\nwidth 8\nmap\n' >"$tmp/bom.map"
tail -n +5 tests/data/empty-8-8.map >>"$tmp/bom.map"
expect 0 "" "a map with a UTF-8 BOM" "$bin" solve --map "$tmp/bom.map" "${scen8[@]}"
echo "a map with a UTF-8 BOM -> accepted, solved"
tr '\n' '\r' <tests/data/empty-8-8.map >"$tmp/cr.map"
expect 0 "" "a map with CR-only line endings" "$bin" solve --map "$tmp/cr.map" "${scen8[@]}"
echo "a map with CR-only line endings -> accepted, solved"

tr '\n' '\r' <"$tmp/dup.yaml" | sed 's/agents: \[3\]\r//' >"$tmp/cr.yaml"
expect 0 "" "a sweep config with CR-only line endings" "$bin" sweep "$tmp/cr.yaml" --dry-run
echo "a sweep config with CR-only line endings -> accepted ($(tail -1 "$tmp/out"))"

config match "agents: [2]\nplanners:\n  - planner: pibt\n    label: 'pibt-{max_steps}'\n    params: {max_steps: [100, 200]}\n  - planner: pibt\n    label: matched\n    params: {swap: true}\n    budget: {match: pibt-200}"
expect 0 "" "budget: {match: an expanded label}" "$bin" sweep "$tmp/match.yaml" --dry-run
[[ "$(grep -c ' matched .*budget=total_ms([0-9a-f]* pibt-200)' "$tmp/out")" -eq 2 ]] ||
  fail "budget.match pibt-200: $(cat "$tmp/out")"
echo "budget: {match: pibt-200} (an expanded label) -> 6 runs, each 'matched' run budgeted by its pibt-200 run"
expect 2 "error: --agents: expects an int >= 1, got 0" "--agents 0" "$bin" solve "${map[@]:0:4}" --agents 0 --planner pibt
echo "hostile_inputs: OK"
