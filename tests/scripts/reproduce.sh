#!/usr/bin/env bash
# mapfbench reproduce: a sweep with save_solutions, then each recorded run again. Deterministic
# runs match (exit 0), a tampered solution of one differs (exit 1, first difference named), an
# anytime planner stopped by its budget is told apart (exit 3), a record whose parameters the
# planner no longer accepts cannot be reproduced (exit 3), and bad input is exit 2.
#   $1 = mapfbench binary.
set -euo pipefail
bin="$1"
py="${MAPFBENCH_PYTHON:-python3}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "reproduce.sh: $*" >&2; exit 1; }
data="$(pwd)/tests/data/sweep"

cat >"$tmp/sweep.yaml" <<EOF
maps: [$data/tiny-10-10.map]
scenarios: {files: '$data/tiny-10-10-random-1.scen'}
agents: [8]
seeds: [3]
horizons: [4]
time_limit_s: 10
save_solutions: true
planners:
  - planner: fhhf
  - planner: pibt
  - planner: pibt
    label: pibt-2
    params: {max_steps: 2}
  - planner: lacam_star
    budget: {match: fhhf}
EOF
"$bin" sweep "$tmp/sweep.yaml" --out "$tmp/out" --quiet
id_of() {
  "$py" -c "
import json, sys
for line in open(sys.argv[1]):
    r = json.loads(line)
    if r['label'] == sys.argv[2]:
        print(r['run_id'])" "$tmp/out/results.jsonl" "$1"
}

# run CODE ID: reproduce, require exit CODE; stdout in $tmp/said.
run() {
  set +e
  "$bin" reproduce "$tmp/out" "$2" >"$tmp/said" 2>"$tmp/err"
  local rc=$?
  set -e
  [[ $rc -eq $1 ]] || { cat "$tmp/said" "$tmp/err" >&2; fail "reproduce $2: exit $rc, expected $1"; }
}

for label in fhhf pibt pibt-2; do
  id="$(id_of "$label")"
  run 0 "$id"
  grep -q "^match: run $id ($label on tiny-10-10, N=8, seed 3) gives the same result as the saved solution " "$tmp/said" ||
    fail "$label: $(cat "$tmp/said")"
done
grep -q "status failed, soc null, makespan null, steps 2" "$tmp/said" || fail "pibt-2: $(cat "$tmp/said")"

# A saved solution that is not what the planner gives: a reproducibility bug, named.
id="$(id_of pibt)"
sol="$tmp/out/solutions/$id.txt"
sed -i 's/^1:(\([0-9]*\),\([0-9]*\)),/1:(\2,\1),/' "$sol"
run 1 "$id"
grep -q "^differ: run $id (pibt on tiny-10-10, N=8, seed 3) does not give the saved solution $sol (first at t=1, agent 0)" "$tmp/said" ||
  fail "tampered pibt: $(cat "$tmp/said")"

# The anytime planner, whose refinement the clock stops: never a "differ".
id="$(id_of lacam_star)"
sed -i 's/^1:(\([0-9]*\),\([0-9]*\)),/1:(\2,\1),/' "$tmp/out/solutions/$id.txt"
run 3 "$id"
grep -q "^cannot reproduce exactly: run $id (lacam_star on .*as it may: lacam_star is an anytime planner stopped by the wall clock (refinement budget " "$tmp/said" ||
  fail "lacam_star: $(cat "$tmp/said")"

# Without saved solutions the record's status and costs are compared.
rm -rf "$tmp/out/solutions"
id="$(id_of fhhf)"
run 0 "$id"
grep -q "the record's status and costs (no saved solution" "$tmp/said" || fail "no solutions: $(cat "$tmp/said")"

# A record the planner no longer accepts (a parameter that does not exist).
sed -i "s/\"run_id\":\"$id\",\\(.*\\)\"params\":{/\"run_id\":\"$id\",\\1\"params\":{\"bogus\":1,/" "$tmp/out/results.jsonl"
run 3 "$id"
grep -q "^cannot reproduce run $id (fhhf on tiny-10-10, N=8, seed 3): the planner no longer accepts its recorded parameters: .*unknown parameter 'bogus'" "$tmp/said" ||
  fail "bogus parameter: $(cat "$tmp/said")"

# Bad input: exit 2 and one line.
run 2 0123456789abcdef
[[ "$(cat "$tmp/err")" == "error: $tmp/out/results.jsonl: no run 0123456789abcdef" ]] || fail "unknown run: $(cat "$tmp/err")"
set +e
"$bin" reproduce "$tmp/none" 0123456789abcdef >/dev/null 2>"$tmp/err"
rc=$?
set -e
[[ $rc -eq 2 && "$(cat "$tmp/err")" == "error: $tmp/none/results.jsonl: no such results file" ]] ||
  fail "missing folder: exit $rc, $(cat "$tmp/err")"
echo "reproduce: ok"
