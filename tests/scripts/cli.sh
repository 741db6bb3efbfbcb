#!/usr/bin/env bash
# The command line as a user sees it: exit codes 0/1/2, the exact one-line errors for bad
# inputs, solve -> validate round trips, and --help on every subcommand.  $1 = mapfbench binary.
set -euo pipefail
bin="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
py="${MAPFBENCH_PYTHON:-python3}"  # ctest passes the interpreter CMake found (stdlib is enough)
corridor=(--map tests/data/corridor.map --scen tests/data/corridor.scen)

fail() { echo "cli.sh: $*" >&2; exit 1; }

# run CODE CMD...: runs CMD, requires exit CODE; stdout in $tmp/out, stderr in $tmp/err.
run() {
  local code="$1"
  shift
  set +e
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  set -e
  [[ $rc -eq $code ]] || { cat "$tmp/out" "$tmp/err" >&2; fail "expected exit $code, got $rc: $*"; }
}
# expect_error MESSAGE CMD...: exit 2 and exactly MESSAGE as the only stderr line.
expect_error() {
  local msg="$1"
  shift
  run 2 "$@"
  [[ "$(cat "$tmp/err")" == "$msg" ]] || fail "expected '$msg', got '$(cat "$tmp/err")'"
}
json_field() { "$py" -c "import json,sys; print(json.loads(open(sys.argv[1]).read().splitlines()[-1])[sys.argv[2]])" "$tmp/out" "$1"; }

# --- the registered planners and pibt's parameters, from the catalogue itself -------------------
"$bin" list --json >"$tmp/catalog.json"
planners="$("$py" -c "
import json,sys
cat=json.load(open(sys.argv[1]))
print(', '.join(c['name'] for r in cat if r['role']=='planner' for c in r['components']))" "$tmp/catalog.json")"
pibt_keys="$("$py" -c "
import json,sys
cat=json.load(open(sys.argv[1]))
print(', '.join(p['key'] for r in cat if r['role']=='planner' for c in r['components'] if c['name']=='pibt' for p in c['params']))" "$tmp/catalog.json")"
[[ "$planners" == *pibt* ]] || fail "pibt missing from list --json: $planners"
run 0 "$bin" list
grep -q "max_steps" "$tmp/out" || fail "list does not show pibt's max_steps"
# Each parameter's declared range, in the listing and its JSON form; each name's own defaults.
grep -Eq "^ +horizon +int >= 1 += 10 " "$tmp/out" || fail "list does not show fhhf's horizon range"
grep -Eq "^ +restart_prob +float in \[0, 1\] += 0.001 " "$tmp/out" ||
  fail "list does not show lacam's restart_prob range"
param_field() {  # planner key field: one parameter's field from list --json
  "$py" -c "
import json,sys
cat=json.load(open(sys.argv[1]))
print(next(p[sys.argv[4]] for r in cat if r['role']=='planner' for c in r['components']
           if c['name']==sys.argv[2] for p in c['params'] if p['key']==sys.argv[3]))" \
    "$tmp/catalog.json" "$@"
}
[[ "$(param_field pibt max_steps range)" == ">= 1" ]] || fail "list --json: pibt max_steps range"
[[ "$(param_field fhhf grouper.radius range)" == ">= -1" ]] || fail "list --json: grouper.radius"
[[ "$(param_field lacam pibt_runs default)" == "1" ]] || fail "list --json: lacam pibt_runs"
[[ "$(param_field lacam_star pibt_runs default)" == "10" ]] || fail "list --json: lacam_star pibt_runs"

