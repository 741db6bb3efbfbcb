#!/usr/bin/env bash
# A sweep whose disk fills up while it writes results: it stops with a clear error (exit 2), the
# results file keeps exactly the records it had written, whole, and --resume once there is room
# again loses none of them. The disk is a small tmpfs, so this needs root (mount); elsewhere it
# is skipped (exit 77, which ctest reports as skipped).
#   tests/scripts/sweep_disk_full_test.sh PATH/TO/mapfbench   (run from the source tree)
set -euo pipefail
bin="${1:?usage: $0 PATH/TO/mapfbench}"
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tmp="$(mktemp -d)"
disk="$tmp/disk"
mkdir -p "$disk"
cleanup() { umount "$disk" 2>/dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "sweep_disk_full_test: FAIL: $*" >&2; exit 1; }
py="${MAPFBENCH_PYTHON:-python3}"

cat > "$tmp/full.yaml" <<YAML
maps: [$src/data/maps/random-32-32-10-seed1.map]
scenarios: {files: '$src/data/scen/{map}-random-*.scen'}
agents: [10, 20]
repeats: 40
time_limit_s: 5
planners: [{planner: pibt}]
YAML

# How much the sweep writes before its first result, measured on an ordinary folder: the disk
# gets that plus room for a few records only.
"$bin" sweep "$tmp/full.yaml" --out "$tmp/probe" --quiet 2>/dev/null
head_bytes=$(( $(stat -c %s "$tmp/probe/plan.jsonl") + $(stat -c %s "$tmp/probe/config.resolved.yaml") ))
size_kb=$(( (head_bytes + 16384) / 1024 ))
if [[ $(id -u) -ne 0 ]] || ! mount -t tmpfs -o "size=${size_kb}k" tmpfs "$disk" 2>/dev/null; then
  echo "sweep_disk_full_test: skipped: cannot mount a small tmpfs here (needs root)"
  exit 77
fi
out="$disk/out"
planned="$(wc -l <"$tmp/probe/plan.jsonl")"

set +e
"$bin" sweep "$tmp/full.yaml" --out "$out" --quiet 2>"$tmp/err"
rc=$?
set -e
msg="$(cat "$tmp/err")"
[[ $rc -eq 2 ]] || fail "a sweep on a full disk exited $rc: $msg"
kept="$(wc -l <"$out/results.jsonl")"
[[ "$msg" == "error: $out/results.jsonl: write failed: No space left on device; $kept complete records are kept (resume with --resume once there is room)" ]] ||
  fail "unexpected message: $msg"
(( kept > 0 && kept < planned )) || fail "$kept of $planned records before the disk was full"
cp "$out/results.jsonl" "$tmp/kept.jsonl"

# Still full: a resume cannot even write its snapshot, says so, and changes nothing.
set +e
"$bin" sweep "$tmp/full.yaml" --out "$out" --quiet --resume 2>"$tmp/err2"
rc=$?
set -e
[[ $rc -eq 2 ]] || fail "a resume on a full disk exited $rc"
cmp -s "$out/results.jsonl" "$tmp/kept.jsonl" || fail "a failed resume changed the results"

# Room again: the resume keeps every record written before, byte for byte, and finishes.
mount -o remount,size=8m "$disk"
"$bin" sweep "$tmp/full.yaml" --out "$out" --quiet --resume 2>"$tmp/err3" ||
  fail "the resume failed: $(cat "$tmp/err3")"
cmp -s -n "$(stat -c %s "$tmp/kept.jsonl")" "$out/results.jsonl" "$tmp/kept.jsonl" ||
  fail "the resume changed records written before the disk was full"
"$py" - "$out" "$planned" <<'PY'
import json, sys
out, planned = sys.argv[1], int(sys.argv[2])
ids = [json.loads(l)["run_id"] for l in open(out + "/results.jsonl")]
assert len(ids) == len(set(ids)) == planned, (len(ids), len(set(ids)), planned)
PY
echo "sweep_disk_full_test: OK: stopped after $kept of $planned records ('$(sed 's/^error: //' "$tmp/err2" | cut -c1-60)...' on a resume while full); the resume kept all $kept and finished"
