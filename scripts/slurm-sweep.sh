#!/usr/bin/env bash
# One sweep on a Slurm cluster: a job array with one shard per task, then a merge job that runs
# whatever became of the tasks (afterany), checks that every planned run is there and names
# the shards that are not; `resubmit` runs only those shards again, and merges.
#
#   CONFIG=configs/paper/paper-warehouse.yaml OUT=results/paper-warehouse scripts/slurm-sweep.sh submit
#   OUT=results/paper-warehouse scripts/slurm-sweep.sh check      # complete? which shards are not
#   OUT=results/paper-warehouse scripts/slurm-sweep.sh resubmit   # the incomplete shards, then merge
#   CONFIG=... scripts/slurm-sweep.sh estimate                     # the estimate and sbatch lines only
#
# Environment (submit and estimate; resubmit reuses what submit saved in OUT/slurm/sweep.env):
#   CONFIG       the sweep configuration
#   OUT          output folder: OUT/shard-I per task, OUT/merged, OUT/slurm (logs, settings)
#                (default results/<config file stem>)
#   SHARDS       array size (default: one shard per 50 runs, at most the unit count and 1000)
#   MAPFBENCH    the binary (default: build/mapfbench of the repository holding this script,
#                else the installed one beside it, else the one on PATH)
#   EXCLUSIVE=1  a whole node per task (--exclusive), for timing runs: co-scheduled tasks
#                would otherwise share caches and memory bandwidth with each other
#   TIME         per-task time limit (default: the largest shard's worst case, see below)
#   MEM          per-task memory, e.g. 8G (default: the site's)
#   PARTITION, ACCOUNT, QOS   passed to sbatch when set
#   SBATCH_ARGS  more sbatch arguments for the array tasks (split at spaces)
#   MERGE_MEM (default 4G), MERGE_TIME (default 01:00:00), MERGE_SBATCH_ARGS: the merge job's
#                own resources (it needs one CPU and never the tasks' memory)
# Paths are made absolute at submit, so the script works from any directory and the jobs from
# any working directory. Each task runs `mapfbench sweep CONFIG --shard I/SHARDS --out
# OUT/shard-I --resume`, so a requeued, preempted or resubmitted task continues where it stopped.
#
# The estimate printed at submit comes from `mapfbench sweep --dry-run` and a per-run cost
# model: a run costs at most its time limit (the harness records an overrun as a timeout; a
# budget-matched run is capped by its entry's limit), using `threads` CPUs, or the task's whole
# allocation (--cpus-per-task = the largest `threads` of the config). It is an upper bound:
# real runs usually stop long before their limit. A task's default TIME is the worst case of the
# largest shard plus 5 %, plus 5 minutes.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
say() { echo "slurm-sweep: $*"; }
die() { echo "slurm-sweep: $*" >&2; exit "${2:-1}"; }
abs() { realpath -m -- "$1"; }

# sbatch --parsable prints "ID" or, on a multi-cluster site, "ID;CLUSTER".
job_id_of() {
  local id="${1%%;*}"
  id="${id//[[:space:]]/}"
  [[ "$id" =~ ^[0-9]+$ ]] || die "cannot read a job id from sbatch's answer '$1'"
  echo "$id"
}

# Seconds -> Slurm's D-HH:MM:SS, rounded up to a whole minute.
slurm_time() {
  local s=$(( ($1 + 59) / 60 * 60 ))
  printf '%d-%02d:%02d:%02d' $((s / 86400)) $((s % 86400 / 3600)) $((s % 3600 / 60)) 0
}

