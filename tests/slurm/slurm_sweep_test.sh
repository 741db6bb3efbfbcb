#!/usr/bin/env bash
# scripts/slurm-sweep.sh against a real Slurm (a one-node cluster of scripts/slurm-local.sh, its
# own, torn down at the end): configs/nightly.yaml as 4 shards must merge to exactly what one
# local process records, run by run (analysis/compare.py); an array task cancelled mid-run must
# make the merge job fail at once naming the missing shard, and `resubmit` must rerun only that
# shard and complete the merge.
#   tests/slurm/slurm_sweep_test.sh PATH/TO/mapfbench
# Exit 77 (ctest: skipped) only when Slurm cannot be installed here; with MAPFBENCH_REQUIRE_SLURM=1
# (CI, which installs it) that is a failure too.
set -euo pipefail
bin="$(cd "$(dirname "${1:?usage: $0 PATH/TO/mapfbench}")" && pwd)/$(basename "$1")"
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
python="${MAPFBENCH_PYTHON:-python3}"  # ctest passes the interpreter CMake found
tmp="$(mktemp -d)"
export MAPFBENCH_SLURM_DIR="$tmp/cluster"
local_sh="$src/scripts/slurm-local.sh"
sweep_sh="$src/scripts/slurm-sweep.sh"
config="$src/configs/nightly.yaml"
shards=4
start=$SECONDS
cleanup() {
  bash "$local_sh" down >/dev/null 2>&1 || true
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$MAPFBENCH_SLURM_DIR"/log/slurmctld.log "$MAPFBENCH_SLURM_DIR"/log/slurmd.log; do
    [[ -r "$f" ]] && { echo "--- tail of $f" >&2; tail -5 "$f" >&2; }
  done
  exit 1
}
say() { echo "[$((SECONDS - start)) s] $*"; }

# A free port pair of its own, so a developer's cluster or a parallel test run is left alone.
port_busy() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
for ((p = 16831; p < 16931; p += 2)); do
  port_busy "$p" || port_busy "$((p + 1))" || break
done
export MAPFBENCH_SLURM_PORT="$p"

rc=0
bash "$local_sh" up || rc=$?
if [[ $rc -eq 3 ]]; then
  [[ "${MAPFBENCH_REQUIRE_SLURM:-0}" == 1 ]] && fail "Slurm cannot be installed here, and MAPFBENCH_REQUIRE_SLURM=1"
  echo "SKIPPED: Slurm cannot be installed here (slurm-local.sh up exit 3, message above)"
  exit 77
fi
[[ $rc -eq 0 ]] || fail "scripts/slurm-local.sh up failed (exit $rc)"
eval "$(bash "$local_sh" env)"
say "local Slurm up: $(sinfo -h -o '%P %D %T %c CPUs')"

# The jobs' state once they have left the queue (no accounting here: scontrol remembers ended
# jobs for MinJobAge seconds).
job_state() { scontrol -o show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1; }
wait_gone() {  # job-id timeout-s
  local t0=$SECONDS
  while [[ -n "$(squeue -h -j "$1" -o %i 2>/dev/null)" ]]; do
    (( SECONDS - t0 < $2 )) || { squeue >&2; fail "job $1 still queued or running after $2 s"; }
    sleep 0.5
  done
}
jobs_line() { sed -n "${2}p" "$1/slurm/jobs"; }  # out-dir line-number -> "ARRAY MERGE SPEC"

say "local single-process reference run of $(basename "$config")"
"$bin" sweep "$config" --out "$tmp/local" --quiet
runs="$(wc -l <"$tmp/local/results.jsonl")"

# Submitted from an unrelated folder with relative paths, and the jobs run in / (--chdir): every
# path must have been made absolute at submit.
mkdir -p "$tmp/elsewhere"
cd "$tmp/elsewhere"
rel_config="$(realpath --relative-to=. "$config")"
rel_bin="$(realpath --relative-to=. "$bin")"

say "case 1: submit $shards shards, wait for the merge"
CONFIG="$rel_config" OUT=sweep-a SHARDS=$shards MAPFBENCH="$rel_bin" SBATCH_ARGS="--chdir=/" \
  MERGE_SBATCH_ARGS="--chdir=/" bash "$sweep_sh" submit | tee "$tmp/submit-a.log"
out_a="$tmp/elsewhere/sweep-a"
read -r array_a merge_a spec_a <<<"$(jobs_line "$out_a" 1)"
[[ "$spec_a" == "0-$((shards - 1))" ]] || fail "array spec '$spec_a', expected 0-$((shards - 1))"
grep -q -- "--cpus-per-task=2" "$tmp/submit-a.log" || fail "nightly.yaml's largest threads is 2; submit said otherwise"
grep -q "CPU-hours" "$tmp/submit-a.log" || fail "submit printed no CPU-hour estimate"
scontrol -o show job "$merge_a" | grep -q "Dependency=afterany:${array_a}" ||
  fail "the merge job does not depend afterany on the array: $(scontrol -o show job "$merge_a")"
wait_gone "$merge_a" 600
[[ "$(job_state "$merge_a")" == COMPLETED ]] || fail "merge job $merge_a ended $(job_state "$merge_a"): $(cat "$out_a"/slurm/merge-*.out)"
for ((i = 0; i < shards; i++)); do
  [[ "$(job_state "${array_a}_$i")" == COMPLETED ]] || fail "task ${array_a}_$i ended $(job_state "${array_a}_$i")"
