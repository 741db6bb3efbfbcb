"""Nightly reproducibility check: compare two mapfbench result sets run by run. Changes in
success, validity, SOC or makespan are errors (the planners are deterministic); timing drift
beyond a tolerance is a warning. A run stopped by a clock (an anytime planner under a matched
budget or its time limit, e.g. LaCAM*) is not reproducible to the step: its SOC and makespan are
compared with a relative tolerance, and the report says which runs those are.

Exit status: 0 nothing changed (warnings allowed), 1 a deterministic change or a run missing
on one side, 2 bad input.

    python3 -m mapfbench.analysis compare OLD NEW [--time-tol 0.25] [--quality-tol 0.05]
"""

import argparse
import json
import math
import sys

from mapfbench.analysis.results import ResultsError, duplicates, load_results, py, sort_key

ERROR, WARNING = "ERROR", "WARNING"
# Instance properties: a change means the map or scenario was read differently.
INSTANCE_FIELDS = ("soc_lb", "makespan_lb")
QUALITY_FIELDS = ("soc", "makespan")
TIMING_FIELDS = ("tnbe_ms", "total_ms", "step_ms_p99")
# A run that took at least this share of its time limit was stopped by the clock.
CLOCK_SHARE = 0.9


def describe(r):
    h = py(r.get("horizon"))
    parts = [py(r.get("label")) or py(r.get("planner"))]
    if h is not None:
        parts.append("H=%s" % h)
    parts += [str(py(r.get("map_name"))), "N=%s" % py(r.get("agents")),
              "seed=%s" % py(r.get("seed"))]
    return " ".join(parts)


def finding(severity, kind, run_id, record, field, old, new, message):
    return {"severity": severity, "kind": kind, "run_id": run_id,
            "run": describe(record) if record is not None else None, "field": field,
            "old": old, "new": new, "message": message}


def _number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def same(a, b):
    """Equal values of the same kind; 1234 and 1234.0 are the same SOC, true and 1 are not."""
    if _number(a) and _number(b):
        return a == b
    return type(a) is type(b) and a == b


def stopped_by_clock(r):
    """Whether a run's outcome depends on when a clock stopped it: a matched refinement budget
    (budget_ms), or a successful run that used most of its time limit (an anytime planner
    refining until its deadline)."""
    if py(r.get("budget_ms")) is not None:
        return True
    total, limit = py(r.get("total_ms")), py(r.get("time_limit_s"))
    return (bool(py(r.get("success"))) and _number(total) and _number(limit) and limit > 0 and
            total >= CLOCK_SHARE * limit * 1000.0)


def compare_timing(run_id, old, new, field, tol, abs_ms, severity):
    a, b = py(old.get(field)), py(new.get(field))
    if a is None and b is None:
        return None
    if not (_number(a) and _number(b)):
        return finding(severity, "timing", run_id, new, field, a, b,
                       "%s %s -> %s" % (field, a, b))
    diff = b - a
    if abs(diff) <= abs_ms:
        return None
    if a > 0 and abs(diff) <= tol * a:
        return None
    rel = "%+.1f%%" % (100.0 * diff / a) if a > 0 else "from 0"
    return finding(severity, "timing", run_id, new, field, a, b,
                   "%s %s %s (%s -> %s ms, tolerance %g%%)"
                   % (field, "slower" if diff > 0 else "faster", rel, _fmt(a), _fmt(b),
                      100 * tol))


def _fmt(x, digits=3):
    ax = abs(x)
    if ax == 0:
        return "0"
    decimals = max(0, digits - 1 - int(math.floor(math.log10(ax))))
    return "%.*f" % (decimals, x)


def _records(df):
    """run_id -> row dict (last one wins), in file order."""
    out = {}
    for row in df.to_dict("records"):
        out[row["run_id"]] = row
    return out