# --- bad input: exit 2 and one line naming the problem ------------------------------------------
expect_error "error: unknown planner 'nope'; available: $planners" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner nope
expect_error "error: --set max_step: planner 'pibt': unknown parameter 'max_step'; accepted: $pibt_keys" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --set max_step=3
expect_error "error: --set max_steps: planner 'pibt': parameter 'max_steps' expects an int >= 1, got 'many'" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --set max_steps=many
# Declared ranges: the range in words, the component, the key and where the value came from.
expect_error "error: --set horizon: planner 'fhhf': parameter 'horizon' expects an int >= 1, got -3" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner fhhf --set horizon=-3
expect_error "error: --set horizon: planner 'fhhf': parameter 'horizon' expects an int in [1, 2147483647], got 4294967296" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner fhhf --set horizon=4294967296
expect_error "error: --set max_steps: planner 'pibt': parameter 'max_steps' expects an int >= 1, got -1" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --set max_steps=-1
expect_error "error: --set grouper.radius: planner 'fhhf': parameter 'grouper.radius' expects an int >= -1, got -2" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner fhhf --set grouper.radius=-2
expect_error "error: --set restart_prob: planner 'lacam_star': parameter 'restart_prob' expects a float in [0, 1], got 1.5" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner lacam_star --set restart_prob=1.5
expect_error "error: --set congestion.growth: planner 'fhhf': parameter 'congestion.growth' expects a finite float >= 1, got .inf" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner fhhf --set congestion.growth=.inf
printf 'name: s\nmaps: [%s/tests/data/corridor.map]\nscenarios: {files: %s/tests/data/corridor.scen}\nagents: [1]\nplanners:\n  - planner: pibt\n    params: {max_steps: 0}\n' "$PWD" "$PWD" >"$tmp/sweep.yaml"
expect_error "error: $tmp/sweep.yaml:7: planner 'pibt': parameter 'max_steps' expects an int >= 1, got 0" \
  "$bin" sweep "$tmp/sweep.yaml" --dry-run --out "$tmp/sweep"
# fhhf's documented default radius -1 ("the planner's horizon") can be given explicitly.
run 0 "$bin" solve "${corridor[@]}" --agents 1 --planner fhhf --set grouper.radius=-1
[[ "$(json_field valid)" == "True" ]] || fail "fhhf with grouper.radius=-1 not valid"
expect_error "error: --set 'max_steps': expected key=value" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --set max_steps
expect_error "error: tests/data/corridor.scen: 3 agents requested but the scenario has only 2" \
  "$bin" solve "${corridor[@]}" --agents 3 --planner pibt
expect_error "error: $tmp/none.map: cannot open map file" \
  "$bin" solve --map "$tmp/none.map" --scen tests/data/corridor.scen --agents 1 --planner pibt

printf 'type octile\nheight 2\nwidth 3\nmap\n...\n..\n' >"$tmp/short.map"
expect_error "error: $tmp/short.map:6: row 1 has 2 cells, header says width 3" \
  "$bin" solve --map "$tmp/short.map" --scen tests/data/corridor.scen --agents 1 --planner pibt
printf 'type octile\nheight 1\nwidth 3\nmap\n.#.\n' >"$tmp/char.map"
expect_error "error: $tmp/char.map:5: unknown cell character '#' at column 1" \
  "$bin" validate --map "$tmp/char.map" --scen tests/data/corridor.scen --agents 1 --solution x
printf 'type octile\nwidth 3\nheight 1\nmap\n...\n' >"$tmp/header.map"
expect_error "error: $tmp/header.map:2: garbled header: expected 'height <positive integer>', got 'width 3'" \
  "$bin" solve --map "$tmp/header.map" --scen tests/data/corridor.scen --agents 1 --planner pibt
printf 'version 1\n0\tcorridor.map\t7\t3\t0\t0\t6\t1\t6\n' >"$tmp/blocked.scen"
expect_error "error: $tmp/blocked.scen:2: agent 0 start (0,0) is on a blocked cell" \
  "$bin" solve --map tests/data/corridor.map --scen "$tmp/blocked.scen" --agents 1 --planner pibt
printf 'version 1\n0\tcorridor.map\t8\t3\t0\t1\t6\t1\t6\n' >"$tmp/size.scen"
expect_error "error: $tmp/size.scen:2: scenario map size 8x3 differs from the map's 7x3" \
  "$bin" solve --map tests/data/corridor.map --scen "$tmp/size.scen" --agents 1 --planner pibt

# Command-line syntax errors are bad input too: one line, the range in words.
expect_error "error: --agents is required" "$bin" solve "${corridor[@]}" --planner pibt
expect_error "error: --agents: expects an int >= 1, got 0" \
  "$bin" solve "${corridor[@]}" --agents 0 --planner pibt
