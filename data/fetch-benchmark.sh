#!/usr/bin/env bash
# Downloads the MovingAI MAPF benchmark maps and scenarios (Stern et al., SoCS 2019) that a run
# needs, and installs only files whose SHA-256 matches the committed list data/mapf-bench.sha256
# (30 of MovingAI's 33 maps: each map, its random scenarios and, for six of them, the even ones).
# Any other map name is accepted with a warning that no checksum is pinned for it: its map and
# scenario files are installed as the zips hold them, unverified.
# The site serves zips (mapf-map.zip, mapf-scen-random.zip, mapf-scen-even.zip); only the needed
# members are installed, laid out as maps/NAME.map, scen/NAME-random-K.scen,
# scen-even/NAME-even-K.scen, the layout mapfbench looks for (MAPF_BENCH_DIR).
#
#   data/fetch-benchmark.sh [options]
#     --base-url URL   where the zips are (default https://movingai.com/benchmarks/mapf;
#                      file:///some/dir works too, which is how the test serves a local folder)
#     --dest DIR       install folder (default $MAPF_BENCH_DIR, else ../shared/mapf-bench next
#                      to the repository, where mapfbench finds it without configuration)
#     --maps A,B       map names (default: every map in the checksum list)
#     --config FILE    take the maps from a sweep config instead: every MovingAI map name the
#                      file mentions (and even scenarios too if it mentions any "-even-" file)
#     --scen KIND      random | even | all | none (default random)
#     --unpinned       also install the scenario files of pinned maps that have no pinned
#                      checksum (MovingAI ships 25 of each kind per map), with a warning
#     --checksums FILE the checksum list (default data/mapf-bench.sha256)
# Exit 0 when every requested file is present and verified (or, unpinned, present), 1 on a
# download failure, a missing member or a checksum mismatch (the bad file is not installed),
# 2 on bad usage.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
base_url="https://movingai.com/benchmarks/mapf"
dest="${MAPF_BENCH_DIR:-$here/../../shared/mapf-bench}"
maps=""
config=""
scen_kind="random"
unpinned=0
checksums="$here/mapf-bench.sha256"
# The maps of the MovingAI MAPF benchmark (its 33 maps), known by name even without a checksum.
movingai_maps=(Berlin_1_256 Boston_0_256 Paris_1_256 brc202d den312d den520d empty-8-8 empty-16-16
  empty-32-32 empty-48-48 ht_chantry ht_mansion_n lak303d lt_gallowstemplar_n maze-128-128-1
  maze-128-128-10 maze-128-128-2 maze-32-32-2 maze-32-32-4 orz900d ost003d random-32-32-10
  random-32-32-20 random-64-64-10 random-64-64-20 room-32-32-4 room-64-64-16 room-64-64-8
  w_woundedcoast warehouse-10-20-10-2-1 warehouse-10-20-10-2-2 warehouse-20-40-10-2-1
  warehouse-20-40-10-2-2)
# MovingAI ships this many scenarios of each kind per map.
scen_per_kind=25

usage_error() { echo "fetch-benchmark: $*" >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --base-url) base_url="${2:?}"; shift 2 ;;
    --dest) dest="${2:?}"; shift 2 ;;
    --maps) maps="${2:?}"; shift 2 ;;
    --config) config="${2:?}"; shift 2 ;;
    --scen) scen_kind="${2:?}"; shift 2 ;;
    --unpinned) unpinned=1; shift ;;
    --checksums) checksums="${2:?}"; shift 2 ;;
    -h|--help) sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) usage_error "unknown option '$1' (see --help)" ;;
  esac
done
[[ "$scen_kind" =~ ^(random|even|all|none)$ ]] || usage_error "--scen must be random, even, all or none"
[[ -r "$checksums" ]] || usage_error "cannot read the checksum list $checksums"
base_url="${base_url%/}"

