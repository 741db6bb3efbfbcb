#!/usr/bin/env python3
"""Nightly reproducibility check: compare two mapfbench result sets run by run. Changes in
success, validity, SOC or makespan are errors (the planners are deterministic); timing drift
beyond a tolerance is a warning.

Exit status: 0 nothing changed (timing warnings allowed), 1 a deterministic change or a run
missing on one side, 2 bad input.
"""

import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import mapfbench_results as mr  # noqa: E402

ERROR, WARNING = "ERROR", "WARNING"
# Instance properties: a change means the map or scenario was read differently.
INSTANCE_FIELDS = ("soc_lb", "makespan_lb")
QUALITY_FIELDS = ("soc", "makespan")


def describe(r):
    h = r.get("horizon")
    parts = [r.get("label") or r.get("planner")]
    if h is not None:
        parts.append("H=%s" % h)
    parts += [str(r.get("map_name")), "N=%s" % r.get("agents"), "seed=%s" % r.get("seed")]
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


def compare_timing(run_id, old, new, field, tol, abs_ms, severity):
    a, b = old.get(field), new.get(field)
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
                   % (field, "slower" if diff > 0 else "faster", rel, mr.fmt_num(a),
                      mr.fmt_num(b), 100 * tol))


def compare_runs(old_records, new_records, time_tol=0.25, time_abs_ms=0.0, strict_time=False,
                 anytime=()):
    """Findings (list of dicts, errors first) and counts for two lists of records."""
    findings = []
    old_index, old_dups = mr.index_by_run_id(old_records)
    new_index, new_dups = mr.index_by_run_id(new_records)
    # The sweep promises exactly one record per run; a duplicate is a harness defect.
    for side, dups, index in (("OLD", old_dups, old_index), ("NEW", new_dups, new_index)):
        for run_id, where in sorted(dups.items()):
            findings.append(finding(ERROR, "duplicate", run_id, index[run_id], None, None, None,
                                    "run_id appears %d times in %s (%s)"
                                    % (len(where), side, ", ".join(where))))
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
    for run_id in common:
        o, n = old_index[run_id], new_index[run_id]
        may_vary = any(mr.matches_name(n, name) or mr.matches_name(o, name) for name in anytime)
        outcome_changed = False
        for field in ("success", "valid") + INSTANCE_FIELDS + QUALITY_FIELDS:
            a, b = o.get(field), n.get(field)
            if same(a, b):
                continue
            severity = WARNING if (may_vary and field in QUALITY_FIELDS) else ERROR
            if field in ("success", "valid"):
                outcome_changed = True
            findings.append(finding(severity, "changed", run_id, n, field, a, b,
                                    "%s changed %s -> %s" % (field, json.dumps(a),
                                                             json.dumps(b))))
        sa, sb = o.get("status"), n.get("status")
        if sa != sb and not outcome_changed:
            # timeout vs failed can flip with machine load; a run that now throws cannot.
            severity = ERROR if sb == "error" else WARNING
            findings.append(finding(severity, "status", run_id, n, "status", sa, sb,
                                    "status changed %s -> %s%s"
                                    % (sa, sb, ": %s" % n.get("error") if n.get("error")
                                       else "")))
        if outcome_changed:
            continue  # timings of a run that now fails (or now succeeds) are not comparable
        for field in mr.TIMING_FIELDS:
            f = compare_timing(run_id, o, n, field, time_tol, time_abs_ms, timing_severity)
            if f is not None:
                findings.append(f)
    findings.sort(key=lambda f: (f["severity"] != ERROR, f["run"] or "", f["run_id"],
                                 f["field"] or ""))
    counts = {"old_runs": len(old_index), "new_runs": len(new_index), "common": len(common),
              "only_old": len(only_old), "only_new": len(only_new),
              "errors": sum(1 for f in findings if f["severity"] == ERROR),
              "warnings": sum(1 for f in findings if f["severity"] == WARNING)}
    return findings, counts


def provenance_notes(old_records, new_records):
    notes = []
    for key, what in (("host", "hosts"), ("build_type", "build types"), ("threads", "threads")):
        a = sorted(set(str(r.get(key)) for r in old_records))
        b = sorted(set(str(r.get(key)) for r in new_records))
        if a != b:
            notes.append("%s differ (OLD %s, NEW %s): timing differences are expected"
                         % (what, ",".join(a), ",".join(b)))
    revs = (sorted(set(str(r.get("git_rev")) for r in old_records)),
            sorted(set(str(r.get("git_rev")) for r in new_records)))
    notes.append("git_rev OLD %s, NEW %s" % (",".join(revs[0]), ",".join(revs[1])))
    return notes


def summary_line(counts):
    verdict = ("FAIL" if counts["errors"] else "OK")
    return ("compare: %d runs in both, %d only in OLD, %d only in NEW; %d error%s, %d warning%s"
            " -> %s" % (counts["common"], counts["only_old"], counts["only_new"],
                        counts["errors"], "" if counts["errors"] == 1 else "s",
                        counts["warnings"], "" if counts["warnings"] == 1 else "s", verdict))


def main(argv=None):
    ap = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0].replace("\n", " "),
        epilog=__doc__.split("\n\n")[1].replace("\n", " "))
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
    ap.add_argument("--anytime", action="append", default=[], metavar="NAME",
                    help="planner or label whose SOC/makespan may vary with timing (an anytime "
                         "planner under a time budget); its quality changes become warnings. "
                         "Repeatable.")
    ap.add_argument("--json", action="store_true",
                    help="print one JSON object (findings, counts, summary) instead of text")
    args = ap.parse_args(argv)
    if args.time_tol < 0 or args.time_abs_ms < 0:
        ap.error("--time-tol and --time-abs-ms must be non-negative")
    try:
        old = mr.load(args.old)
        new = mr.load(args.new)
        for side, path, recs in (("OLD", args.old, old), ("NEW", args.new, new)):
            if not recs:
                raise mr.ResultsError("%s %s: no results" % (side, path))
    except mr.ResultsError as e:
        print("error: %s" % e, file=sys.stderr)
        return 2
    findings, counts = compare_runs(old, new, args.time_tol, args.time_abs_ms, args.strict_time,
                                    args.anytime)
    code = 1 if counts["errors"] else 0
    line = summary_line(counts)
    if args.json:
        json.dump({"old": args.old, "new": args.new, "counts": counts, "findings": findings,
                   "notes": provenance_notes(old, new), "summary": line, "exit": code},
                  sys.stdout, indent=2)
        sys.stdout.write("\n")
        return code
    for note in provenance_notes(old, new):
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
