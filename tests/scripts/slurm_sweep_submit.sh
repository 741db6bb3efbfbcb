#!/usr/bin/env bash
# scripts/slurm-sweep.sh submit against a recording stub sbatch (no Slurm needed): the array and
# merge command lines (cpus from the config's threads, --exclusive and --mem only on the array,
# the merge's own resources, afterany on the array's id), job ids in the multi-cluster "ID;NAME"
# form, the default SHARDS, and clear refusals. The real cluster path: tests/slurm/.
#   tests/scripts/slurm_sweep_submit.sh PATH/TO/mapfbench   (run from the source tree)
set -euo pipefail
bin="$(realpath "${1:?usage: $0 PATH/TO/mapfbench}")"
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

mkdir -p "$tmp/stub"
cat >"$tmp/stub/sbatch" <<'EOF'
#!/usr/bin/env bash
# Records each call on one line; answers like a multi-cluster site (ID;CLUSTER), or with the
# answer in $STUB_ANSWER.
n=1
[[ -f "$STUB_LOG" ]] && n=$(( $(wc -l <"$STUB_LOG") + 1 ))
echo "$*" >>"$STUB_LOG"
echo "${STUB_ANSWER:-$((4240 + n));alpha}"
EOF
chmod +x "$tmp/stub/sbatch"
export PATH="$tmp/stub:$PATH" STUB_LOG="$tmp/sbatch.log"

cd "$tmp"
CONFIG="$src/configs/nightly.yaml" OUT=out MAPFBENCH="$bin" EXCLUSIVE=1 MEM=3G PARTITION=short \
  MERGE_MEM=1G bash "$src/scripts/slurm-sweep.sh" submit >"$tmp/submit.log"
array="$(sed -n 1p "$tmp/sbatch.log")"
merge="$(sed -n 2p "$tmp/sbatch.log")"
for want in "--array=0-1" "--cpus-per-task=2" "--exclusive" "--mem=3G" "--partition=short" \
            "--output=$tmp/out/slurm/task-%A_%a.out" "$src/scripts/slurm-sweep.sh task $tmp/out"; do
  [[ " $array " == *" $want"* ]] || fail "the array command lacks '$want': $array"
done
for want in "--cpus-per-task=1" "--mem=1G" "--time=01:00:00" "--partition=short" \
            "--dependency=afterany:4241" "$src/scripts/slurm-sweep.sh merge $tmp/out"; do
  [[ " $merge " == *" $want"* ]] || fail "the merge command lacks '$want': $merge"
done
for unwanted in "--exclusive" "--mem=3G" "--array"; do
  [[ " $merge " != *" $unwanted"* ]] || fail "the merge inherits '$unwanted': $merge"
done
[[ "$(cat "$tmp/out/slurm/jobs")" == "4241 4242 0-1" ]] || fail "job ids read as: $(cat "$tmp/out/slurm/jobs")"
grep -q "96 runs in 96 units" "$tmp/submit.log" || fail "no run count: $(cat "$tmp/submit.log")"
grep -q "2 shards of 48..48 runs" "$tmp/submit.log" || fail "no shard sizes: $(cat "$tmp/submit.log")"
grep -q "CPU-hours" "$tmp/submit.log" || fail "no CPU-hour estimate: $(cat "$tmp/submit.log")"
# Everything a task needs, absolute.
grep -qx "CONFIG=$src/configs/nightly.yaml" "$tmp/out/slurm/sweep.env" || fail "CONFIG not absolute in sweep.env"
grep -qx "MAPFBENCH=$bin" "$tmp/out/slurm/sweep.env" || fail "MAPFBENCH not absolute in sweep.env"

# A second submit into the same OUT is refused; so is an answer that holds no job id.
if msg="$(CONFIG="$src/configs/nightly.yaml" OUT=out MAPFBENCH="$bin" bash "$src/scripts/slurm-sweep.sh" submit 2>&1)"; then
  fail "a second submit into the same OUT succeeded"
fi
grep -q "already holds a submitted sweep" <<<"$msg" || fail "unexpected message: $msg"
if msg="$(STUB_ANSWER="Submitted batch job" CONFIG="$src/configs/nightly.yaml" OUT=out2 MAPFBENCH="$bin" \
          bash "$src/scripts/slurm-sweep.sh" submit 2>&1)"; then
  fail "submit accepted an sbatch answer without a job id"
fi
grep -q "cannot read a job id from sbatch's answer 'Submitted batch job'" <<<"$msg" || fail "unexpected message: $msg"
if msg="$(CONFIG=no-such.yaml MAPFBENCH="$bin" bash "$src/scripts/slurm-sweep.sh" submit 2>&1)"; then
  fail "submit accepted a missing config"
fi
grep -q "cannot read CONFIG=no-such.yaml" <<<"$msg" || fail "unexpected message: $msg"
echo "slurm_sweep_submit: OK: array and merge command lines, ID;CLUSTER job ids, refusals"