# path -> expected sha256, from the committed list.
declare -A expected=()
while read -r sum path; do
  [[ -z "$sum" || "$sum" == \#* ]] && continue
  expected["$path"]="$sum"
done <"$checksums"
mapfile -t known_maps < <(printf '%s\n' "${!expected[@]}" | sed -n 's|^maps/\(.*\)\.map$|\1|p' | sort)

if [[ -n "$config" ]]; then
  [[ -r "$config" ]] || usage_error "cannot read config $config"
  # Whatever the config's schema, a map it uses appears by name; the longest names are matched
  # as whole words so warehouse-10-20-10-2-1 never pulls in a shorter prefix by accident.
  maps=""
  for m in $(printf '%s\n' "${known_maps[@]}" "${movingai_maps[@]}" | sort -u); do
    grep -Eq "(^|[^A-Za-z0-9_-])${m}([^A-Za-z0-9_-]|\.map|-random-|-even-|$)" "$config" && maps+="${maps:+,}$m"
  done
  [[ -n "$maps" ]] || usage_error "$config mentions none of the benchmark maps (${movingai_maps[*]})"
  if grep -q -- '-even-' "$config"; then
    [[ "$scen_kind" == random ]] && scen_kind=all
  fi
elif [[ -z "$maps" ]]; then
  maps="$(IFS=,; echo "${known_maps[*]}")"
fi

# The files wanted, each with the archive that carries it: pinned files (archive_of, verified),
# unpinned single files (loose_of) and unpinned scenario sets (set_of: "scen/NAME-random-" ->
# archive; every member of that name is installed).
declare -A archive_of=() loose_of=() set_of=()
zip_of_kind() { [[ "$1" == random ]] && echo mapf-scen-random.zip || echo mapf-scen-even.zip; }
folder_of_kind() { [[ "$1" == random ]] && echo scen || echo scen-even; }
wanted_kinds=()
[[ "$scen_kind" == random || "$scen_kind" == all ]] && wanted_kinds+=(random)
[[ "$scen_kind" == even || "$scen_kind" == all ]] && wanted_kinds+=(even)
IFS=',' read -r -a map_list <<<"$maps"
for m in "${map_list[@]}"; do
  [[ "$m" =~ ^[A-Za-z0-9_][A-Za-z0-9_.-]*$ && "$m" != *..* ]] || usage_error "bad map name '$m'"
  if [[ -n "${expected[maps/$m.map]:-}" ]]; then
    archive_of["maps/$m.map"]="mapf-map.zip"
    for path in "${!expected[@]}"; do
      case "$path" in
        scen/"$m"-random-*.scen) [[ "$scen_kind" == random || "$scen_kind" == all ]] && archive_of["$path"]="mapf-scen-random.zip" ;;
        scen-even/"$m"-even-*.scen) [[ "$scen_kind" == even || "$scen_kind" == all ]] && archive_of["$path"]="mapf-scen-even.zip" ;;
      esac
    done
    if [[ $unpinned -eq 1 ]]; then
      for k in "${wanted_kinds[@]}"; do set_of["$(folder_of_kind "$k")/$m-$k-"]="$(zip_of_kind "$k")"; done
    fi
  else
    if printf '%s\n' "${movingai_maps[@]}" | grep -qx -- "$m"; then
      what="a MovingAI map"
    else
      what="not one of the ${#movingai_maps[@]} maps MovingAI lists"
    fi
    echo "fetch-benchmark: warning: no checksum is pinned for map '$m' ($what); its files are installed unverified" >&2
    loose_of["maps/$m.map"]="mapf-map.zip"
    for k in "${wanted_kinds[@]}"; do set_of["$(folder_of_kind "$k")/$m-$k-"]="$(zip_of_kind "$k")"; done
  fi
done