def compare_runs(old_df, new_df, time_tol=0.25, time_abs_ms=0.0, strict_time=False,
                 anytime=(), quality_tol=0.05, exact=False):
    """Findings (list of dicts, errors first), counts and the clock-stopped runs for two result
    DataFrames (load_results(..., dedupe=False), so duplicates are seen).

    anytime     -- planner or label names whose runs are always treated as clock-stopped
    quality_tol -- relative SOC/makespan tolerance of clock-stopped runs; a larger change is a
                   warning
    exact       -- compare clock-stopped runs exactly too (their changes are errors)
    """
    findings = []
    old_index, new_index = _records(old_df), _records(new_df)
    # The sweep promises exactly one record per run; a duplicate is a harness defect.
    for side, df, index in (("OLD", old_df, old_index), ("NEW", new_df, new_index)):
        for run_id, where in duplicates(df).items():
            findings.append(finding(ERROR, "duplicate", run_id, index[run_id], None, None, None,
                                    "run_id appears %d times in %s (%s)"
                                    % (len(where), side, ", ".join(str(w) for w in where))))
    only_old = sorted(set(old_index) - set(new_index))
    only_new = sorted(set(new_index) - set(old_index))
    for run_id in only_old:
        findings.append(finding(ERROR, "only_old", run_id, old_index[run_id], None, None, None,
                                "run only in OLD (missing from NEW)"))
    for run_id in only_new:
        findings.append(finding(ERROR, "only_new", run_id, new_index[run_id], None, None, None,
                                "run only in NEW (not in OLD)"))
    common = [k for k in old_index if k in new_index]
    timing_severity = ERROR if strict_time else WARNING
    clock = {}  # label -> [runs compared with the tolerance, of which differed within it]
    for run_id in common:
        o, n = old_index[run_id], new_index[run_id]
        named = any(py(r.get("planner")) == name or py(r.get("label")) == name
                    for name in anytime for r in (o, n))
        by_clock = not exact and (named or stopped_by_clock(o) or stopped_by_clock(n))
        if by_clock:
            tally = clock.setdefault(py(n.get("label")) or py(n.get("planner")), [0, 0])
            tally[0] += 1
        outcome_changed = False
        within = False
        for field in ("success", "valid") + INSTANCE_FIELDS + QUALITY_FIELDS:
            a, b = py(o.get(field)), py(n.get(field))
            if same(a, b):
                continue
            if field in ("success", "valid"):
                outcome_changed = True
            if by_clock and field in QUALITY_FIELDS and _number(a) and _number(b) and a > 0:
                change = abs(b - a) / a
                if change <= quality_tol:
                    within = True
                    continue
                findings.append(finding(WARNING, "changed", run_id, n, field, a, b,
                                        "%s changed %s -> %s (%+.1f%%, beyond the %g%% tolerance "
                                        "of a run stopped by a clock)"
                                        % (field, json.dumps(a), json.dumps(b),
                                           100.0 * (b - a) / a, 100 * quality_tol)))
                continue
            severity = WARNING if (by_clock and field in QUALITY_FIELDS) else ERROR
            findings.append(finding(severity, "changed", run_id, n, field, a, b,
                                    "%s changed %s -> %s" % (field, json.dumps(a),
                                                             json.dumps(b))))
        if within:
            clock[py(n.get("label")) or py(n.get("planner"))][1] += 1
        sa, sb = py(o.get("status")), py(n.get("status"))
        if sa != sb and not outcome_changed:
            # timeout vs failed can flip with machine load; a run that now throws cannot.
            severity = ERROR if sb == "error" else WARNING
            error = py(n.get("error"))
            findings.append(finding(severity, "status", run_id, n, "status", sa, sb,
                                    "status changed %s -> %s%s"
                                    % (sa, sb, ": %s" % error if error else "")))
        if outcome_changed:
            continue  # timings of a run that now fails (or now succeeds) are not comparable
        for field in TIMING_FIELDS:
            f = compare_timing(run_id, o, n, field, time_tol, time_abs_ms, timing_severity)
            if f is not None:
                findings.append(f)
    findings.sort(key=lambda f: (f["severity"] != ERROR, f["run"] or "", f["run_id"],
                                 f["field"] or ""))
    counts = {"old_runs": len(old_index), "new_runs": len(new_index), "common": len(common),
              "only_old": len(only_old), "only_new": len(only_new),
              "clock_stopped": sum(v[0] for v in clock.values()),
              "errors": sum(1 for f in findings if f["severity"] == ERROR),
              "warnings": sum(1 for f in findings if f["severity"] == WARNING)}
    clock_report = [{"label": k, "runs": v[0], "within_tolerance": v[1]}
                    for k, v in sorted(clock.items(), key=lambda kv: sort_key(kv[0]))]
    return findings, counts, clock_report


def clock_notes(clock_report, quality_tol):
    notes = []
    for c in clock_report:
        notes.append("%d runs of %s were stopped by a clock (a matched budget or their time "
                     "limit): their soc and makespan are compared with a %g%% tolerance "
                     "(--quality-tol; --exact to compare them exactly); %d differed within it"
                     % (c["runs"], c["label"], 100 * quality_tol, c["within_tolerance"]))
    return notes


