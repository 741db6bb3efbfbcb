#!/usr/bin/env bash
# Installs the Debian packages mapfbench needs that are missing, and nothing else. Idempotent:
# when every package is present it does nothing at all (no apt-get update). Runs apt-get
# directly as root, through sudo otherwise.
#   scripts/setup-deps.sh                 install what is missing
#   scripts/setup-deps.sh --check         only report; exit 1 if something is missing
#   scripts/setup-deps.sh --with-browser  also chromium, for the replay page's browser test
#   scripts/setup-deps.sh --fuzz          also clang and its libFuzzer runtime (tests/fuzz/)
set -euo pipefail

packages=(build-essential cmake libfmt-dev libcli11-dev libyaml-cpp-dev libtbb-dev
          libbenchmark-dev libgtest-dev nlohmann-json3-dev zlib1g-dev python3-matplotlib
          python3-numpy clang-format
          # the Python bindings, the analysis on pandas, and `pip install .` into a venv
          pybind11-dev python3-pybind11 python3-dev python3-pandas python3-scipy
          python3-setuptools python3-wheel python3-venv)

check_only=0
for arg in "$@"; do
  case "$arg" in
    --check) check_only=1 ;;
    --with-browser) packages+=(chromium) ;;
    --fuzz) packages+=(clang libclang-rt-dev) ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "setup-deps: unknown option '$arg' (see --help)" >&2; exit 2 ;;
  esac
done

if ! command -v dpkg-query >/dev/null; then
  echo "setup-deps: not a Debian-based system (no dpkg-query); install these yourself: ${packages[*]}" >&2
  exit 1
fi

missing=()
for p in "${packages[@]}"; do
  # "install ok installed" is the only state in which a package's files are really there.
  if [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]]; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup-deps: missing: ${missing[*]}"
[[ $check_only -eq 1 ]] && exit 1

if [[ $(id -u) -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null; then
  as_root=(sudo)
else
  echo "setup-deps: not root and no sudo; run as root: apt-get install ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update
"${as_root[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
echo "setup-deps: installed ${missing[*]}"
