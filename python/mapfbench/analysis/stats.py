"""The statistics every figure and table uses.

- One observation per instance (map, scenario, agents, seed): repeated runs of an instance in
  one series count once, as their median. LaCAM*'s matched-budget copies of an instance have
  the same first solution; pooled as separate runs they would make an interval look several
  times narrower than the data supports.
- Times, ratios and SOC/SOC_LB are positive and skewed: their centre is the geometric mean and
  their interval a Student-t interval on the logarithms, mapped back (log-t), so it never
  leaves the positive axis; a percentile bootstrap of the geometric mean is the alternative.
  A ratio's geometric mean is also the only mean that treats a/b and b/a alike.
"""

import collections
import math

import numpy as np
import pandas as pd
from scipy import stats as _sps

from mapfbench.analysis.results import INSTANCE, py, sort_key

METHODS = ("log-t", "bootstrap")

Interval = collections.namedtuple("Interval", "n center lo hi")
Interval.__doc__ = ("A summary of n positive observations: the geometric mean `center` and the "
                    "interval [lo, hi]; lo/hi are NaN when n < 2 (no interval from one value).")

NAN = float("nan")
EMPTY = Interval(0, NAN, NAN, NAN)


def describe_method(method, level):
    if method == "bootstrap":
        return "geometric mean, %g%% CI (percentile bootstrap)" % (100 * level)
    return "geometric mean, %g%% CI (t on logs)" % (100 * level)


def positive_interval(values, level=0.95, method="log-t"):
    """Geometric mean and confidence interval of the positive finite numbers in `values`
    (non-positive ones cannot enter a logarithm and are left out)."""
    if method not in METHODS:
        raise ValueError("interval method must be one of %s, got %r" % (", ".join(METHODS), method))
    if not 0.0 < level < 1.0:
        raise ValueError("confidence level must be in (0, 1), got %r" % level)
    x = pd.to_numeric(pd.Series(values, dtype=object), errors="coerce").astype(float).to_numpy()
    x = x[np.isfinite(x) & (x > 0)]
    n = len(x)
    if n == 0:
        return EMPTY
    logs = np.log(x)
    center = float(math.exp(logs.mean()))
    if n == 1:
        return Interval(1, center, NAN, NAN)
    if method == "log-t":
        half = _sps.t.ppf(0.5 + level / 2.0, n - 1) * logs.std(ddof=1) / math.sqrt(n)
        return Interval(n, center, float(math.exp(logs.mean() - half)),
                        float(math.exp(logs.mean() + half)))
    if np.all(logs == logs[0]):
        return Interval(n, center, center, center)
    # A fixed generator: the same results give the same figure.
    res = _sps.bootstrap((logs,), np.mean, confidence_level=level, method="percentile",
                         n_resamples=9999, random_state=np.random.default_rng(20240501))
    return Interval(n, center, float(math.exp(res.confidence_interval.low)),
                    float(math.exp(res.confidence_interval.high)))


def per_instance(df, value, keys=()):
    """One value per instance (and per `keys` group): the median over the instance's rows of
    `value` (a column name, or a Series aligned with df). Rows without a finite value are left
    out. Returns a DataFrame with the key columns, the instance columns and `value`."""
    series = df[value] if isinstance(value, str) else value
    name = value if isinstance(value, str) else (series.name or "value")
    group = list(keys) + [c for c in INSTANCE if c not in keys]
    work = df[group].copy()
    work[name] = pd.to_numeric(series, errors="coerce").astype(float)
    work = work[np.isfinite(work[name])]
    if work.empty:
        return work
    return work.groupby(group, dropna=False, sort=False)[name].median().reset_index()


def summarize(df, value, by=(), level=0.95, method="log-t", only_ok=True):
    """The statistic behind every figure and table, over a result DataFrame: for each group of
    `by`, one observation per instance (the median of its runs) of `value`, and their geometric
    mean with its interval. `only_ok` keeps the runs that are success and valid.

        summarize(df, "tnbe_ms", by=["map_name", "label", "horizon", "agents"])

    Returns a DataFrame with the `by` columns and n, gmean, lo, hi, sorted by `by`."""
    by = list(by)
    rows = df[df["ok"]] if only_ok else df
    obs = per_instance(rows, value, by)
    name = value if isinstance(value, str) else (getattr(value, "name", None) or "value")
    out = []
    if by:
        groups = obs.groupby(by, dropna=False, sort=False) if not obs.empty else []
        for key, g in groups:
            key = key if isinstance(key, tuple) else (key,)
            s = positive_interval(g[name], level, method)
            out.append(tuple(py(k) for k in key) + (s.n, s.center, s.lo, s.hi))
        out.sort(key=lambda r: tuple(sort_key(v) for v in r[:len(by)]))
    else:
        s = positive_interval(obs[name] if not obs.empty else [], level, method)
        out.append((s.n, s.center, s.lo, s.hi))
    return pd.DataFrame(out, columns=by + ["n", "gmean", "lo", "hi"])


def success_rate(df):
    """Fraction of rows that are success and valid (NaN for none)."""
    return float(df["ok"].mean()) if len(df) else NAN