expect_error "error: --threads: expects an int in [1, 1024], got 0" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --threads 0
expect_error "error: --threads: expects an int in [1, 1024], got 'two'" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --threads two
expect_error "error: --time-limit: expects a float in (0, 1000000], got 0" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --time-limit 0
expect_error "error: --time-limit: expects a finite float in (0, 1000000], got nan" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --time-limit nan
expect_error "error: --seed: expects an int >= 0, got -1" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --seed -1
expect_error "error: --agents: expects an int >= 1, got 0" \
  "$bin" validate "${corridor[@]}" --agents 0 --solution x
expect_error "error: --jobs: expects an int in [1, 1024], got 0" "$bin" sweep x.yaml --jobs 0
expect_error "error: The following argument was not expected: --bogus" \
  "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --bogus
run 2 "$bin"
[[ "$(wc -l <"$tmp/err")" -eq 1 && "$(cat "$tmp/err")" == error:* ]] ||
  fail "no subcommand: expected one error line, got '$(cat "$tmp/err")'"

# --- solve: exit 0 solved and valid, 1 not solved; the result is the last stdout line ----------
run 0 "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --seed 3 --output "$tmp/sol.txt"
[[ "$(json_field success)" == "True" ]] || fail "solve did not report success"
[[ "$(json_field valid)" == "True" ]] || fail "solve did not report valid"
[[ "$(json_field soc)" == "6" ]] || fail "corridor soc is not 6"
[[ "$(json_field seed)" == "3" ]] || fail "seed not recorded"
grep -q '^solution=$' "$tmp/sol.txt" || fail "no LaCAM solution written"
grep -q '^6:(6,1),$' "$tmp/sol.txt" || fail "unexpected final step in the solution"

run 1 "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --set max_steps=2
[[ "$(json_field success)" == "False" ]] || fail "an unsolved run reported success"
[[ "$(json_field error)" == "step limit 2 reached before all agents arrived" ]] || fail "unexpected error: $(json_field error)"

# A failed run's --output: the partial solution marked solved=0, and stderr says so.
run 1 "$bin" solve "${corridor[@]}" --agents 1 --planner pibt --set max_steps=2 --output "$tmp/partial.txt"
[[ "$(cat "$tmp/err")" == "solve: the run ended with status failed (step limit 2 reached before all agents arrived); wrote what the planner returned (timesteps 0..2), marked solved=0, to $tmp/partial.txt" ]] ||
  fail "unexpected message for a failed --output: $(cat "$tmp/err")"
grep -qx 'solved=0' "$tmp/partial.txt" || fail "a partial solution is not marked solved=0"
grep -qx '2:(2,1),' "$tmp/partial.txt" && ! grep -q '^3:' "$tmp/partial.txt" ||
  fail "the partial solution is not the 3 returned timesteps"
[[ "$(json_field solution_file)" == "$tmp/partial.txt" ]] || fail "solution_file: $(json_field solution_file)"
# A planner that returns nothing (LaCAM out of time before its first iteration): no file at all.
run 1 "$bin" solve --map data/maps/random-64-64-10-seed1.map \
  --scen data/scen/random-64-64-10-seed1-random-1.scen --agents 500 --planner lacam \
  --time-limit 0.000001 --no-warmup --output "$tmp/none-written.txt"
[[ ! -e "$tmp/none-written.txt" ]] || fail "solve wrote a file without a solution"
[[ "$(cat "$tmp/err")" == "solve: no solution written to $tmp/none-written.txt: the run ended with status timeout (time limit reached after 0 iterations) and returned no solution" ]] ||
  fail "unexpected message for a run without solution: $(cat "$tmp/err")"
[[ "$(json_field solution_file)" == "None" ]] || fail "solution_file of a run without solution"

# --- validate: 0 and the metrics when valid; 1 and the first violation; 2 on a bad file --------
run 0 "$bin" validate "${corridor[@]}" --agents 1 --solution "$tmp/sol.txt"
[[ "$(cat "$tmp/out")" == "valid: agents=1 soc=6 soc_lb=6 makespan=6 makespan_lb=6 sub_optimality=1.0000" ]] ||
  fail "unexpected validate output: $(cat "$tmp/out")"
