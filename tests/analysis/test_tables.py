"""mapfbench.analysis.tables: the numbers in the tables, n in every row, and both formats."""

import contextlib
import io
import json
import math
import os
import tempfile
import unittest

from tests.analysis import SAMPLE, sample_lines

from mapfbench.analysis import tables
from mapfbench.analysis.results import load_results, records_frame


def paper_table(tabs, map_name):
    return next(t for t in tabs if t.title.startswith(map_name + ": FHHF vs"))


def row(table, **want):
    rows = [d for d in table.data if all(d.get(k) == v for k, v in want.items())]
    assert len(rows) == 1, (want, rows)
    return rows[0]


def gmean(xs):
    return math.exp(sum(math.log(x) for x in xs) / len(xs))


def record(run_id, planner, tnbe, soc, agents=100, horizon=None, seed=0, matched=None,
           success=True):
    return {"run_id": run_id, "planner": planner, "label": planner, "map": "m/tiny.map",
            "map_name": "tiny", "scen": "s/tiny-%d.scen" % seed, "agents": agents,
            "seed": seed, "horizon": horizon, "matched_run_id": matched, "success": success,
            "valid": success, "status": "solved" if success else "failed", "tnbe_ms": tnbe,
            "total_ms": tnbe * 10, "soc": soc if success else None, "soc_lb": 100,
            "makespan": 20, "makespan_lb": 18, "step_ms_p50": 1.0 if horizon else None,
            "step_ms_p99": 2.0 if horizon else None, "source": "test"}


class HandComputedGroup(unittest.TestCase):
    """Values a reader can check with a calculator."""

    def setUp(self):
        recs = []
        for seed, (t, soc) in enumerate([(10.0, 110), (12.0, 120), (14.0, 130)]):
            for h in (5, 10):
                recs.append(record("f%d-%d" % (seed, h), "fhhf", t, soc, horizon=h, seed=seed))
                # LaCAM* matched to each FHHF run: two copies of every instance.
                recs.append(record("b%d-%d" % (seed, h), "lacam_star", 20.0 + seed, 150,
                                   seed=seed, matched="f%d-%d" % (seed, h)))
        self.tables = tables.build_tables(records_frame(recs))
        self.row = row(paper_table(self.tables, "tiny"), agents=100, horizon=5)

    def test_geometric_means_and_intervals(self):
        r = self.row
        self.assertEqual((r["runs"], r["ok"], r["n"]), (3, 3, 3))
        self.assertAlmostEqual(r["tnbe_online"].center, gmean([10, 12, 14]))
        self.assertAlmostEqual(r["tnbe_base"].center, gmean([20, 21, 22]))
        # per-pair ratios 10/20, 12/21, 14/22, then their geometric mean
        self.assertAlmostEqual(r["tnbe_ratio"].center, gmean([10 / 20, 12 / 21, 14 / 22]))
        logs = [math.log(x) for x in (10 / 20, 12 / 21, 14 / 22)]
        m = sum(logs) / 3
        half = 4.302653 * math.sqrt(sum((v - m) ** 2 for v in logs) / 2) / math.sqrt(3)
        self.assertAlmostEqual(r["tnbe_ratio"].lo, math.exp(m - half), places=6)
        self.assertAlmostEqual(r["tnbe_ratio"].hi, math.exp(m + half), places=6)
        self.assertAlmostEqual(r["soc_online"].center, gmean([1.1, 1.2, 1.3]))
        self.assertAlmostEqual(r["soc_base"].center, 1.5)

    def test_rendered_cells(self):
        md = tables.render_markdown(self.tables, [])
        # 11.9 = (10 * 12 * 14)^(1/3); its interval exp(mean(log) -+ 4.302653 * sd(log) / sqrt 3)
        self.assertIn("| 100 | 5 | 3 | 3 | 100% | 100% | 11.9 (7.8–18.1) | 21.0 (18.6–23.6) "
                      "| 0.567 (0.420–0.765) | 1.00 | 2.00 | 1.197 (0.973–1.473) "
                      "| 1.500 (1.500–1.500) |", md)

    def test_matched_copies_are_one_observation_in_the_generic_table(self):
        generic = next(t for t in self.tables if t.title == "tiny: all planners")
        got = row(generic, label="lacam_star", agents=100)
        self.assertEqual((got["runs"], got["n"]), (6, 3))
        self.assertAlmostEqual(got["tnbe"].center, gmean([20, 21, 22]))