# The dry run, reduced per unit to "runs sum_limit_s sum_threads_x_limit_s max_threads". Runs
# of a unit are consecutive and every run but the first is budget-matched (docs/sweeps.md).
units_of_dry_run() {
  awk '
    / limit=[0-9.e+-]+s$/ {
      limit = $NF; sub(/^limit=/, "", limit); sub(/s$/, "", limit)
      threads = 1
      for (i = NF; i > 0; i--) if ($i ~ /^threads=[0-9]+$/) { threads = substr($i, 9); break }
      if ($0 !~ / budget=total_ms\(/ || n == 0) n++
      runs[n]++; lim[n] += limit; cpu[n] += threads * limit
      if (threads + 0 > maxt[n] + 0) maxt[n] = threads
    }
    END { for (u = 1; u <= n; u++) printf "%d %.3f %.3f %d\n", runs[u], lim[u], cpu[u], maxt[u] }'
}

# Reads CONFIG's expansion; sets RUNS, UNITS, CPUS, SHARDS (unless given) and prints the
# estimate; sets WORST_S (the largest shard's worst case in seconds).
estimate() {
  local dry units_file
  dry="$("$MAPFBENCH" sweep "$CONFIG" --out "$OUT/shard-0" --dry-run)" ||
    die "mapfbench sweep --dry-run rejected $CONFIG (see above)" 2
  units_file="$(mktemp)"
  units_of_dry_run <<<"$dry" >"$units_file"
  UNITS="$(wc -l <"$units_file")"
  RUNS="$(awk '{ n += $1 } END { print n + 0 }' "$units_file")"
  [[ "$UNITS" -gt 0 ]] || { rm -f "$units_file"; die "cannot read runs from the dry run of $CONFIG"; }
  CPUS="$(awk '{ if ($4 > m) m = $4 } END { print m + 0 }' "$units_file")"
  if [[ -z "${SHARDS:-}" ]]; then
    SHARDS=$(( (RUNS + 49) / 50 ))
    (( SHARDS > UNITS )) && SHARDS=$UNITS
    (( SHARDS > 1000 )) && SHARDS=1000
    (( SHARDS < 1 )) && SHARDS=1
  fi
  [[ "$SHARDS" =~ ^[0-9]+$ && "$SHARDS" -ge 1 ]] || die "SHARDS must be a positive integer, not '$SHARDS'" 2
  (( SHARDS > UNITS )) && say "note: $SHARDS shards for $UNITS units: $((SHARDS - UNITS)) tasks get no runs"
  local report
  report="$(awk -v S="$SHARDS" -v C="$CPUS" '
    { s = (NR - 1) % S; runs[s] += $1; lim[s] += $2; cpu += $3; tot += $2 }
    END {
      minr = -1; maxr = 0; maxl = 0
      for (s = 0; s < S; s++) {
        if (minr < 0 || runs[s] < minr) minr = runs[s]
        if (runs[s] > maxr) maxr = runs[s]
        if (lim[s] > maxl) maxl = lim[s]
      }
      printf "%d %d %.0f %.1f %.1f\n", minr, maxr, maxl, cpu / 3600, C * tot / 3600
    }' "$units_file")"
  rm -f "$units_file"
  local minr maxr planning reserved
  read -r minr maxr WORST_S planning reserved <<<"$report"
  say "$CONFIG: $RUNS runs in $UNITS units; largest threads $CPUS -> --cpus-per-task=$CPUS"
  say "$SHARDS shards of $minr..$maxr runs; worst case of the largest shard $(slurm_time "$WORST_S") (every run at its limit)"
  say "upper bound: $planning CPU-hours of planning (threads x limit), $reserved CPU-hours reserved (cpus-per-task x limit); real runs usually stop well before their limits"
}

# Writes OUT/slurm/sweep.env: everything a task, the merge and a resubmit need.
save_settings() {
  mkdir -p "$OUT/slurm"
  {
    echo "# Written by scripts/slurm-sweep.sh submit; read by its tasks, merge and resubmit."
    local v
    for v in CONFIG OUT SHARDS MAPFBENCH SCRIPT CPUS TIME MEM EXCLUSIVE PARTITION ACCOUNT QOS \
             SBATCH_ARGS MERGE_MEM MERGE_TIME MERGE_SBATCH_ARGS MAPF_BENCH_DIR; do
      printf '%s=%q\n' "$v" "${!v:-}"
    done
  } >"$OUT/slurm/sweep.env.tmp"
  mv -f "$OUT/slurm/sweep.env.tmp" "$OUT/slurm/sweep.env"
}

load_settings() {
  [[ -r "$OUT/slurm/sweep.env" ]] || die "$OUT/slurm/sweep.env not found: was this sweep submitted with $0 submit?" 2
  # shellcheck disable=SC1091
  source "$OUT/slurm/sweep.env"
  export MAPF_BENCH_DIR
}

common_args() {
  local a=()
  [[ -n "${PARTITION:-}" ]] && a+=(--partition="$PARTITION")
  [[ -n "${ACCOUNT:-}" ]] && a+=(--account="$ACCOUNT")
  [[ -n "${QOS:-}" ]] && a+=(--qos="$QOS")
  [[ ${#a[@]} -eq 0 ]] || printf '%s\n' "${a[@]}"
}

# Submits the array (the given indices) and its merge; records the job ids.
submit_jobs() {  # array-spec
  local spec="$1" common=() extra=() merge_extra=() array_cmd merge_cmd out
  mapfile -t common < <(common_args)
  read -r -a extra <<<"${SBATCH_ARGS:-}"
  read -r -a merge_extra <<<"${MERGE_SBATCH_ARGS:-}"
  array_cmd=(sbatch --parsable --job-name=mapfbench-sweep --array="$spec"
             --cpus-per-task="$CPUS" --ntasks=1 --time="$TIME" --requeue
             --output="$OUT/slurm/task-%A_%a.out" "${common[@]}")
  [[ -n "${MEM:-}" ]] && array_cmd+=(--mem="$MEM")
  [[ "${EXCLUSIVE:-0}" == 1 ]] && array_cmd+=(--exclusive)
  array_cmd+=("${extra[@]}" "$SCRIPT" task "$OUT")
  merge_cmd=(sbatch --parsable --job-name=mapfbench-merge --cpus-per-task=1 --ntasks=1
             --mem="${MERGE_MEM:-4G}" --time="${MERGE_TIME:-01:00:00}"
             --output="$OUT/slurm/merge-%j.out" "${common[@]}" "${merge_extra[@]}")
  if [[ "${DRY_RUN:-0}" == 1 ]]; then
    say "would run: ${array_cmd[*]}"
    say "would run: ${merge_cmd[*]} --dependency=afterany:ARRAY_ID $SCRIPT merge $OUT"
    return 0
  fi
  out="$("${array_cmd[@]}")" || die "sbatch refused the array (see above)"
  ARRAY_ID="$(job_id_of "$out")"
  # afterany: the merge runs when every task has ended, however; it finds what is missing.
  out="$("${merge_cmd[@]}" --dependency=afterany:"$ARRAY_ID" "$SCRIPT" merge "$OUT")" ||
    die "sbatch refused the merge job (array $ARRAY_ID is submitted; cancel it with scancel $ARRAY_ID)"
  MERGE_ID="$(job_id_of "$out")"
  echo "$ARRAY_ID $MERGE_ID $spec" >>"$OUT/slurm/jobs"
  say "submitted array job $ARRAY_ID (shards $spec of $SHARDS) and merge job $MERGE_ID (afterany)"
  say "logs in $OUT/slurm/; merged results will be in $OUT/merged/results.jsonl"
}

shard_dirs() {
  local i
  for ((i = 0; i < SHARDS; i++)); do echo "$OUT/shard-$i"; done
}

# Sets MISSING to the incomplete shards (one per line) and returns 0 when the sweep is complete,
# 1 when it is not; anything else `mapfbench merge --check` says is fatal.
check_shards() {
  local dirs rc=0
  mapfile -t dirs < <(shard_dirs)
  MISSING="$("$MAPFBENCH" merge "${dirs[@]}" --shards "$SHARDS" --check)" || rc=$?
  [[ $rc -le 1 ]] || die "mapfbench merge --check failed (exit $rc, message above)"
  return $rc
}

mode="${1:-}"
case "$mode" in
  submit|estimate)
    CONFIG="${CONFIG:?set CONFIG to the sweep configuration}"
    [[ -r "$CONFIG" ]] || die "cannot read CONFIG=$CONFIG" 2
    CONFIG="$(abs "$CONFIG")"
    OUT="$(abs "${OUT:-results/$(basename "${CONFIG%.*}")}")"
    if [[ -z "${MAPFBENCH:-}" ]]; then
      # The repository's build, else an installed mapfbench next to this script, else PATH's.
      for MAPFBENCH in "$here/../build/mapfbench" "$here/mapfbench" "$(command -v mapfbench || true)"; do
        [[ -x "$MAPFBENCH" ]] && break
      done
    fi
    MAPFBENCH="$(abs "$MAPFBENCH")"
    [[ -x "$MAPFBENCH" ]] || die "no mapfbench binary at $MAPFBENCH (build it or set MAPFBENCH)" 2
    [[ -n "${MAPF_BENCH_DIR:-}" ]] && MAPF_BENCH_DIR="$(abs "$MAPF_BENCH_DIR")" && export MAPF_BENCH_DIR
    SCRIPT="$here/$(basename "${BASH_SOURCE[0]}")"
    if [[ "$mode" == submit && -e "$OUT/slurm/sweep.env" ]]; then
      die "$OUT already holds a submitted sweep ($OUT/slurm/sweep.env); use '$0 resubmit' or another OUT" 2
    fi
    estimate
    TIME="${TIME:-$(slurm_time $(( WORST_S * 105 / 100 + 300 )))}"
    say "per task: --cpus-per-task=$CPUS --time=$TIME${MEM:+ --mem=$MEM}$([[ "${EXCLUSIVE:-0}" == 1 ]] && echo ' --exclusive')"
    if [[ "$mode" == estimate ]]; then
      DRY_RUN=1 submit_jobs "0-$((SHARDS - 1))"
      exit 0
    fi
    command -v sbatch >/dev/null || die "sbatch not found: is this a Slurm login node?"
    save_settings
    submit_jobs "0-$((SHARDS - 1))"
    ;;
  resubmit|check)
    OUT="${OUT:-${2:-}}"
    [[ -n "$OUT" ]] || die "set OUT to the sweep's output folder" 2
    OUT="$(abs "$OUT")"
    load_settings
    if [[ -s "$OUT/slurm/jobs" ]] && command -v squeue >/dev/null; then
      ids="$(awk '{ printf "%s%s,%s", (NR > 1 ? "," : ""), $1, $2 }' "$OUT/slurm/jobs")"
      active="$(squeue -h -j "$ids" -o '%i %T' 2>/dev/null || true)"
      if [[ -n "$active" ]]; then
        say "jobs of this sweep still queued or running:"
        sed 's/^/  /' <<<"$active"
        [[ "$mode" == resubmit ]] && die "wait for them to end (or scancel them) before resubmitting"
      fi
    fi
    if check_shards; then
      say "complete: every run of the $SHARDS shards is recorded"
      if [[ "$mode" == resubmit && ! -s "$OUT/merged/results.jsonl" ]]; then
        say "no merged results yet: submitting the merge alone"
        mapfile -t common < <(common_args)
        read -r -a merge_extra <<<"${MERGE_SBATCH_ARGS:-}"
        out="$(sbatch --parsable --job-name=mapfbench-merge --cpus-per-task=1 --ntasks=1 \
               --mem="${MERGE_MEM:-4G}" --time="${MERGE_TIME:-01:00:00}" \
               --output="$OUT/slurm/merge-%j.out" "${common[@]}" "${merge_extra[@]}" \
               "$SCRIPT" merge "$OUT")"
        say "submitted merge job $(job_id_of "$out")"
      fi
      exit 0
    fi
    spec="$(paste -sd, <<<"$MISSING")"
    [[ -n "$spec" ]] || die "runs are missing but no shard could be named (see above)"
    say "incomplete shards: $spec"
    [[ "$mode" == check ]] && exit 1
    submit_jobs "$spec"
    ;;
  task)
    OUT="${2:?task needs the output folder}"
    load_settings
    i="${SLURM_ARRAY_TASK_ID:?not inside a Slurm array task}"
    exec "$MAPFBENCH" sweep "$CONFIG" --shard "$i/$SHARDS" --out "$OUT/shard-$i" --resume
    ;;
  merge)
    OUT="${2:?merge needs the output folder}"
    load_settings
    if check_shards; then
      mapfile -t dirs < <(shard_dirs)
      rm -rf "$OUT/merged.partial"
      "$MAPFBENCH" merge "${dirs[@]}" --shards "$SHARDS" --out "$OUT/merged.partial"
      rm -rf "$OUT/merged"
      mv "$OUT/merged.partial" "$OUT/merged"
      say "merged: $OUT/merged/results.jsonl"
    else
      say "incomplete: runs are missing from shard(s) $(paste -sd, <<<"$MISSING") of $SHARDS (listed above);" \
          "nothing merged. Run them again with: OUT=$OUT $SCRIPT resubmit"
      exit 1
    fi
    ;;
  *)
    die "usage: $0 submit|estimate|check|resubmit (see the header of $0)" 2
    ;;
esac
