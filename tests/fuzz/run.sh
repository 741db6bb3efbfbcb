#!/usr/bin/env bash
# Runs the libFuzzer targets of a MAPFBENCH_FUZZ build from their corpus onward, and reports each
# target's executions. The corpus in the repository is only read: what a run finds goes to
# BUILD/fuzz-corpus/TARGET, a crash to BUILD/fuzz-artifacts/ (add the input to
# tests/fuzz/corpus/TARGET/ with the fix, so the replay test keeps it).
#   tests/fuzz/run.sh BUILD -runs=20000            (CI's smoke run: that many inputs per target)
#   tests/fuzz/run.sh BUILD -max_total_time=300    (five minutes per target)
#   tests/fuzz/run.sh BUILD -max_total_time=60 map scenario
# Build first: cmake -S . -B BUILD -DCMAKE_CXX_COMPILER=clang++ -DMAPFBENCH_FUZZ=ON
#              -DMAPFBENCH_BUILD_BENCH=OFF && cmake --build BUILD --target mapfbench_fuzzers
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:?usage: $0 BUILD -runs=N|-max_total_time=S [TARGET...]}"
limit="${2:?usage: $0 BUILD -runs=N|-max_total_time=S [TARGET...]}"
shift 2
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(map scenario lacam sweep_config)
build="$(cd "$build" && pwd)"
mkdir -p "$build/fuzz-artifacts"
failed=0
for t in "${targets[@]}"; do
  bin="$build/tests/fuzz/mapfbench_fuzz_$t"
  [[ -x "$bin" ]] || { echo "fuzz: $bin not built (configure with -DMAPFBENCH_FUZZ=ON)" >&2; exit 2; }
  work="$build/fuzz-corpus/$t"
  mkdir -p "$work"
  dict=()
  [[ -f "$here/$t.dict" ]] && dict=("-dict=$here/$t.dict")
  log="$build/fuzz-artifacts/$t.log"
  set +e
  # -rss_limit_mb: a reader that allocates past it on a small input is a bug, reported as one.
  "$bin" "$work" "$here/corpus/$t" "${dict[@]}" "$limit" -rss_limit_mb=2048 -timeout=20 \
    -max_len=8192 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t-" >"$log" 2>&1
  rc=$?
  set -e
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  secs="$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)"
  corpus="$(find "$work" -type f | wc -l)"
  if [[ $rc -eq 0 ]]; then
    echo "fuzz: $t: ${runs:-?} executions in ${secs:-?} s, no crash (working corpus $corpus inputs)"
  else
    echo "fuzz: $t: FAILED (exit $rc) after ${runs:-?} executions; see $log:" >&2
    grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -5 >&2 || true
    failed=1
  fi
done
exit "$failed"
