"""The numbers of the FHHF paper's comparison, for figures and tables alike: which planners a
result set holds, the pairing of online runs with baseline runs, and per map the statistics of
every (series, N) point.

A series is a (label, horizon) pair. Every statistic takes one observation per instance
(mapfbench.analysis.stats), so repeated runs of an instance never narrow an interval.
"""

import collections

import pandas as pd

from mapfbench.analysis.results import (INSTANCE, ResultsError, matches, online_mask, py,
                                        series_name, sort_key, warn)
from mapfbench.analysis.stats import EMPTY, per_instance, positive_interval, success_rate

PRETTY_NAMES = {"fhhf": "FHHF", "lacam_star": "LaCAM*", "lacam": "LaCAM", "pibt": "PIBT"}
# The baseline chosen when none is named: the paper's, then the other offline planners.
BASELINE_PREFERENCE = ("lacam_star", "lacam", "pibt")


def pretty(name):
    return PRETTY_NAMES.get(name, name)


def present_names(df):
    return sorted(set(df["planner"]) | set(df["label"]))


def choose_planners(df, online=None, baseline=None, source="input"):
    """(online, baseline) names to compare. A name given must be present (planner or label);
    one not given is chosen from what the results hold: FHHF or else the first online planner,
    and LaCAM*, LaCAM, PIBT or else the first other offline planner. Either may be None when the
    results hold no such planner (the figures are then the absolute ones)."""
    for name, what in ((online, "online"), (baseline, "baseline")):
        if name is not None and not matches(df, name).any():
            raise ResultsError("%s: no runs of %s planner '%s' (planners/labels present: %s)"
                               % (source, what, name, ", ".join(present_names(df)) or "none"))
    is_online = online_mask(df)
    online_planners = sorted(set(df.loc[is_online, "planner"]))
    if online is None and online_planners:
        online = "fhhf" if "fhhf" in online_planners else online_planners[0]
    if baseline is None:
        offline = [p for p in sorted(set(df["planner"])) if p not in online_planners]
        for name in BASELINE_PREFERENCE + tuple(offline):
            if name in offline:
                baseline = name
                break
    return online, baseline


Pairing = collections.namedtuple("Pairing", "pairs unpaired ambiguous")
Pairing.__doc__ = ("pairs: DataFrame (online, baseline, how) of row labels of the two frames and "
                   "'matched' or 'instance'; unpaired, ambiguous: online row labels.")


def instance_key(row):
    return tuple(py(row[c]) for c in INSTANCE)


def pair_runs(online, baseline):
    """Pairs each online run with a baseline run.

    First choice: the baseline whose matched_run_id is the online run's run_id (the paper's
    matched-budget protocol). Fallback: a baseline on the same instance that was not matched to
    some other online run (its budget came from that run). Several fallback candidates are
    ambiguous (e.g. two baseline entries): the online run is left unpaired and reported rather
    than silently picking one."""
    online_ids = set(online["run_id"])
    by_match, by_instance = {}, {}
    for idx, b in baseline.iterrows():
        m = py(b["matched_run_id"])
        if m is not None and m in online_ids:
            by_match.setdefault(m, idx)
        else:
            by_instance.setdefault(instance_key(b), []).append(idx)
    pairs, unpaired, ambiguous = [], [], []
    for idx, o in online.iterrows():
        b = by_match.get(o["run_id"])
        if b is not None:
            pairs.append((idx, b, "matched"))
            continue
        candidates = by_instance.get(instance_key(o), [])
        if len(candidates) == 1:
            pairs.append((idx, candidates[0], "instance"))
        elif candidates:
            ambiguous.append(idx)
        else:
            unpaired.append(idx)
    return Pairing(pd.DataFrame(pairs, columns=["online", "baseline", "how"]), unpaired,
                   ambiguous)


def interval_of(rows, column, level, method):
    """The interval of `column` over the instances of `rows` (one observation per instance)."""
    if rows.empty:
        return EMPTY
    obs = per_instance(rows, column)
    return positive_interval(obs[column] if not obs.empty else [], level, method)


def _instance_values(rows, column):
    """The per-instance values of `column` (medians of repeats), for strip plots."""
    if rows.empty:
        return []
    obs = per_instance(rows, column)
    return [] if obs.empty else sorted(float(v) for v in obs[column])


