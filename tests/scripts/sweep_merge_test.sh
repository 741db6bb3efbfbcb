#!/usr/bin/env bash
# A sweep in 3 shards, merged: every run once; merge refuses a missing, a duplicated or a
# foreign run, and shards of another config; missing runs are named by their shard (--check).
#   tests/scripts/sweep_merge_test.sh PATH/TO/mapfbench   (run from the source tree, as ctest does)
set -euo pipefail
bin="${1:?usage: $0 PATH/TO/mapfbench}"
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cat > "$tmp/s.yaml" <<YAML
maps: [$src/tests/data/sweep/tiny-10-10.map]
scenarios: {files: '$src/tests/data/sweep/tiny-10-10-random-*.scen'}
agents: [3, 6]
repeats: 3
time_limit_s: 2
planners:
  - planner: pibt
  - planner: pibt
    label: pibt-matched
    params: {max_steps: 900}
    budget: {match: pibt}
YAML

total="$("$bin" sweep "$tmp/s.yaml" --dry-run | tail -1 | cut -d' ' -f1)"
sum=0
for i in 0 1 2; do
  n="$("$bin" sweep "$tmp/s.yaml" --shard "$i/3" --dry-run | tail -1 | cut -d' ' -f1)"
  sum=$((sum + n))
  "$bin" sweep "$tmp/s.yaml" --shard "$i/3" --out "$tmp/shard$i" --quiet 2>/dev/null
done
[[ "$sum" -eq "$total" ]] || fail "shard dry-run counts add up to $sum, expected $total"

"$bin" merge "$tmp/shard0" "$tmp/shard1" "$tmp/shard2" --out "$tmp/merged" 2>/dev/null
lines="$(wc -l < "$tmp/merged/results.jsonl")"
[[ "$lines" -eq "$total" ]] || fail "merged $lines records, expected $total"

# A missing shard is an error, naming how many runs are missing.
if msg="$("$bin" merge "$tmp/shard0" "$tmp/shard1" --out "$tmp/m2" 2>&1)"; then
  fail "merge without shard 2 succeeded"
fi
grep -q "runs are missing" <<<"$msg" || fail "unexpected message: $msg"
"$bin" merge "$tmp/shard0" "$tmp/shard1" --out "$tmp/m3" --allow-missing 2>/dev/null

# The missing shard is named, with its count of missing runs, also when its folder does not
# exist (a task that never started); --check writes nothing and prints only the shard index.
n2="$("$bin" sweep "$tmp/s.yaml" --shard 2/3 --dry-run | tail -1 | cut -d' ' -f1)"
if msg="$("$bin" merge "$tmp/shard0" "$tmp/shard1" "$tmp/never" --out "$tmp/m2b" 2>&1)"; then
  fail "merge with a shard folder that does not exist succeeded"
fi
grep -qF "shard 2/3: $n2 of $n2 runs missing (no input folder holds this shard's output)" <<<"$msg" ||
  fail "the missing shard is not named: $msg"
grep -qF "$tmp/never: no sweep output (no such folder)" <<<"$msg" || fail "the empty folder is not named: $msg"
grep -q "^missing shards: 2 " <<<"$msg" || fail "no 'missing shards' line: $msg"
[[ ! -e "$tmp/m2b/results.jsonl" ]] || fail "an incomplete merge wrote results"
set +e
out="$("$bin" merge "$tmp/shard0" "$tmp/shard1" "$tmp/never" --shards 3 --check 2>"$tmp/check.err")"
rc=$?
set -e
[[ $rc -eq 1 && "$out" == "2" ]] || fail "--check: exit $rc, stdout '$out' (expected 1 and '2')"
n1="$("$bin" sweep "$tmp/s.yaml" --shard 1/3 --dry-run | tail -1 | cut -d' ' -f1)"
keep=$((n1 / 2))
head -n "$keep" "$tmp/shard1/results.jsonl" >"$tmp/partial.jsonl"
mkdir -p "$tmp/shard1-partial"
cp "$tmp/shard1/config.resolved.yaml" "$tmp/shard1/plan.jsonl" "$tmp/shard1-partial/"
mv "$tmp/partial.jsonl" "$tmp/shard1-partial/results.jsonl"
set +e
out="$("$bin" merge "$tmp/shard0" "$tmp/shard1-partial" "$tmp/shard2" --check 2>"$tmp/check.err")"
rc=$?
set -e
[[ $rc -eq 1 && "$out" == "1" ]] || fail "--check on a partial shard 1: exit $rc, stdout '$out'"
grep -qF "shard 1/3: $((n1 - keep)) of $n1 runs missing ($tmp/shard1-partial)" "$tmp/check.err" ||
  fail "partial shard not counted: $(cat "$tmp/check.err")"
out="$("$bin" merge "$tmp/shard0" "$tmp/shard1" "$tmp/shard2" --shards 3 --check 2>"$tmp/check.err")" ||
  fail "--check failed on a complete sweep: $(cat "$tmp/check.err")"
[[ -z "$out" ]] || fail "--check printed shards of a complete sweep: $out"
if msg="$("$bin" merge "$tmp/shard0" "$tmp/shard1" "$tmp/shard2" --shards 4 --check 2>&1)"; then
  fail "--shards 4 accepted shards of 3"
fi
grep -qF "$tmp/shard0: is shard 0/3, not a shard of --shards 4" <<<"$msg" || fail "unexpected message: $msg"

# The same shard twice: duplicated runs.
if msg="$("$bin" merge "$tmp/shard0" "$tmp/shard0" "$tmp/shard1" "$tmp/shard2" --out "$tmp/m4" 2>&1)"; then
  fail "merge with a duplicated shard succeeded"
fi
grep -q "recorded twice" <<<"$msg" || fail "unexpected message: $msg"

# A shard of another config.
sed 's/repeats: 3/repeats: 2/' "$tmp/s.yaml" > "$tmp/other.yaml"
"$bin" sweep "$tmp/other.yaml" --shard 0/3 --out "$tmp/other0" --quiet 2>/dev/null
if msg="$("$bin" merge "$tmp/shard0" "$tmp/other0" --out "$tmp/m5" 2>&1)"; then
  fail "merge across configs succeeded"
fi
grep -q "different sweep expansion" <<<"$msg" || fail "unexpected message: $msg"
echo "sweep_merge_test: OK: $total runs in 3 shards merged; missing shards named, duplicated and foreign shards refused"