class SampleTables(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.df = load_results(SAMPLE)
        cls.tables = tables.build_tables(cls.df)
        cls.raw = [json.loads(line) for line in sample_lines()]

    def test_one_paper_table_and_one_generic_table_per_map(self):
        self.assertEqual([t.title for t in self.tables], [
            "random-32-32-10: FHHF vs LaCAM*", "warehouse-10-20-10-2-1: FHHF vs LaCAM*",
            "random-32-32-10: all planners", "warehouse-10-20-10-2-1: all planners"])
        self.assertEqual(len(paper_table(self.tables, "random-32-32-10").rows), 6)  # 3 N x 2 H

    def test_known_group_equals_the_geometric_mean_of_the_raw_records(self):
        # Independent of the module: pick the runs from the raw JSON and compute by hand.
        fhhf = [r for r in self.raw if r["planner"] == "fhhf" and r["agents"] == 100
                and r["horizon"] == 10 and r["map_name"] == "warehouse-10-20-10-2-1"]
        self.assertEqual(len(fhhf), 3)
        ids = {r["run_id"]: r for r in fhhf}
        base = {b["matched_run_id"]: b for b in self.raw if b.get("matched_run_id") in ids}
        got = row(paper_table(self.tables, "warehouse-10-20-10-2-1"), agents=100, horizon=10)
        self.assertAlmostEqual(got["tnbe_online"].center, gmean([r["tnbe_ms"] for r in fhhf]))
        self.assertAlmostEqual(got["tnbe_ratio"].center,
                               gmean([ids[k]["tnbe_ms"] / base[k]["tnbe_ms"] for k in ids]))
        self.assertAlmostEqual(got["soc_online"].center,
                               gmean([r["soc"] / r["soc_lb"] for r in fhhf]))
        self.assertAlmostEqual(got["step_p99"].center, gmean([r["step_ms_p99"] for r in fhhf]))

    def test_failed_run_is_counted_but_excluded_from_the_statistics(self):
        got = row(paper_table(self.tables, "random-32-32-10"), agents=150, horizon=5)
        self.assertEqual((got["runs"], got["ok"], got["n"]), (3, 2, 2))
        self.assertAlmostEqual(got["success_rate"], 2 / 3)
        self.assertEqual(got["tnbe_online"].n, 2)
        self.assertEqual(got["tnbe_ratio"].n, 2)
        self.assertEqual(got["soc_base"].n, 3)  # its LaCAM* partner did solve
        md = tables.render_markdown(self.tables, [])
        self.assertIn("| 150 | 5 | 3 | 2 | 66.7% | 100% |", md)
        # A statistic on another number of instances than the row's says so.
        self.assertRegex(md, r"\| 150 \| 5 \|[^\n]*, n=3 \|")

    def test_generic_table_covers_pibt(self):
        generic = next(t for t in self.tables if t.title == "random-32-32-10: all planners")
        got = row(generic, label="pibt", agents=50)
        raw = [r["tnbe_ms"] for r in self.raw if r["planner"] == "pibt" and r["agents"] == 50
               and r["map_name"] == "random-32-32-10"]
        self.assertEqual((got["runs"], got["n"]), (3, 3))
        self.assertAlmostEqual(got["tnbe"].center, gmean(raw))
        self.assertIsNone(got["horizon"])

    def test_without_lacam_star_the_baseline_is_what_the_results_hold(self):
        tabs = tables.build_tables(self.df[self.df["planner"] != "lacam_star"])
        self.assertEqual(tabs[0].title, "random-32-32-10: FHHF vs PIBT")

    def test_latex_uses_booktabs_and_escapes(self):
        tex = tables.render_latex(self.tables, ["note 100%"])
        for cmd in ("\\toprule", "\\midrule", "\\bottomrule", "\\begin{tabular}",
                    "\\addlinespace", "--"):
            self.assertIn(cmd, tex)
        self.assertEqual(tex.count("\\begin{table*}"), 4)
        self.assertIn("66.7\\%", tex)
        self.assertNotIn("–", tex)
        self.assertEqual(tables.latex_escape("a_b 5% #1 & c"), r"a\_b 5\% \#1 \& c")

    def test_formatting(self):
        from mapfbench.analysis.stats import Interval, positive_interval
        self.assertEqual(tables.fmt_interval(positive_interval([5.0])), "5.00")
        self.assertEqual(tables.fmt_interval(positive_interval([])), "–")
        self.assertEqual(tables.fmt_interval(Interval(2, 1.5, 1.234, 1.9), n=3),
                         "1.50 (1.23–1.90), n=2")
        self.assertEqual(tables.fmt_num(0.012345), "0.0123")
        self.assertEqual(tables.fmt_num(1234.4), "1234")


class CommandLine(unittest.TestCase):
    def run_main(self, argv):
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = tables.main(argv)
        return code, out.getvalue(), err.getvalue()

    def test_both_formats_to_files(self):
        with tempfile.TemporaryDirectory() as d:
            code, out, _ = self.run_main([SAMPLE, "--out", os.path.join(d, "t.md")])
            self.assertEqual(code, 0)
            for ext in (".md", ".tex"):
                path = os.path.join(d, "t" + ext)
                self.assertIn(path, out)
                self.assertGreater(os.path.getsize(path), 1000)
            with open(os.path.join(d, "t.md"), encoding="utf-8") as f:
                self.assertIn("### random-32-32-10: FHHF vs LaCAM*", f.read())

    def test_markdown_to_stdout_states_the_statistics_and_exclusions(self):
        code, out, _ = self.run_main([SAMPLE, "--format", "markdown"])
        self.assertEqual(code, 0)
        self.assertIn("Geometric mean, 95% CI (t on logs) over instances", out)
        self.assertIn("excluded 1 of 90 runs", out)
        self.assertNotIn("\\toprule", out)

    def test_bootstrap_intervals(self):
        code, out, _ = self.run_main([SAMPLE, "--format", "markdown", "--interval", "bootstrap"])
        self.assertEqual(code, 0)
        self.assertIn("Geometric mean, 95% CI (percentile bootstrap)", out)

    def test_empty_input_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "results.jsonl")
            open(path, "w").close()
            code, _, err = self.run_main([d])
        self.assertEqual(code, 2)
        self.assertIn("no results", err)


if __name__ == "__main__":
    unittest.main()