# Forks are slow on small VMs: checksums are computed in one sha256sum call per batch, and
# paths are split with parameter expansion, never basename/dirname.
declare -A actual=()
checksum_batch() {  # files... -> fills actual[file]=sha256
  [[ $# -eq 0 ]] && return 0
  local sum file
  while read -r sum file; do actual["$file"]="$sum"; done < <(sha256sum -- "$@")
}

# Files already installed and verified need nothing.
existing=()
for path in "${!archive_of[@]}"; do
  [[ -f "$dest/$path" ]] && existing+=("$dest/$path")
done
checksum_batch "${existing[@]}"
declare -A todo_by_archive=()
todo=0
present=0
for path in "${!archive_of[@]}"; do
  if [[ "${actual[$dest/$path]:-}" == "${expected[$path]}" ]]; then
    present=$((present + 1))
  else
    todo_by_archive["${archive_of[$path]}"]+="$path"$'\n'
    todo=$((todo + 1))
  fi
done
# Unpinned files count as present when they exist (nothing to verify them against); a scenario
# set when all of MovingAI's files of that kind are there.
loose_present=0
for path in "${!loose_of[@]}"; do
  if [[ -f "$dest/$path" ]]; then
    loose_present=$((loose_present + 1))
  else
    todo_by_archive["${loose_of[$path]}"]+="$path"$'\n'
    todo=$((todo + 1))
  fi
done
declare -A set_todo=()
for prefix in "${!set_of[@]}"; do
  have=$(compgen -G "$dest/$prefix*.scen" | wc -l || true)
  if [[ $have -ge $scen_per_kind ]]; then
    loose_present=$((loose_present + have))
  else
    set_todo["$prefix"]=1
    todo_by_archive["${set_of[$prefix]}"]+=""
    todo=$((todo + 1))
  fi
done
total=${#archive_of[@]}
if [[ $todo -eq 0 ]]; then
  if [[ $loose_present -gt 0 ]]; then
    echo "fetch-benchmark: all $((total + loose_present)) files present in $dest ($total verified, $loose_present unverified: no pinned checksum)"
  else
    echo "fetch-benchmark: all $total files present and verified in $dest"
  fi
  exit 0
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
download() {  # url file
  if command -v curl >/dev/null; then
    curl -fsSL --retry 2 --connect-timeout 30 -o "$2" "$1"
  elif command -v wget >/dev/null; then
    wget -q --timeout=30 -O "$2" "$1"
  else
    echo "fetch-benchmark: neither curl nor wget is installed" >&2
    return 1
  fi
}
extract() {  # zip dir
  if command -v unzip >/dev/null; then
    unzip -q -o "$1" -d "$2"
  else
    python3 -m zipfile -e "$1" "$2"
  fi
}

failures=0
installed=0
unverified=0
for archive in $(printf '%s\n' "${!todo_by_archive[@]}" | sort); do
  url="$base_url/$archive"
  echo "fetch-benchmark: downloading $url"
  if ! download "$url" "$tmp/$archive"; then
    echo "fetch-benchmark: cannot download $url" >&2
    failures=$((failures + 1))
    continue
  fi
  mkdir -p "$tmp/${archive%.zip}"
  if ! extract "$tmp/$archive" "$tmp/${archive%.zip}" 2>"$tmp/unzip.err"; then
    echo "fetch-benchmark: $url is not a readable zip: $(head -1 "$tmp/unzip.err")" >&2
    failures=$((failures + 1))
    continue
  fi
  # Members are found by file name: the zips have used both flat and foldered layouts.
  declare -A member_of=()
  while IFS= read -r f; do member_of["${f##*/}"]="$f"; done < <(find "$tmp/${archive%.zip}" -type f)
  wanted=()
  members=()
  declare -A good_by_dir=()
  while IFS= read -r path; do
    [[ -z "$path" ]] && continue
    member="${member_of[${path##*/}]:-}"
    if [[ -z "$member" ]]; then
      echo "fetch-benchmark: $archive has no ${path##*/}" >&2
      failures=$((failures + 1))
      continue
    fi
    if [[ -n "${loose_of[$path]:-}" ]]; then
      good_by_dir["${path%/*}"]+="$member"$'\n'
      unverified=$((unverified + 1))
      continue
    fi
    wanted+=("$path")
    members+=("$member")
  done <<<"${todo_by_archive[$archive]}"
  # Unpinned scenario sets: every member of the map's name, except files that are pinned.
  for prefix in "${!set_todo[@]}"; do
    [[ "${set_of[$prefix]}" == "$archive" ]] || continue
    found=0
    for name in "${!member_of[@]}"; do
      [[ "$name" == "${prefix##*/}"*.scen ]] || continue
      found=$((found + 1))
      [[ -n "${expected[${prefix%/*}/$name]:-}" ]] && continue
      good_by_dir["${prefix%/*}"]+="${member_of[$name]}"$'\n'
      unverified=$((unverified + 1))
    done
    if [[ $found -eq 0 ]]; then
      echo "fetch-benchmark: $archive has no ${prefix##*/}*.scen" >&2
      failures=$((failures + 1))
    fi
  done
  checksum_batch "${members[@]}"
  for k in "${!wanted[@]}"; do
    path="${wanted[$k]}"
    got="${actual[${members[$k]}]}"
    if [[ "$got" != "${expected[$path]}" ]]; then
      echo "fetch-benchmark: checksum mismatch for $path (from $url): expected ${expected[$path]}, got $got; not installed" >&2
      failures=$((failures + 1))
      continue
    fi
    good_by_dir["${path%/*}"]+="${members[$k]}"$'\n'
    installed=$((installed + 1))
  done
  for dir in "${!good_by_dir[@]}"; do
    mkdir -p "$dest/$dir"
    mapfile -t files <<<"${good_by_dir[$dir]%$'\n'}"
    mv -f -t "$dest/$dir" -- "${files[@]}"
  done
  unset member_of good_by_dir
done

note=""
[[ $unverified -gt 0 ]] && note="; $unverified installed unverified (no pinned checksum)"
if [[ $failures -gt 0 ]]; then
  echo "fetch-benchmark: $failures problem(s); $((present + installed)) of $total files verified in $dest$note" >&2
  exit 1
fi
echo "fetch-benchmark: $total files verified in $dest ($installed installed, $present already present)$note"