run 0 "$bin" validate "${corridor[@]}" --agents 1 --solution "$tmp/sol.txt" --json
[[ "$(json_field soc)" == "6" ]] || fail "validate --json soc"

sed 's/^3:(3,1),$/3:(5,1),/' "$tmp/sol.txt" >"$tmp/jump.txt"
run 1 "$bin" validate "${corridor[@]}" --agents 1 --solution "$tmp/jump.txt"
[[ "$(cat "$tmp/out")" == "invalid: jump at t=3, agent 0: agent 0 jumps from (2,1) to (5,1) between t=2 and t=3" ]] ||
  fail "unexpected violation: $(cat "$tmp/out")"
grep -v '^6:' "$tmp/sol.txt" >"$tmp/short.txt"
run 1 "$bin" validate "${corridor[@]}" --agents 1 --solution "$tmp/short.txt"
[[ "$(cat "$tmp/out")" == "invalid: goal_not_reached at t=5, agent 0: agent 0 ends at (5,1), its goal is (6,1)" ]] ||
  fail "unexpected violation: $(cat "$tmp/out")"
run 1 "$bin" validate "${corridor[@]}" --agents 2 --solution "$tmp/sol.txt"
[[ "$(cat "$tmp/out")" == "invalid: wrong_agent_count at t=0: timestep 0 has 1 agents, the instance has 2" ]] ||
  fail "unexpected violation: $(cat "$tmp/out")"
sed 's/^2:(2,1),$/2:(2,9),/' "$tmp/sol.txt" >"$tmp/outside.txt"
expect_error "error: $tmp/outside.txt:16: cell (2,9) is outside the 7x3 map" \
  "$bin" validate "${corridor[@]}" --agents 1 --solution "$tmp/outside.txt"
expect_error "error: $tmp/none.txt: cannot open solution file" \
  "$bin" validate "${corridor[@]}" --agents 1 --solution "$tmp/none.txt"
# mapf-visualizer's bare solutions (no header, no solution= line) are read too.
sed -n '/^solution=$/,$p' "$tmp/sol.txt" | tail -n +2 >"$tmp/bare.txt"
[[ "$(head -c 2 "$tmp/bare.txt")" == "0:" ]] || fail "bare.txt does not start at timestep 0"
run 0 "$bin" validate "${corridor[@]}" --agents 1 --solution "$tmp/bare.txt"
[[ "$(cat "$tmp/out")" == "valid: agents=1 soc=6 soc_lb=6 makespan=6 makespan_lb=6 sub_optimality=1.0000" ]] ||
  fail "unexpected validate output for a bare solution: $(cat "$tmp/out")"

# A larger round trip on the generated data: what solve writes, validate accepts.
gen=(--map data/maps/random-32-32-10-seed1.map --scen data/scen/random-32-32-10-seed1-random-1.scen --agents 150)
run 0 "$bin" solve "${gen[@]}" --planner pibt --output "$tmp/gen.txt"
soc="$(json_field soc)"
run 0 "$bin" validate "${gen[@]}" --solution "$tmp/gen.txt"
[[ "$(cat "$tmp/out")" == "valid: agents=150 soc=$soc "* ]] || fail "validate disagrees with solve: $(cat "$tmp/out")"
[[ ! -s "$tmp/err" ]] || fail "validate warned: $(cat "$tmp/err")"

# --- lifelong: a LoRR problem and generated tasks, one JSON record, located errors -------------
tiny=tests/data/lifelong/tiny.domain/tiny_4.json
run 0 "$bin" lifelong --problem "$tiny" --planner fhhf --steps 60 --step-time-limit 1000 \
  --output "$tmp/lifelong.txt" --events "$tmp/events.jsonl"
[[ "$(json_field mode)" == "lifelong" ]] || fail "lifelong: mode is not lifelong"
[[ "$(json_field status)" == "completed" && "$(json_field steps)" == "60" ]] ||
  fail "lifelong: the tiny problem did not run 60 steps: $(cat "$tmp/out")"
