#!/usr/bin/env bash
# The demo, end to end on a fresh clone: dependencies, a Release build, the demo sweep
# (configs/demo.yaml: generated warehouse and random maps, FHHF at two horizons vs LaCAM* with
# the matched budget vs PIBT), then the paper's figures and tables from its results.
# Re-running it resumes the sweep: finished runs are kept, only missing ones run.
#   bash scripts/demo.sh            (env: DEMO_OUT=results/demo, DEMO_JOBS=1, BUILD_DIR=build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="${DEMO_OUT:-results/demo}"
jobs="${DEMO_JOBS:-1}"
build="${BUILD_DIR:-build}"

step() { printf '\n==> %s\n' "$*"; }

if [[ -f scripts/setup-deps.sh ]]; then
  step "dependencies (scripts/setup-deps.sh)"
  bash scripts/setup-deps.sh
fi

step "configure and build (Release) in $build/"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target mapfbench

step "sweep configs/demo.yaml -> $out (resumes if interrupted)"
# One run at a time by default, so the timings in the figures are not disturbed by each other.
"$build/mapfbench" sweep configs/demo.yaml --out "$out" --jobs "$jobs" --resume

step "figures and tables"
export MPLBACKEND=Agg
# The interpreter the configure step chose (one with matplotlib and numpy when there is one;
# -DPython3_EXECUTABLE=... on a configure of $build changes it).
py="$build/mapfbench-python"
[[ -x "$py" ]] || { echo "demo.sh: $py missing: CMake found no Python 3 (README, Python)" >&2; exit 1; }
"$py" analysis/figures.py "$out" --out "$out/figures"
"$py" analysis/tables.py "$out" --format both --out "$out/tables.md"

step "done"
echo "results:  $out/results.jsonl  (one JSON record per run, docs/result-schema.md)"
echo "config:   $out/config.resolved.yaml  (every default, git revision, machine, date)"
echo "figures:  $out/figures/  ($(ls "$out/figures" 2>/dev/null | grep -c . || true) files, PNG and PDF)"
echo "tables:   $out/tables.md  $out/tables.tex"
