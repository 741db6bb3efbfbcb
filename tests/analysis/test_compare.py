"""analysis/compare.py (python3 -m mapfbench.analysis compare) through its command line: exit
codes and messages of the nightly check, and the tolerance for runs stopped by a clock."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

from tests.analysis import ANALYSIS, SAMPLE, SAMPLE_TORN, sample_lines

SCRIPT = os.path.join(ANALYSIS, "compare.py")  # the wrapper of mapfbench.analysis.compare


def run(*args):
    proc = subprocess.run([sys.executable, SCRIPT] + list(args), capture_output=True,
                          text=True, timeout=60)
    return proc.returncode, proc.stdout, proc.stderr


class Compare(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="mapfbench-cmp-")
        self.records = [json.loads(line) for line in sample_lines()]

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def write(self, name, records):
        path = os.path.join(self.dir, name)
        with open(path, "w", encoding="utf-8") as f:
            for r in records:
                f.write(json.dumps(r) + "\n")
        return path

    def find(self, **want):
        return next(r for r in self.records if all(r.get(k) == v for k, v in want.items()))

    def test_identical_inputs_exit_zero(self):
        code, out, err = run(SAMPLE, SAMPLE)
        self.assertEqual(code, 0, err)
        self.assertTrue(out.rstrip().splitlines()[-1].startswith("compare: 90 runs in both"))
        self.assertTrue(out.rstrip().endswith("-> OK"))
        self.assertNotIn("ERROR", out)

    def test_a_result_directory_is_accepted(self):
        os.makedirs(os.path.join(self.dir, "old"))
        shutil.copy(SAMPLE, os.path.join(self.dir, "old", "results.jsonl"))
        code, _, err = run(os.path.join(self.dir, "old"), SAMPLE)
        self.assertEqual(code, 0, err)

    def test_torn_last_line_is_not_a_change(self):
        code, out, err = run(SAMPLE, SAMPLE_TORN)
        self.assertEqual(code, 0)
        self.assertIn("torn", err)

    def test_changed_soc_is_an_error(self):
        r = self.find(planner="fhhf", map_name="warehouse-10-20-10-2-1", agents=100, horizon=10,
                      seed=1)
        old_soc = r["soc"]
        r["soc"] = old_soc + 7
        new = self.write("new.jsonl", self.records)
        code, out, _ = run(SAMPLE, new)
        self.assertEqual(code, 1)
        self.assertIn("ERROR soc changed %d -> %d (fhhf H=10 warehouse-10-20-10-2-1 N=100 "
                      "seed=1, run %s)" % (old_soc, old_soc + 7, r["run_id"]), out)
        self.assertIn("1 error, 0 warnings -> FAIL", out.splitlines()[-1])

    def test_success_flip_is_an_error(self):
        r = self.find(planner="pibt", agents=150, seed=0)
        r.update(success=False, valid=False, status="timeout", soc=None)
        code, out, _ = run(SAMPLE, self.write("new.jsonl", self.records))
        self.assertEqual(code, 1)
        self.assertIn("ERROR success changed true -> false", out)
        self.assertIn("ERROR valid changed true -> false", out)

    def test_timing_drift_only_warns_unless_strict(self):
        r = self.find(planner="lacam_star", agents=50, seed=2)
        r["tnbe_ms"] = r["tnbe_ms"] * 1.5
        new = self.write("new.jsonl", self.records)
        code, out, _ = run(SAMPLE, new)
        self.assertEqual(code, 0)
        self.assertIn("WARNING tnbe_ms slower +50.0%", out)
        self.assertEqual(run(SAMPLE, new, "--strict-time")[0], 1)
        self.assertEqual(run(SAMPLE, new, "--time-tol", "0.6")[0], 0)
        self.assertNotIn("WARNING", run(SAMPLE, new, "--time-tol", "0.6")[1])

    def test_small_timing_drift_within_tolerance_is_silent(self):
        r = self.find(planner="fhhf", agents=150, horizon=5, seed=0)
        r["total_ms"] *= 1.2
        code, out, _ = run(SAMPLE, self.write("new.jsonl", self.records))
        self.assertEqual(code, 0)
        self.assertNotIn("WARNING", out)

    def test_missing_and_extra_runs(self):
        dropped = self.records.pop(10)
        extra = dict(self.records[0], run_id="0000000000000000")
        code, out, _ = run(SAMPLE, self.write("new.jsonl", self.records + [extra]))
        self.assertEqual(code, 1)
        self.assertIn("run only in OLD (missing from NEW)", out)
        self.assertIn(dropped["run_id"], out)
        self.assertIn("run only in NEW", out)
        self.assertIn("1 only in OLD, 1 only in NEW", out)

    def test_duplicate_run_id_is_an_error(self):
        code, out, _ = run(SAMPLE, self.write("new.jsonl", self.records + [self.records[3]]))
        self.assertEqual(code, 1)
        self.assertIn("appears 2 times in NEW", out)

    def test_a_run_stopped_by_a_clock_is_compared_with_a_tolerance(self):
        # The sample's LaCAM* runs used their whole (matched) time: stopped by a clock.
        r = self.find(planner="lacam_star", agents=100, seed=0)
        r["soc"] += 3
        new = self.write("new.jsonl", self.records)
        code, out, _ = run(SAMPLE, new)
        self.assertEqual(code, 0, out)
        self.assertNotIn("WARNING", out)
        self.assertIn("note: 36 runs of lacam_star were stopped by a clock (a matched budget or "
                      "their time limit): their soc and makespan are compared with a 5% "
                      "tolerance (--quality-tol; --exact to compare them exactly); 1 differed "
                      "within it", out)
        # Exactly, as before: an error.
        code, out, _ = run(SAMPLE, new, "--exact")
        self.assertEqual(code, 1)
        self.assertIn("ERROR soc changed", out)
        # Beyond the tolerance: a warning naming it, not a failure.
        r["soc"] = int(r["soc"] * 1.2)
        code, out, _ = run(SAMPLE, self.write("new.jsonl", self.records))
        self.assertEqual(code, 0)
        self.assertRegex(out, r"WARNING soc changed \d+ -> \d+ \(\+\d+\.\d%, beyond the 5% "
                              r"tolerance of a run stopped by a clock\)")
        # A deterministic planner's SOC is still compared exactly.
        f = self.find(planner="pibt", agents=100, seed=0)
        f["soc"] += 1
        self.assertEqual(run(SAMPLE, self.write("new.jsonl", self.records))[0], 1)

    def test_a_matched_budget_marks_a_run_stopped_by_a_clock(self):
        # A record as the harness writes it: budget_ms set, time_limit_s the hard limit.
        for r in self.records:
            if r["planner"] == "lacam_star":
                r["budget_ms"], r["time_limit_s"] = r["total_ms"], 30.0
        old = self.write("old.jsonl", self.records)
        r = self.find(planner="lacam_star", agents=50, seed=1)
        r["soc"] += 2
        code, out, _ = run(old, self.write("new.jsonl", self.records))
        self.assertEqual(code, 0, out)
        self.assertIn("1 differed within it", out)

    def test_anytime_names_a_planner_compared_with_the_tolerance(self):
        r = self.find(planner="fhhf", agents=50, horizon=10, seed=1)
        r["soc"] += 1
        new = self.write("new.jsonl", self.records)
        self.assertEqual(run(SAMPLE, new)[0], 1)
        code, out, _ = run(SAMPLE, new, "--anytime", "fhhf")
        self.assertEqual(code, 0, out)
        self.assertIn("runs of fhhf were stopped by a clock", out)

    def test_json_output(self):
        r = self.find(planner="fhhf", agents=50, horizon=5, seed=0)
        r["makespan"] += 1
        code, out, _ = run("--json", SAMPLE, self.write("new.jsonl", self.records))
        self.assertEqual(code, 1)
        doc = json.loads(out)
        self.assertEqual(doc["exit"], 1)
        self.assertEqual(doc["counts"]["errors"], 1)
        self.assertEqual(doc["counts"]["common"], 90)
        f = doc["findings"][0]
        self.assertEqual((f["severity"], f["field"], f["run_id"], f["new"] - f["old"]),
                         ("ERROR", "makespan", r["run_id"], 1))

    def test_bad_input_exits_two_with_file_and_line(self):
        lines = sample_lines()
        lines[4] = lines[4][:30]
        bad = os.path.join(self.dir, "bad.jsonl")
        with open(bad, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
        code, _, err = run(SAMPLE, bad)
        self.assertEqual(code, 2)
        self.assertIn("%s:5: unparsable JSON line" % bad, err)
        code, _, err = run(SAMPLE, os.path.join(self.dir, "nope"))
        self.assertEqual(code, 2)
        self.assertIn("no such file or directory", err)
        empty = os.path.join(self.dir, "empty.jsonl")
        open(empty, "w").close()
        code, _, err = run(empty, SAMPLE)
        self.assertEqual(code, 2)
        self.assertIn("OLD %s: no results" % empty, err)

    def test_help(self):
        code, out, _ = run("--help")
        self.assertEqual(code, 0)
        self.assertIn("--time-tol", out)
        self.assertIn("Exit status", out)


if __name__ == "__main__":
    unittest.main()