for k in throughput tasks_finished step_ms_p50 step_ms_p99 step_ms_max step_overruns notes; do
  "$py" -c "import json,sys; r=json.loads(open(sys.argv[1]).read().splitlines()[-1]); sys.exit(0 if r.get(sys.argv[2]) is not None else 1)" \
    "$tmp/out" "$k" || fail "lifelong: record lacks '$k'"
done
# What the model does not simulate is in the record, never dropped silently.
grep -q '"delays: delayConfig' "$tmp/out" || fail "lifelong: the delay note is missing"
# The executed solution in the LaCAM format: 61 configurations, and one event per finished errand.
[[ "$(sed -n '/^solution=/,$p' "$tmp/lifelong.txt" | grep -c '^[0-9]*:')" == "61" ]] ||
  fail "lifelong --output: not 61 configurations"
[[ "$(wc -l <"$tmp/events.jsonl")" == "$(json_field errands_finished)" ]] ||
  fail "lifelong --events: not one line per finished errand"
# The solution replays in `mapfbench render` (the LoRR map's 'E' cells read as free): the moves are
# checked, the goals drawn as they change but not checked; a broken move is still caught.
tiny_map=tests/data/lifelong/tiny.domain/maps/tiny-8-6.map
run 0 "$bin" render --map "$tiny_map" --solution "$tmp/lifelong.txt" --output "$tmp/lifelong.html"
grep -q '^moves valid: a lifelong run of 4 agents over 60 steps' "$tmp/out" ||
  fail "render of a lifelong solution: $(cat "$tmp/out")"
# The goals change in the replay: the file's goal_changes lines (one per timestep with changes)
# reach the page, after the 4 first goals; a file without them (written before) still replays.
changes="$(grep '^goal_changes=' "$tmp/lifelong.txt" | grep -o '[0-9]*([0-9]*,[0-9]*)' | wc -l)"
[[ "$changes" -gt 4 ]] || fail "lifelong --output: only $changes goal changes in 60 steps"
grep -q "^moves valid: a lifelong run of 4 agents over 60 steps, $changes goal changes" "$tmp/out" ||
  fail "render of a lifelong solution: not $changes goal changes: $(cat "$tmp/out")"
[[ "$("$py" -c "
import json, re, sys
page = open(sys.argv[1]).read()
print(len(json.loads(re.search(r'\"goals\":(\[\[.*?\]\])', page).group(1))))" \
  "$tmp/lifelong.html")" == "$((changes + 4))" ]] || fail "the replay page lacks the goal changes"
grep -v '^goal_changes=' "$tmp/lifelong.txt" >"$tmp/lifelong-old.txt"
run 0 "$bin" render --map "$tiny_map" --solution "$tmp/lifelong-old.txt" --output "$tmp/old.html"
grep -q '^moves valid: a lifelong run of 4 agents over 60 steps, 0 goal changes' "$tmp/out" ||
  fail "render of a lifelong solution without goal changes: $(cat "$tmp/out")"
"$py" -c "
import sys
lines = open(sys.argv[1]).read().splitlines()
first = next(l for l in lines if l.startswith('0:'))
print('\n'.join(('30:' + first[2:]) if l.startswith('30:') else l for l in lines))" \
  "$tmp/lifelong.txt" >"$tmp/lifelong-broken.txt"
run 1 "$bin" render --map "$tiny_map" --solution "$tmp/lifelong-broken.txt" --output "$tmp/b.html"
grep -q '^invalid: ' "$tmp/out" || fail "render missed the broken lifelong move: $(cat "$tmp/out")"
run 0 "$bin" lifelong --map tests/data/corridor.map --agents 2 --tasks-seed 3 --planner pibt --steps 30
[[ "$(json_field tasks_seed)" == "3" && "$(json_field agents)" == "2" ]] ||
  fail "lifelong --map: tasks_seed/agents not recorded"
mkdir -p "$tmp/lorr"
cp -r tests/data/lifelong/tiny.domain "$tmp/lorr/"
sed -i '4s/.*/1,2,x/' "$tmp/lorr/tiny.domain/tasks/tiny_12.tasks"
expect_error "error: $tmp/lorr/tiny.domain/tasks/tiny_12.tasks:4: expected the errand cell as a linear index, got 'x'" \
  "$bin" lifelong --problem "$tmp/lorr/tiny.domain/tiny_4.json" --planner pibt --steps 5