def provenance_notes(old_df, new_df):
    notes = []
    for key, what in (("host", "hosts"), ("build_type", "build types"), ("threads", "threads")):
        a = sorted(set(str(py(v)) for v in old_df.get(key, [])))
        b = sorted(set(str(py(v)) for v in new_df.get(key, [])))
        if a != b:
            notes.append("%s differ (OLD %s, NEW %s): timing differences are expected"
                         % (what, ",".join(a), ",".join(b)))
    revs = (sorted(set(str(py(v)) for v in old_df.get("git_rev", []))),
            sorted(set(str(py(v)) for v in new_df.get("git_rev", []))))
    notes.append("git_rev OLD %s, NEW %s" % (",".join(revs[0]), ",".join(revs[1])))
    return notes


def summary_line(counts):
    verdict = "FAIL" if counts["errors"] else "OK"
    return ("compare: %d runs in both, %d only in OLD, %d only in NEW; %d error%s, %d warning%s"
            " -> %s" % (counts["common"], counts["only_old"], counts["only_new"],
                        counts["errors"], "" if counts["errors"] == 1 else "s",
                        counts["warnings"], "" if counts["warnings"] == 1 else "s", verdict))


def main(argv=None):
    doc = __doc__.split("\n\n")
    ap = argparse.ArgumentParser(prog="python3 -m mapfbench.analysis compare",
                                 description=" ".join(doc[0].split()),
                                 epilog=" ".join(doc[1].split()))
    ap.add_argument("old", metavar="OLD", help="reference result directory or .jsonl file")
    ap.add_argument("new", metavar="NEW", help="new result directory or .jsonl file")
    ap.add_argument("--time-tol", type=float, default=0.25,
                    help="relative timing tolerance for tnbe_ms, total_ms, step_ms_p99 "
                         "(default 0.25 = 25%%)")
    ap.add_argument("--time-abs-ms", type=float, default=0.0,
                    help="ignore timing differences up to this many ms, since sub-millisecond "
                         "timings are mostly noise (default 0)")
    ap.add_argument("--strict-time", action="store_true",
                    help="timing changes beyond the tolerance are errors, not warnings")
    ap.add_argument("--quality-tol", type=float, default=0.05,
                    help="relative SOC/makespan tolerance of runs stopped by a clock (default "
                         "0.05 = 5%%); beyond it a change is a warning")
    ap.add_argument("--exact", action="store_true",
                    help="compare runs stopped by a clock exactly as well (changes are errors)")
    ap.add_argument("--anytime", action="append", default=[], metavar="NAME",
                    help="planner or label whose runs are always compared as stopped by a "
                         "clock, even when they finished early. Repeatable.")
    ap.add_argument("--json", action="store_true",
                    help="print one JSON object (findings, counts, summary) instead of text")
    args = ap.parse_args(argv)
    if args.time_tol < 0 or args.time_abs_ms < 0 or args.quality_tol < 0:
        ap.error("--time-tol, --time-abs-ms and --quality-tol must be non-negative")
    try:
        old = load_results(args.old, dedupe=False)
        new = load_results(args.new, dedupe=False)
        for side, path, df in (("OLD", args.old, old), ("NEW", args.new, new)):
            if len(df) == 0:
                raise ResultsError("%s %s: no results" % (side, path))
    except ResultsError as e:
        print("error: %s" % e, file=sys.stderr)
        return 2
    findings, counts, clock = compare_runs(old, new, args.time_tol, args.time_abs_ms,
                                           args.strict_time, args.anytime, args.quality_tol,
                                           args.exact)
    code = 1 if counts["errors"] else 0
    line = summary_line(counts)
    notes = provenance_notes(old, new) + clock_notes(clock, args.quality_tol)
    if args.json:
        json.dump({"old": args.old, "new": args.new, "counts": counts, "findings": findings,
                   "clock_stopped": clock, "notes": notes, "summary": line, "exit": code},
                  sys.stdout, indent=2)
        sys.stdout.write("\n")
        return code
    for note in notes:
        print("note: " + note)
    for f in findings:
        where = "%s, run %s" % (f["run"], f["run_id"]) if f["run"] else "run %s" % f["run_id"]
        print("%s %s (%s)" % (f["severity"], f["message"], where))
    print(line)
    return code


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BrokenPipeError:  # output piped into head: not an error of the comparison
        sys.stderr.close()
        sys.exit(0)