done
say "jobs: array $array_a (tasks 0-$((shards - 1)) COMPLETED), merge $merge_a COMPLETED"
# Timing warnings are expected (another process, another load); deterministic fields must match.
"$python" "$src/analysis/compare.py" "$tmp/local" "$out_a/merged" >"$tmp/compare-a.log" ||
  { cat "$tmp/compare-a.log"; fail "the merged Slurm results differ from the local run"; }
grep -v '^WARNING' "$tmp/compare-a.log" | sed 's/^/  /' 
grep -q "compare: $runs runs in both, 0 only in OLD, 0 only in NEW; 0 errors" "$tmp/compare-a.log" ||
  fail "compare did not see all $runs runs on both sides"

say "case 2: submit again, cancel one array task mid-run"
CONFIG="$rel_config" OUT=sweep-b SHARDS=$shards MAPFBENCH="$rel_bin" SBATCH_ARGS="--chdir=/" \
  bash "$sweep_sh" submit >"$tmp/submit-b.log"
out_b="$tmp/elsewhere/sweep-b"
read -r array_b merge_b _ <<<"$(jobs_line "$out_b" 1)"
# A task that is running and has recorded some but not all of its runs. Tasks take the whole
# node here (2 threads, 2 CPUs), so they run one after another; a nightly shard lasts about a
# second, so the poll is a shell builtin, and if a task finishes before the cancel reaches it
# the next one is the victim.
victim=""
for ((k = 1; k < shards; k++)); do
  planned="$("$bin" sweep "$config" --shard "$k/$shards" --dry-run | tail -1 | cut -d' ' -f1)"
  results="$out_b/shard-$k/results.jsonl"
  t0=$SECONDS
  until [[ -s "$results" ]]; do
    (( SECONDS - t0 < 300 )) || fail "task ${array_b}_$k never recorded a run"
    sleep 0.01
  done
  scancel "${array_b}_$k" 2>/dev/null || true  # it may have just ended
  wait_gone "${array_b}_$k" 60
  have="$(wc -l <"$results")"
  if [[ "$have" -lt "$planned" ]]; then
    victim=$k
    break
  fi
  say "task ${array_b}_$k finished all $planned runs before the cancel reached it; trying the next"
done
[[ -n "$victim" ]] || fail "every task finished before it could be cancelled"
say "cancelled task ${array_b}_$victim mid-run, after $have of its $planned runs"
wait_gone "$merge_b" 600
state="$(job_state "$merge_b")"
[[ "$state" == FAILED ]] || fail "with a cancelled task the merge job ended $state, expected FAILED"
merge_log="$(cat "$out_b"/slurm/merge-"$merge_b".out)"
echo "$merge_log" | sed 's/^/  merge job: /'
grep -q "missing shards: $victim " <<<"$merge_log" || fail "the merge log does not name shard $victim as missing"
grep -q "shard $victim/$shards: $((planned - have)) of $planned runs missing" <<<"$merge_log" ||
  fail "the merge log does not count shard $victim's missing runs"
grep -q "resubmit" <<<"$merge_log" || fail "the merge log does not say how to resubmit"
[[ ! -e "$out_b/merged" ]] || fail "an incomplete sweep was merged"
if check="$(OUT="$out_b" bash "$sweep_sh" check 2>&1)"; then
  fail "slurm-sweep.sh check passed on an incomplete sweep"
fi
grep -q "incomplete shards: $victim$" <<<"$check" || fail "check did not name shard $victim: $check"

say "case 2: resubmit the missing shard only"
(cd / && OUT="$out_b" bash "$sweep_sh" resubmit) | tee "$tmp/resubmit.log"
read -r array_c merge_c spec_c <<<"$(jobs_line "$out_b" 2)"
[[ "$spec_c" == "$victim" ]] || fail "resubmitted shards '$spec_c', expected only $victim"
wait_gone "$merge_c" 600
[[ "$(job_state "$merge_c")" == COMPLETED ]] || fail "the merge after resubmitting ended $(job_state "$merge_c"): $(cat "$out_b/slurm/merge-$merge_c.out")"
grep -q " $have already recorded" "$out_b/slurm/task-${array_c}_$victim.out" ||
  fail "the resubmitted task did not resume the cancelled shard: $(cat "$out_b/slurm/task-${array_c}_$victim.out")"
say "jobs: array $array_c (task $victim COMPLETED), merge $merge_c COMPLETED"
"$python" "$src/analysis/compare.py" "$tmp/local" "$out_b/merged" >"$tmp/compare-b.log" ||
  { cat "$tmp/compare-b.log"; fail "the resubmitted and merged results differ from the local run"; }
grep -v '^WARNING' "$tmp/compare-b.log" | sed 's/^/  /' 
grep -q "compare: $runs runs in both, 0 only in OLD, 0 only in NEW; 0 errors" "$tmp/compare-b.log" ||
  fail "compare did not see all $runs runs on both sides after the resubmit"
OUT="$out_b" bash "$sweep_sh" check >/dev/null 2>&1 || fail "check fails on the completed sweep"

say "slurm_sweep_test: OK: $runs runs in $shards shards equal the local run; a cancelled shard was named and resubmitted alone"
