"""Loading mapfbench result files (results.jsonl, docs/result-schema.md) into one flat pandas
DataFrame: one row per run, the record's keys as columns, and the nested `params`, `stats` and
`components` flattened into dotted columns (`params.horizon`, `stats.groups_mean`,
`components.grouper`). Integer columns stay integers (nullable Int64 where a value is missing).
"""

import json
import math
import os
import sys

import numpy as np
import pandas as pd

RESULTS_FILE = "results.jsonl"

# Keys without which a record cannot be placed in any table or comparison; everything else may
# be missing (an older or newer writer), and is then null.
REQUIRED_KEYS = ("run_id", "planner", "agents", "success", "valid")

# What identifies an instance: the same map, scenario, agent count and seed. Repeated runs of one
# instance (LaCAM*'s matched-budget copies, repeats of a timing study) are one observation.
INSTANCE = ("map", "scen", "agents", "seed")

# Nested objects that become dotted columns.
FLATTENED = ("params", "stats", "components")


class ResultsError(Exception):
    """Bad or unusable input; the message names the file (and line) at fault."""


def warn(message):
    print("warning: " + message, file=sys.stderr)


def results_path(path):
    """A results directory or a .jsonl file -> the .jsonl file to read."""
    path = os.fspath(path)
    if os.path.isdir(path):
        candidate = os.path.join(path, RESULTS_FILE)
        if not os.path.isfile(candidate):
            raise ResultsError("%s: directory has no %s" % (path, RESULTS_FILE))
        return candidate
    if os.path.isfile(path):
        return path
    raise ResultsError("%s: no such file or directory" % path)


def _check(record, where):
    missing = [k for k in REQUIRED_KEYS if k not in record]
    if missing:
        raise ResultsError("%s: record lacks required key(s) %s" % (where, ", ".join(missing)))
    if not isinstance(record["agents"], int) or isinstance(record["agents"], bool):
        raise ResultsError("%s: 'agents' must be an integer, got %r" % (where, record["agents"]))
    for key in ("success", "valid"):
        if not isinstance(record[key], bool):
            raise ResultsError("%s: '%s' must be true/false, got %r" % (where, key, record[key]))


def _defaults(record):
    """Fields older writers left out, derived from what the record has."""
    if not record.get("map_name"):
        base = os.path.basename(record.get("map") or "")
        record["map_name"] = base[:-4] if base.endswith(".map") else (base or "unknown-map")
    if not record.get("label"):
        record["label"] = record["planner"]
    if record.get("horizon") is None:
        h = (record.get("params") or {}).get("horizon")
        record["horizon"] = h if isinstance(h, int) and not isinstance(h, bool) else None


def read_records(path):
    """The records of one JSONL file, as dicts with their `source` ("file:line"). A torn or
    empty last line (a sweep killed mid-write) is skipped with a warning; an unparsable line
    anywhere else is corruption and raises ResultsError."""
    try:
        with open(path, "r", encoding="utf-8") as f:
            lines = f.read().split("\n")
    except OSError as e:
        raise ResultsError("%s: cannot read: %s" % (path, e.strerror or e))
    except UnicodeDecodeError as e:
        raise ResultsError("%s: not UTF-8 text: %s" % (path, e))
    numbered = [(i + 1, line) for i, line in enumerate(lines) if line.strip()]
    records = []
    for pos, (lineno, line) in enumerate(numbered):
        where = "%s:%d" % (path, lineno)
        try:
            value = json.loads(line)
        except ValueError as e:
            if pos == len(numbered) - 1:
                warn("%s: skipping unparsable last line (torn write from an interrupted "
                     "sweep?): %s" % (where, e))
                break
            raise ResultsError("%s: unparsable JSON line: %s" % (where, e))
        if not isinstance(value, dict):
            raise ResultsError("%s: expected a JSON object, got %s" % (where, type(value).__name__))
        _check(value, where)
        _defaults(value)
        value["source"] = where
        records.append(value)
    return records


def _flatten(record):
    row = {}
    for key, value in record.items():
        if key in FLATTENED and isinstance(value, dict):
            _flatten_into(row, key + ".", value)
        else:
            row[key] = value
    return row


def _flatten_into(row, prefix, mapping):
    for key, value in mapping.items():
        if isinstance(value, dict):
            _flatten_into(row, prefix + key + ".", value)
        else:
            row[prefix + key] = value


def _column(values):
    """A column with the narrowest dtype that holds every value exactly."""
    present = [v for v in values if v is not None]
    if not present:
        return pd.Series(values, dtype=object)
    if all(isinstance(v, bool) for v in present):
        return pd.Series(values, dtype=bool if len(present) == len(values) else "boolean")
    if all(isinstance(v, int) and not isinstance(v, bool) for v in present):
        if all(-2 ** 63 <= v < 2 ** 63 for v in present):
            return pd.Series(values, dtype="int64" if len(present) == len(values) else "Int64")
        return pd.Series(values, dtype=object)
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
        return pd.Series([np.nan if v is None else float(v) for v in values], dtype=float)
    return pd.Series(values, dtype=object)


