#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then tests/consumer (a project of its own) is
# configured against that prefix alone, built, and run: its planner and the built-in ones go
# through the installed harness. Also checks what the prefix holds and that an incompatible
# version request fails.
#   tests/consumer/consumer_test.sh BUILD_DIR   (run from the source tree, as ctest does)
set -euo pipefail
build="$(cd "${1:?usage: $0 BUILD_DIR}" && pwd)"
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
prefix="$tmp/prefix"

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install failed"; }
for f in bin/mapfbench bin/mapfbench-slurm-sweep include/mapfbench/planner.hpp include/mapfbench/registry.hpp \
         include/mapfbench/harness/run.hpp include/mapfbench/harness/sweep_runner.hpp \
         lib/libmapfbench_framework.a lib/libmapfbench_harness.a \
         lib/cmake/mapfbench/mapfbenchConfig.cmake lib/cmake/mapfbench/mapfbenchConfigVersion.cmake \
         lib/cmake/mapfbench/mapfbenchTargets.cmake; do
  [[ -e "$prefix/$f" ]] || fail "the install prefix has no $f"
done
objects="$(find "$prefix/lib/mapfbench/objects" -name '*.o' | wc -l)"
[[ "$objects" -gt 0 ]] || fail "no component object files installed"
"$prefix/bin/mapfbench" list >"$tmp/list.txt" || fail "the installed mapfbench does not run"
grep -q '^  pibt ' "$tmp/list.txt" || fail "the installed mapfbench does not list pibt"

# Only the prefix: no package registry, no source tree on any path. The build type is the
# installed one's (a sanitizer build installs RelWithDebInfo objects).
build_type="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")"
common=(-DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
        -DCMAKE_BUILD_TYPE="${build_type:-Release}")
cmake -S "$src/tests/consumer" -B "$tmp/consumer" "${common[@]}" >"$tmp/configure.log" ||
  { cat "$tmp/configure.log"; fail "configuring the consumer against the prefix failed"; }
if grep -rq -- "$src" "$tmp/consumer/CMakeFiles/consumer.dir/flags.make" "$tmp/consumer/CMakeFiles/consumer.dir/link.txt"; then
  fail "the consumer's compile or link line names the source tree: the package is not self-contained"
fi
cmake --build "$tmp/consumer" -j2 >"$tmp/build.log" || { cat "$tmp/build.log"; fail "building the consumer failed"; }
"$tmp/consumer/consumer" "$src/tests/data" || fail "the consumer's checks failed (above)"

if cmake -S "$src/tests/consumer" -B "$tmp/too-new" "${common[@]}" -DMAPFBENCH_WANTED_VERSION=1.0 \
     >"$tmp/too-new.log" 2>&1; then
  fail "find_package(mapfbench 1.0) accepted the 0.x install"
fi
grep -q "version" "$tmp/too-new.log" || fail "the version refusal does not mention the version: $(cat "$tmp/too-new.log")"
echo "consumer_test: OK: installed into a prefix ($objects component objects), consumer built and ran its planner and pibt"