# (The list of planners that do grows with the registry: only its start is fixed.)
run 2 "$bin" lifelong --problem "$tiny" --planner lacam --steps 5
[[ "$(cat "$tmp/err")" == "error: planner 'lacam' cannot run lifelong MAPF: it is not an online planner that accepts new goals between steps; planners that do: fhhf, fhhf_plus, pibt, "* ]] ||
  fail "lifelong: unexpected refusal of lacam: $(cat "$tmp/err")"
expect_error "error: lifelong: give --problem FILE.json, or --map FILE with --agents N" \
  "$bin" lifelong --planner pibt --steps 5
expect_error "error: lifelong: --map needs --agents N (the team size)" \
  "$bin" lifelong --map tests/data/corridor.map --planner pibt --steps 5
# --- sweep: the summary names a shard only when one was asked for ------------------------------
printf 'maps: [%s]\nscenarios: {files: %s}\nagents: [1]\nseeds: [0, 1]\nplanners: [{planner: pibt}]\n' \
  "$PWD/tests/data/corridor.map" "$PWD/tests/data/corridor.scen" >"$tmp/summary.yaml"
run 0 "$bin" sweep "$tmp/summary.yaml" --out "$tmp/summary" --quiet
[[ "$(tail -n 1 "$tmp/err")" == "sweep: 2 runs: 0 already recorded, 2 ran, 0 not solved/valid, "*" s; results in $tmp/summary/results.jsonl" ]] ||
  fail "unsharded summary: $(tail -n 1 "$tmp/err")"
run 0 "$bin" sweep "$tmp/summary.yaml" --out "$tmp/summary-shard" --quiet --shard 1/2
[[ "$(tail -n 1 "$tmp/err")" == "sweep: 1 runs in shard 1/2: 0 already recorded, 1 ran, "* ]] ||
  fail "sharded summary: $(tail -n 1 "$tmp/err")"

# --- --help on every subcommand ------------------------------------------------------------------
# Every top-level subcommand (read from --help, so later ones are covered too) and the nested ones.
run 0 "$bin" --help
mapfile -t subs < <(sed -n '/^Subcommands:/,$p' "$tmp/out" | awk 'NR > 1 && NF { print $1 }')
[[ ${#subs[@]} -ge 4 ]] || fail "too few subcommands in --help: ${subs[*]}"
for sub in "${subs[@]}" "generate map" "generate map warehouse" "generate map random" \
  "generate scen"; do
  # shellcheck disable=SC2086
  run 0 "$bin" $sub --help
  grep -q "^Usage: " "$tmp/out" || fail "no usage for '$sub --help'"
done

# --- --version: project()'s version, and the revision and build type every record carries -------
version="$(sed -n 's/^project(mapfbench VERSION \([0-9.]*\) .*/\1/p' CMakeLists.txt)"
[[ "$version" =~ ^[0-9]+\.[0-9]+\.[0-9]+$ ]] || fail "no project(mapfbench VERSION x.y.z) in CMakeLists.txt"
grep -qx "version: $version" CITATION.cff || fail "CITATION.cff does not carry version $version"
run 0 "$bin" solve "${corridor[@]}" --agents 1 --planner pibt
rev="$(json_field git_rev)"
type="$(json_field build_type)"
run 0 "$bin" --version
[[ "$(cat "$tmp/out")" == "mapfbench $version (revision $rev, $type build)" ]] ||
  fail "unexpected --version output: $(cat "$tmp/out")"
[[ ! -s "$tmp/err" ]] || fail "--version wrote to stderr: $(cat "$tmp/err")"
# A real revision of this repository (a rebuilt binary may be older than HEAD, never foreign).
if git rev-parse --git-dir >/dev/null 2>&1; then
  git cat-file -e "${rev%-dirty}^{commit}" 2>/dev/null || fail "--version revision '$rev' is not a commit here"
fi
echo "cli: ok"
