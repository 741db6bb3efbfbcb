#!/usr/bin/env bash
# data/generate.sh regenerates exactly the maps and scenarios committed under data/ (the
# generators are deterministic), and `generate` validates its arguments.  $1 = mapfbench binary.
set -euo pipefail
bin="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

bash data/generate.sh --mapfbench "$bin" --dest "$tmp" >/dev/null
diff -r data/maps "$tmp/maps"
diff -r data/scen "$tmp/scen"

# The generated instances are valid inputs: every committed scenario loads at full size.
for scen in data/scen/*.scen; do
  name="$(basename "$scen")"
  map="data/maps/${name%-random-*}.map"
  agents=$(($(wc -l <"$scen") - 1))
  "$bin" solve --map "$map" --scen "$scen" --agents "$agents" --planner pibt --time-limit 0.001 \
    >/dev/null 2>"$tmp/err" || [[ $? -eq 1 ]] || { cat "$tmp/err"; exit 1; }
done

# Warehouse by name reproduces the MovingAI layout's size; explicit options override it.
out="$("$bin" generate map warehouse --name warehouse-10-20-10-2-1 --output "$tmp/w.map")"
[[ "$out" == "wrote $tmp/w.map: 161x63, 5699 free cells" ]] || { echo "unexpected: $out"; exit 1; }
"$bin" generate map warehouse --name warehouse-10-20-10-2-1 --shelf-rows 2 --output "$tmp/w2.map" >/dev/null
[[ "$(sed -n 2p "$tmp/w2.map")" == "height 9" ]]

# Same seed, same file; another seed, another file.
"$bin" generate map random --width 20 --height 10 --obstacles 0.2 --seed 4 --output "$tmp/a.map" >/dev/null
"$bin" generate map random --width 20 --height 10 --obstacles 0.2 --seed 4 --output "$tmp/b.map" >/dev/null
"$bin" generate map random --width 20 --height 10 --obstacles 0.2 --seed 5 --output "$tmp/c.map" >/dev/null
cmp -s "$tmp/a.map" "$tmp/b.map"
! cmp -s "$tmp/a.map" "$tmp/c.map"
[[ $(tail -n +5 "$tmp/a.map" | tr -cd '@' | wc -c) -eq 40 ]]
"$bin" generate scen --map "$tmp/a.map" --agents 10 --seed 1 --output "$tmp/a.scen" >/dev/null
[[ $(wc -l <"$tmp/a.scen") -eq 11 ]]
[[ "$(tail -n +2 "$tmp/a.scen" | cut -f2 | sort -u)" == "a.map" ]]

expect_error() {  # expected exit code, expected stderr line, command...
  local code="$1" msg="$2"
  shift 2
  set +e
  "$@" >/dev/null 2>"$tmp/err"
  local rc=$?
  set -e
  [[ $rc -eq $code ]] || { echo "expected exit $code, got $rc: $*"; cat "$tmp/err"; exit 1; }
  [[ "$(head -1 "$tmp/err")" == "$msg" ]] || { echo "expected '$msg', got:"; cat "$tmp/err"; exit 1; }
}
expect_error 2 "error: warehouse name 'warehouse-1-2': expected warehouse-<shelf_cols>-<shelf_rows>-<shelf_length>-<shelf_width>-<corridor> with positive integers, e.g. warehouse-10-20-10-2-1" \
  "$bin" generate map warehouse --name warehouse-1-2 --output "$tmp/x.map"
expect_error 2 "error: --obstacles: expects a float in [0, 1), got 1.5" \
  "$bin" generate map random --obstacles 1.5 --output "$tmp/x.map"
expect_error 2 "error: --shelf-rows: expects an int >= 1, got 0" \
  "$bin" generate map warehouse --shelf-rows 0 --output "$tmp/x.map"
expect_error 2 "error: --seed: expects an int >= 0, got -1" \
  "$bin" generate scen --map "$tmp/a.map" --agents 1 --seed -1 --output "$tmp/x.scen"
expect_error 2 "error: random scenario: 500 agents do not fit: the largest connected component of a.map has 159 cells" \
  "$bin" generate scen --map "$tmp/a.map" --agents 500 --output "$tmp/x.scen"
expect_error 2 "error: --output is required" "$bin" generate map random
echo "data_generate: ok"
