#!/usr/bin/env bash
# data/fetch-benchmark.sh against a local "site": zips in a temp folder, served by file:// and
# by a python http.server bound to 127.0.0.1; checksum mismatches, missing archives and bad
# usage give clear errors. With the shared benchmark present, the committed checksum list is
# also checked against the real files.  $1 = mapfbench binary.
set -euo pipefail
bin="$1"
py="${MAPFBENCH_PYTHON:-python3}"  # ctest passes the interpreter CMake found (stdlib is enough)
fetch=data/fetch-benchmark.sh
tmp="$(mktemp -d)"
server_pid=""
cleanup() {
  [[ -n "$server_pid" ]] && kill "$server_pid" 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "fetch_benchmark.sh: $*" >&2; exit 1; }
run() {  # CODE CMD...
  local code="$1"
  shift
  set +e
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  set -e
  [[ $rc -eq $code ]] || { cat "$tmp/out" "$tmp/err" >&2; fail "expected exit $code, got $rc: $*"; }
}
# zip ARCHIVE PREFIX FILES...: members named PREFIX/basename ("" = flat), as the site's zips are.
make_zip() {
  "$py" - "$@" <<'PY'
import os, sys, zipfile
archive, prefix, files = sys.argv[1], sys.argv[2], sys.argv[3:]
with zipfile.ZipFile(archive, "w") as z:
    for f in files:
        z.write(f, os.path.join(prefix, os.path.basename(f)) if prefix else os.path.basename(f))
PY
}

# --- a fake benchmark: two generated maps with scenarios, and their checksum list ---------------
src="$tmp/src"
mkdir -p "$src"
"$bin" generate map random --width 8 --height 8 --obstacles 0.1 --seed 1 --output "$src/fake-a.map" >/dev/null
"$bin" generate map random --width 9 --height 7 --obstacles 0.1 --seed 2 --output "$src/fake-b.map" >/dev/null
for m in fake-a fake-b; do
  for k in 1 2; do
    "$bin" generate scen --map "$src/$m.map" --agents 5 --seed $k --output "$src/$m-random-$k.scen" >/dev/null
  done
  "$bin" generate scen --map "$src/$m.map" --agents 5 --seed 9 --output "$src/$m-even-1.scen" >/dev/null
