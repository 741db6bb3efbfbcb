#!/usr/bin/env bash
# scripts/setup-deps.sh with fake dpkg-query/apt-get/sudo/id on PATH: installs exactly the
# missing packages (through sudo when not root), and does nothing, not even apt-get update, when
# all are present.  $1 = mapfbench binary (unused).
set -euo pipefail
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "setup_deps.sh: $*" >&2; exit 1; }
fake="$tmp/bin"
mkdir -p "$fake"
log="$tmp/log"
: >"$log"

# dpkg-query reports every package installed except those listed in $tmp/missing.
cat >"$fake/dpkg-query" <<EOF2
#!/usr/bin/env bash
pkg="\${@: -1}"
if grep -qx "\$pkg" "$tmp/missing" 2>/dev/null; then
  echo "dpkg-query: no packages found matching \$pkg" >&2
  exit 1
fi
printf 'install ok installed'
EOF2
cat >"$fake/apt-get" <<EOF2
#!/usr/bin/env bash
echo "apt-get \$*" >>"$log"
EOF2
cat >"$fake/sudo" <<EOF2
#!/usr/bin/env bash
echo "sudo" >>"$log"
exec "\$@"
EOF2
cat >"$fake/id" <<EOF2
#!/usr/bin/env bash
echo "\${FAKE_UID:-0}"
EOF2
chmod +x "$fake"/*
export PATH="$fake:$PATH"

# All present: no apt-get at all.
: >"$tmp/missing"
out="$(bash scripts/setup-deps.sh)"
[[ "$out" == "setup-deps: all 21 packages present" ]] || fail "unexpected: $out"
[[ ! -s "$log" ]] || fail "apt-get ran although nothing was missing: $(cat "$log")"

# Two missing, as root: update, then install exactly those two.
printf 'libfmt-dev\nclang-format\n' >"$tmp/missing"
FAKE_UID=0 bash scripts/setup-deps.sh >/dev/null
[[ "$(cat "$log")" == $'apt-get update\napt-get install -y --no-install-recommends libfmt-dev clang-format' ]] ||
  fail "root install: $(cat "$log")"

# Not root: the same through sudo.
: >"$log"
FAKE_UID=1000 bash scripts/setup-deps.sh >/dev/null
[[ "$(cat "$log")" == $'sudo\napt-get update\nsudo\napt-get install -y --no-install-recommends libfmt-dev clang-format' ]] ||
  fail "sudo install: $(cat "$log")"

# --check only reports.
: >"$log"
set +e
out="$(bash scripts/setup-deps.sh --check)"
rc=$?
set -e
[[ $rc -eq 1 && "$out" == "setup-deps: missing: libfmt-dev clang-format" && ! -s "$log" ]] ||
  fail "--check: rc=$rc out=$out log=$(cat "$log")"
# --with-browser adds chromium (the replay page's browser test), and only that.
printf 'chromium\n' >"$tmp/missing"
: >"$log"
FAKE_UID=0 bash scripts/setup-deps.sh --with-browser >/dev/null
[[ "$(cat "$log")" == $'apt-get update\napt-get install -y --no-install-recommends chromium' ]] ||
  fail "--with-browser: $(cat "$log")"
: >"$log"
out="$(bash scripts/setup-deps.sh)"
[[ "$out" == "setup-deps: all 21 packages present" && ! -s "$log" ]] ||
  fail "chromium is not needed without --with-browser: $out $(cat "$log")"
# --fuzz adds clang and the libFuzzer runtime to the list.
printf 'libclang-rt-dev\n' >"$tmp/missing"
: >"$log"
out="$(bash scripts/setup-deps.sh)"
[[ "$out" == "setup-deps: all 21 packages present" && ! -s "$log" ]] || fail "without --fuzz: $out"
FAKE_UID=0 bash scripts/setup-deps.sh --fuzz >/dev/null
[[ "$(cat "$log")" == $'apt-get update\napt-get install -y --no-install-recommends libclang-rt-dev' ]] ||
  fail "--fuzz install: $(cat "$log")"
echo "setup_deps: ok"