def records_frame(records):
    """Records (dicts) -> the flat DataFrame load_results() returns."""
    rows = [_flatten(r) for r in records]
    columns = []
    seen = set()
    for row in rows:
        for key in row:
            if key not in seen:
                seen.add(key)
                columns.append(key)
    data = {key: _column([row.get(key) for row in rows]) for key in columns}
    df = pd.DataFrame(data, columns=columns, index=pd.RangeIndex(len(rows)))
    for key in REQUIRED_KEYS + ("label", "map_name", "map", "scen", "seed", "horizon", "status",
                                "tnbe_ms", "total_ms", "soc", "soc_lb", "makespan", "makespan_lb",
                                "step_ms_p50", "step_ms_p99", "matched_run_id", "budget_ms",
                                "time_limit_s", "source"):
        if key not in df.columns:
            df[key] = pd.Series([None] * len(df), dtype=object)
    # Derived columns: which runs count, and the quality ratios.
    df["ok"] = df["success"].astype(bool) & df["valid"].astype(bool)
    df["soc_ratio"] = _ratio(df["soc"], df["soc_lb"])
    df["makespan_ratio"] = _ratio(df["makespan"], df["makespan_lb"])
    return df


def _ratio(num, den):
    a = pd.to_numeric(num, errors="coerce").astype(float)
    b = pd.to_numeric(den, errors="coerce").astype(float)
    return (a / b).where(b > 0)


def load_results(paths, dedupe=True):
    """One DataFrame of every run in `paths` (result directories holding results.jsonl, or
    .jsonl files; several are concatenated, e.g. shards). Columns: the record's keys, `params.*`,
    `stats.*`, `components.*`, plus `source` (file:line), `ok` (success and valid), `soc_ratio`
    and `makespan_ratio`. With `dedupe`, a run_id seen twice keeps its last record (warning).
    Raises ResultsError naming the file and line of bad input."""
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    records = []
    for p in paths:
        records.extend(read_records(results_path(p)))
    df = records_frame(records)
    return unique_runs(df) if dedupe else df


def duplicates(df):
    """run_id -> [source...] for every run_id seen more than once."""
    counts = df["run_id"].value_counts()
    dups = counts[counts > 1].index
    return {run_id: df.loc[df["run_id"] == run_id, "source"].tolist() for run_id in sorted(dups)}


def unique_runs(df):
    """Drops duplicate run_ids (keeping the last, with a warning) so no run counts twice."""
    for run_id, where in duplicates(df).items():
        warn("run_id %s appears %d times (%s); using the last"
             % (run_id, len(where), ", ".join(str(w) for w in where)))
    return df[~df["run_id"].duplicated(keep="last")].reset_index(drop=True)


def py(value):
    """A cell as a plain Python value: NA/NaN -> None, numpy scalars -> int/float/bool."""
    if value is None or value is pd.NA:
        return None
    if isinstance(value, float) and math.isnan(value):
        return None
    if isinstance(value, np.generic):
        value = value.item()
        if isinstance(value, float) and math.isnan(value):
            return None
    return value


def matches(df, name):
    """Rows whose planner or label is `name` (a sweep entry is named by either)."""
    return (df["planner"] == name) | (df["label"] == name)


def online_mask(df):
    """Runs of online planners: the harness records per-step times only for them."""
    return pd.to_numeric(df["step_ms_p50"], errors="coerce").notna()


def status_of(row):
    status = py(row.get("status"))
    if status:
        return status
    return "invalid" if py(row.get("success")) else "failed"


def sort_key(value):
    """None first, then numbers, then strings, so mixed keys never raise TypeError."""
    value = py(value)
    if value is None:
        return (0, 0, "")
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return (1, value, "")
    return (2, 0, str(value))


def exclusions(df):
    """(map_name, label, horizon) -> {status: count} for runs that are not success and valid."""
    out = {}
    for _, row in df[~df["ok"]].iterrows():
        key = (row["map_name"], row["label"], py(row["horizon"]))
        status = status_of(row)
        out.setdefault(key, {}).setdefault(status, 0)
        out[key][status] += 1
    return dict(sorted(out.items(), key=lambda kv: tuple(sort_key(v) for v in kv[0])))


def series_name(label, horizon, multiple_labels=True):
    """"fhhf H=5", or "H=5" when only one label is drawn."""
    horizon = py(horizon)
    h = "H=%s" % horizon if horizon is not None else ""
    if multiple_labels or not h:
        return ("%s %s" % (label, h)).strip()
    return h


def exclusion_lines(df):
    """Human-readable report of the runs left out of every statistic."""
    excl = exclusions(df)
    total = sum(sum(v.values()) for v in excl.values())
    lines = ["excluded %d of %d runs (not success && valid)%s"
             % (total, len(df), ":" if total else "")]
    for (map_name, label, horizon), by_status in excl.items():
        lines.append("  %s %s: %s" % (map_name, series_name(label, horizon), ", ".join(
            "%d %s" % (n, s) for s, n in sorted(by_status.items()))))
    return lines