done
sums="$tmp/sums"
{
  echo "# test list"
  for m in fake-a fake-b; do
    echo "$(sha256sum <"$src/$m.map" | cut -d' ' -f1)  maps/$m.map"
    for k in 1 2; do echo "$(sha256sum <"$src/$m-random-$k.scen" | cut -d' ' -f1)  scen/$m-random-$k.scen"; done
    echo "$(sha256sum <"$src/$m-even-1.scen" | cut -d' ' -f1)  scen-even/$m-even-1.scen"
  done
} >"$sums"
site="$tmp/site"
mkdir -p "$site"
make_zip "$site/mapf-map.zip" "" "$src"/*.map
make_zip "$site/mapf-scen-random.zip" scen-random "$src"/*-random-*.scen
make_zip "$site/mapf-scen-even.zip" scen-even "$src"/*-even-*.scen

# --- everything, from a file:// URL --------------------------------------------------------------
d="$tmp/d1"
run 0 "$fetch" --base-url "file://$site" --dest "$d" --checksums "$sums"
[[ "$(tail -1 "$tmp/out")" == "fetch-benchmark: 6 files verified in $d (6 installed, 0 already present)" ]] ||
  fail "unexpected summary: $(tail -1 "$tmp/out")"
cmp "$d/maps/fake-a.map" "$src/fake-a.map"
cmp "$d/scen/fake-b-random-2.scen" "$src/fake-b-random-2.scen"
[[ ! -e "$d/scen-even" ]] || fail "even scenarios installed without being asked for"
# Already there: nothing is downloaded (the URL is unreachable on purpose).
run 0 "$fetch" --base-url "file://$tmp/nowhere" --dest "$d" --checksums "$sums"
[[ "$(cat "$tmp/out")" == "fetch-benchmark: all 6 files present and verified in $d" ]] ||
  fail "unexpected: $(cat "$tmp/out")"
# All kinds adds the even ones; a damaged installed file is replaced.
echo "junk" >>"$d/maps/fake-a.map"
run 0 "$fetch" --base-url "file://$site" --dest "$d" --checksums "$sums" --scen all
[[ "$(tail -1 "$tmp/out")" == "fetch-benchmark: 8 files verified in $d (3 installed, 5 already present)" ]] ||
  fail "unexpected summary: $(tail -1 "$tmp/out")"
cmp "$d/maps/fake-a.map" "$src/fake-a.map"
cmp "$d/scen-even/fake-b-even-1.scen" "$src/fake-b-even-1.scen"

# --- selected maps, and maps taken from a config ------------------------------------------------
d="$tmp/d2"
run 0 "$fetch" --base-url "file://$site" --dest "$d" --checksums "$sums" --maps fake-b --scen none
[[ "$(cd "$d" && find . -type f | sort)" == "./maps/fake-b.map" ]] || fail "--maps fake-b --scen none installed more"
d="$tmp/d3"
printf 'maps:\n  - name: fake-a\n    scen: fake-a-even-1.scen\nagents: [2, 4]\n' >"$tmp/config.yaml"
run 0 "$fetch" --base-url "file://$site" --dest "$d" --checksums "$sums" --config "$tmp/config.yaml"
[[ "$(cd "$d" && find . -type f | sort | tr '\n' ' ')" == "./maps/fake-a.map ./scen-even/fake-a-even-1.scen ./scen/fake-a-random-1.scen ./scen/fake-a-random-2.scen " ]] ||
  fail "--config installed: $(cd "$d" && find . -type f | sort | tr '\n' ' ')"

# --- maps and scenarios without a pinned checksum -------------------------------------------------
# fake-c is in the site's zips but not in the list; fake-a gains a third random scenario that
# only --unpinned installs.
"$bin" generate map random --width 7 --height 7 --obstacles 0.1 --seed 3 --output "$src/fake-c.map" >/dev/null
for k in 1 2 3; do
  "$bin" generate scen --map "$src/fake-c.map" --agents 4 --seed $k --output "$src/fake-c-random-$k.scen" >/dev/null
done
"$bin" generate scen --map "$src/fake-a.map" --agents 5 --seed 3 --output "$src/fake-a-random-3.scen" >/dev/null
site2="$tmp/site2"
mkdir -p "$site2"
make_zip "$site2/mapf-map.zip" "" "$src"/*.map
make_zip "$site2/mapf-scen-random.zip" scen-random "$src"/*-random-*.scen
d="$tmp/d8"
run 0 "$fetch" --base-url "file://$site2" --dest "$d" --checksums "$sums" --maps fake-c,fake-a
[[ "$(head -1 "$tmp/err")" == "fetch-benchmark: warning: no checksum is pinned for map 'fake-c' (not one of the 33 maps MovingAI lists); its files are installed unverified" ]] ||
  fail "no unpinned warning: $(cat "$tmp/err")"
[[ "$(tail -1 "$tmp/out")" == "fetch-benchmark: 3 files verified in $d (3 installed, 0 already present); 4 installed unverified (no pinned checksum)" ]] ||
  fail "unexpected summary: $(tail -1 "$tmp/out")"
cmp "$d/maps/fake-c.map" "$src/fake-c.map"
cmp "$d/scen/fake-c-random-3.scen" "$src/fake-c-random-3.scen"
[[ ! -e "$d/scen/fake-a-random-3.scen" ]] || fail "an unpinned scenario of a pinned map was installed without --unpinned"
run 0 "$fetch" --base-url "file://$site2" --dest "$d" --checksums "$sums" --maps fake-a --unpinned
[[ "$(tail -1 "$tmp/out")" == "fetch-benchmark: 3 files verified in $d (0 installed, 3 already present); 1 installed unverified (no pinned checksum)" ]] ||
  fail "unexpected --unpinned summary: $(tail -1 "$tmp/out")"
cmp "$d/scen/fake-a-random-3.scen" "$src/fake-a-random-3.scen"
# Present unpinned files are not fetched again once the map's scenario set is complete (MovingAI
# ships 25 per kind; the fake ones only 3, so fake up the rest).
for k in $(seq 4 25); do cp "$src/fake-c-random-1.scen" "$d/scen/fake-c-random-$k.scen"; done
run 0 "$fetch" --base-url "file://$tmp/nowhere" --dest "$d" --checksums "$sums" --maps fake-c
[[ "$(tail -1 "$tmp/out")" == "fetch-benchmark: all 26 files present in $d (0 verified, 26 unverified: no pinned checksum)" ]] ||
  fail "unexpected: $(cat "$tmp/out")"
rm -f "$src"/fake-c* "$src/fake-a-random-3.scen"

# --- over HTTP, from a server bound to 127.0.0.1 only ---------------------------------------------
"$py" - "$site" "$tmp/port" <<'PY' &
import functools, http.server, sys
class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass
handler = functools.partial(Quiet, directory=sys.argv[1])
server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
open(sys.argv[2] + ".tmp", "w").write(str(server.server_address[1]))
import os; os.rename(sys.argv[2] + ".tmp", sys.argv[2])
server.serve_forever()
PY
server_pid=$!
for _ in $(seq 100); do [[ -s "$tmp/port" ]] && break; sleep 0.1; done
[[ -s "$tmp/port" ]] || fail "the local http server did not start"
d="$tmp/d4"
run 0 "$fetch" --base-url "http://127.0.0.1:$(cat "$tmp/port")/" --dest "$d" --checksums "$sums" --maps fake-a
cmp "$d/scen/fake-a-random-1.scen" "$src/fake-a-random-1.scen"
kill "$server_pid"
server_pid=""

# --- errors ---------------------------------------------------------------------------------------
bad="$tmp/bad"
mkdir -p "$bad" "$tmp/badsrc"
cp "$site"/*.zip "$bad/"
cp "$src/fake-a.map" "$src/fake-b.map" "$tmp/badsrc/"
sed -i '5s/^./@/; 5s/^@@/../' "$tmp/badsrc/fake-b.map"
cmp -s "$tmp/badsrc/fake-b.map" "$src/fake-b.map" && fail "corruption did not change the file"
make_zip "$bad/mapf-map.zip" "" "$tmp/badsrc"/*.map
d="$tmp/d5"
run 1 "$fetch" --base-url "file://$bad" --dest "$d" --checksums "$sums" --scen none
want="$(grep ' maps/fake-b.map$' "$sums" | cut -d' ' -f1)"
got="$(sha256sum <"$tmp/badsrc/fake-b.map" | cut -d' ' -f1)"
[[ "$(head -1 "$tmp/err")" == "fetch-benchmark: checksum mismatch for maps/fake-b.map (from file://$bad/mapf-map.zip): expected $want, got $got; not installed" ]] ||
  fail "unexpected mismatch message: $(cat "$tmp/err")"
[[ "$(tail -1 "$tmp/err")" == "fetch-benchmark: 1 problem(s); 1 of 2 files verified in $d" ]] ||
  fail "unexpected summary: $(tail -1 "$tmp/err")"
[[ -f "$d/maps/fake-a.map" && ! -e "$d/maps/fake-b.map" ]] || fail "a bad file was installed"

rm "$bad/mapf-scen-random.zip"
run 1 "$fetch" --base-url "file://$bad" --dest "$tmp/d6" --checksums "$sums" --maps fake-a
grep -qx "fetch-benchmark: cannot download file://$bad/mapf-scen-random.zip" "$tmp/err" ||
  fail "missing archive not reported: $(cat "$tmp/err")"
run 2 "$fetch" --scen sometimes --checksums "$sums"
[[ "$(cat "$tmp/err")" == "fetch-benchmark: --scen must be random, even, all or none" ]] || fail "$(cat "$tmp/err")"
# A map with no pinned checksum is fetched with a warning; when the site has none, that fails.
run 1 "$fetch" --base-url "file://$bad" --maps fake-c --checksums "$sums" --dest "$tmp/d7" --scen none
[[ "$(head -1 "$tmp/err")" == "fetch-benchmark: warning: no checksum is pinned for map 'fake-c' (not one of the 33 maps MovingAI lists); its files are installed unverified" ]] ||
  fail "$(cat "$tmp/err")"
grep -qx "fetch-benchmark: mapf-map.zip has no fake-c.map" "$tmp/err" || fail "$(cat "$tmp/err")"
run 2 "$fetch" --maps '../etc' --checksums "$sums" --dest "$tmp/d7"
[[ "$(cat "$tmp/err")" == "fetch-benchmark: bad map name '../etc'" ]] || fail "$(cat "$tmp/err")"
run 2 "$fetch" --frobnicate
run 0 "$fetch" --help

# --- the committed checksum list matches the real benchmark files -------------------------------
bench="${MAPF_BENCH_DIR:-../shared/mapf-bench}"
if [[ -f "$bench/maps/random-32-32-10.map" ]]; then
  real="$tmp/real"
  mkdir -p "$real"
  make_zip "$real/mapf-map.zip" "" "$bench"/maps/*.map
  make_zip "$real/mapf-scen-random.zip" scen-random "$bench"/scen/*.scen
  make_zip "$real/mapf-scen-even.zip" scen-even "$bench"/scen-even/*.scen
  run 0 "$fetch" --base-url "file://$real" --dest "$tmp/realdest" --scen all
  [[ "$(tail -1 "$tmp/out")" == "fetch-benchmark: 450 files verified in $tmp/realdest (450 installed, 0 already present)" ]] ||
    fail "real benchmark: $(tail -1 "$tmp/out")"
else
  echo "fetch_benchmark.sh: no benchmark at $bench; skipping the check of data/mapf-bench.sha256"
fi
echo "fetch_benchmark: ok"
