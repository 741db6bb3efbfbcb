#!/usr/bin/env bash
# Two sweeps on one --out: the second refuses with a message naming the first (never two sweeps
# interleaving records), also when both start at the same moment; a resume after an unlocked
# writer left duplicates says so; the finished folder has one record per run.
#   tests/scripts/sweep_lock_test.sh PATH/TO/mapfbench   (run from the source tree, as ctest does)
set -euo pipefail
bin="${1:?usage: $0 PATH/TO/mapfbench}"
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$tmp"' EXIT
fail() { echo "sweep_lock_test: FAIL: $*" >&2; exit 1; }
py="${MAPFBENCH_PYTHON:-python3}"

cat > "$tmp/lock.yaml" <<YAML
maps: [$src/data/maps/random-64-64-10-seed1.map]
scenarios: {files: '$src/data/scen/{map}-random-*.scen'}
agents: [60, 120]
repeats: 30
time_limit_s: 2
planners: [{planner: pibt}]
YAML
planned="$("$bin" sweep "$tmp/lock.yaml" --out "$tmp/out" --dry-run | tail -1 | cut -d' ' -f1)"

check_complete() {  # the folder holds every planned run exactly once
  "$py" - "$1" "$planned" <<'PY'
import json, sys
out, planned = sys.argv[1], int(sys.argv[2])
ids = [json.loads(l)["run_id"] for l in open(out + "/results.jsonl")]
assert len(ids) == len(set(ids)), "%d duplicated records" % (len(ids) - len(set(ids)))
assert len(ids) == planned, (len(ids), planned)
PY
}

# 1. A second sweep while the first runs: refused, with or without --resume.
"$bin" sweep "$tmp/lock.yaml" --out "$tmp/out" --quiet 2>"$tmp/a.err" &
a=$!
for _ in $(seq 500); do [[ -s "$tmp/out/sweep.lock" ]] && break; sleep 0.01; done
[[ -s "$tmp/out/sweep.lock" ]] || fail "the first sweep never took its lock"
for resume in "" --resume; do
  set +e
  "$bin" sweep "$tmp/lock.yaml" --out "$tmp/out" --quiet $resume 2>"$tmp/b.err"
  rc=$?
  set -e
  [[ $rc -eq 2 ]] || fail "a second sweep ${resume:-without --resume} exited $rc, not 2"
  msg="$(cat "$tmp/b.err")"
  [[ "$msg" == "error: $tmp/out: another sweep is writing this folder (pid $a on "*"); wait for it to finish, or give this one another --out" ]] ||
    fail "unexpected message: $msg"
done
wait "$a" || fail "the first sweep failed: $(cat "$tmp/a.err")"
check_complete "$tmp/out"
[[ ! -s "$tmp/out/sweep.lock" ]] || fail "a finished sweep left an owner in its lock file"

# 2. Two started at the same moment: one runs, the other refuses; nothing interleaves.
rm -rf "$tmp/out"
"$bin" sweep "$tmp/lock.yaml" --out "$tmp/out" --quiet --resume 2>"$tmp/a.err" &
a=$!
"$bin" sweep "$tmp/lock.yaml" --out "$tmp/out" --quiet --resume 2>"$tmp/b.err" &
b=$!
set +e
wait "$a"; ra=$?
wait "$b"; rb=$?
set -e
[[ $((ra + rb)) -eq 2 && ( $ra -eq 2 || $rb -eq 2 ) ]] ||
  fail "started together: exit codes $ra and $rb (want one 0 and one 2): $(cat "$tmp/a.err" "$tmp/b.err")"
grep -q "another sweep is writing this folder" "$tmp/a.err" "$tmp/b.err" ||
  fail "the refused sweep did not say why: $(cat "$tmp/a.err" "$tmp/b.err")"
check_complete "$tmp/out"

# 3. Duplicates an unlocked writer left (two old sweeps at once): a resume says so, exit 2.
head -1 "$tmp/out/results.jsonl" >>"$tmp/out/results.jsonl"
n="$(wc -l <"$tmp/out/results.jsonl")"
id="$(head -1 "$tmp/out/results.jsonl" | "$py" -c 'import json,sys; print(json.loads(sys.stdin.readline())["run_id"])')"
set +e
"$bin" sweep "$tmp/lock.yaml" --out "$tmp/out" --quiet --resume 2>"$tmp/c.err"
rc=$?
set -e
[[ $rc -eq 2 ]] || fail "a resume over duplicates exited $rc"
[[ "$(cat "$tmp/c.err")" == "error: $tmp/out/results.jsonl:$n: run $id is recorded twice (also at line 1); 1 record in this file repeats an earlier run, so two sweeps wrote it at once. Keep one line per run_id, then resume" ]] ||
  fail "unexpected message: $(cat "$tmp/c.err")"
echo "sweep_lock_test: OK: second sweep refused (while running and when started together), duplicates reported; $planned runs once each"