class Cell:
    """Statistics of one (series, N) point on one map: its runs and their paired baselines."""

    def __init__(self, online, baseline, pairs, level, method):
        """online: the point's runs; baseline: the map's baseline runs; pairs: pair_runs() rows
        of these online runs (row labels into both frames)."""
        baselines = baseline.loc[pairs["baseline"]] if len(pairs) else baseline.iloc[0:0]
        ok = online[online["ok"]]
        self.ok_rows = ok
        self.runs = len(online)
        self.ok = len(ok)
        self.instances = len(set(instance_key(r) for _, r in ok.iterrows()))
        self.success_rate = success_rate(online)
        self.base_runs = len(baselines)
        self.base_ok = int(baselines["ok"].sum()) if len(baselines) else 0
        self.base_success_rate = success_rate(baselines)
        ok_base = baselines[baselines["ok"]] if len(baselines) else baselines
        self.tnbe_online = interval_of(ok, "tnbe_ms", level, method)
        self.tnbe_base = interval_of(ok_base, "tnbe_ms", level, method)
        self.step_p50 = interval_of(ok, "step_ms_p50", level, method)
        self.step_p99 = interval_of(ok, "step_ms_p99", level, method)
        self.step_p50_values = _instance_values(ok, "step_ms_p50")
        self.step_p99_values = _instance_values(ok, "step_ms_p99")
        self.soc_online = interval_of(ok, "soc_ratio", level, method)
        self.soc_base = interval_of(ok_base, "soc_ratio", level, method)
        # The ratio is taken per pair (both sides counted), then once per instance.
        self.tnbe_ratio = EMPTY
        self.ratio_pairs = 0
        self.matched = int((pairs["how"] == "matched").sum()) if len(pairs) else 0
        if len(pairs):
            o = online.loc[pairs["online"]].reset_index(drop=True)
            b = baselines.reset_index(drop=True)
            both = (o["ok"] & b["ok"]).to_numpy()
            o, b = o[both], b[both]
            self.ratio_pairs = int(both.sum())
            if len(o):
                ratio = (pd.to_numeric(o["tnbe_ms"], errors="coerce").astype(float).to_numpy() /
                         pd.to_numeric(b["tnbe_ms"], errors="coerce").astype(float).to_numpy())
                frame = o[list(INSTANCE)].copy()
                frame["tnbe_ratio"] = ratio
                self.tnbe_ratio = interval_of(frame, "tnbe_ratio", level, method)


class MapSummary:
    """Everything the paper's figures and tables show for one map."""

    def __init__(self, map_name, online, baseline, level, method):
        self.map_name = map_name
        self.online = online
        self.baseline = baseline
        self.level = level
        self.method = method
        labels = sorted(set(online["label"]))
        self.multiple_labels = len(labels) > 1
        report = pair_runs(online, baseline)
        self.unpaired = report.unpaired
        self.ambiguous = report.ambiguous
        pairs = report.pairs
        self.cells = {}  # (label, horizon) -> {agents -> Cell}
        keys = sorted(set((py(r["label"]), py(r["horizon"]), py(r["agents"]))
                          for _, r in online.iterrows()),
                      key=lambda k: tuple(sort_key(v) for v in k))
        for label, horizon, agents in keys:
            sel = ((online["label"] == label) & (online["agents"] == agents) &
                   (online["horizon"].isna() if horizon is None else online["horizon"] == horizon))
            rows = online[sel.fillna(False).astype(bool)]
            cell_pairs = pairs[pairs["online"].isin(rows.index)] if len(pairs) else pairs
            self.cells.setdefault((label, horizon), {})[agents] = Cell(rows, baseline, cell_pairs,
                                                                       level, method)
        # Matched baselines got their budget from one online series, so their quality belongs
        # to that series; unmatched ones are one pooled baseline per N.
        self.baseline_per_series = bool(len(pairs)) and bool((pairs["how"] == "matched").any())
        self.baseline_pooled = {}
        for agents in sorted(set(baseline["agents"])):
            group = baseline[baseline["agents"] == agents]
            ok = group[group["ok"]]
            self.baseline_pooled[int(agents)] = {
                "runs": len(group), "ok": len(ok),
                "soc": interval_of(ok, "soc_ratio", level, method),
                "tnbe": interval_of(ok, "tnbe_ms", level, method),
            }

    def series(self):
        return list(self.cells.keys())

    def series_label(self, key):
        label, horizon = key
        return series_name(pretty(label), horizon, self.multiple_labels)


def paper_summaries(df, online_name, baseline_name, level=0.95, method="log-t"):
    """One MapSummary per map that has online runs (the baseline may be absent on a map)."""
    online = df[matches(df, online_name)]
    baseline = df[matches(df, baseline_name)]
    out = []
    for map_name in sorted(set(online["map_name"])):
        out.append(MapSummary(map_name, online[online["map_name"] == map_name],
                              baseline[baseline["map_name"] == map_name], level, method))
    return out


def series_summaries(df, level=0.95, method="log-t"):
    """map_name -> {(label, horizon): {agents: Cell}} for every series, without pairing: the
    absolute statistics of any sweep."""
    out = {}
    empty = df.iloc[0:0]
    no_pairs = pd.DataFrame(columns=["online", "baseline", "how"])
    keys = sorted(set((py(r["map_name"]), py(r["label"]), py(r["horizon"]), py(r["agents"]))
                      for _, r in df.iterrows()), key=lambda k: tuple(sort_key(v) for v in k))
    for map_name, label, horizon, agents in keys:
        sel = ((df["map_name"] == map_name) & (df["label"] == label) & (df["agents"] == agents) &
               (df["horizon"].isna() if horizon is None else df["horizon"] == horizon))
        rows = df[sel.fillna(False).astype(bool)]
        out.setdefault(map_name, {}).setdefault((label, horizon), {})[agents] = Cell(
            rows, empty, no_pairs, level, method)
    return out


def warn_pairing(ms, online_name, baseline_name):
    if ms.unpaired:
        warn("%s: %d %s runs without a %s partner (left out of the TNBE ratio)"
             % (ms.map_name, len(ms.unpaired), online_name, baseline_name))
    if ms.ambiguous:
        warn("%s: %d %s runs with several unmatched %s runs on their instance; pick one entry "
             "with --baseline LABEL" % (ms.map_name, len(ms.ambiguous), online_name,
                                        baseline_name))

