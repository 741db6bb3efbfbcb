"""The loader (results -> one flat DataFrame), the statistics (one observation per instance,
geometric means with positive intervals) and the pairing of online and baseline runs."""

import contextlib
import io
import json
import math
import os
import tempfile
import unittest

from tests.analysis import SAMPLE, SAMPLE_TORN, sample_lines, write_jsonl

from mapfbench.analysis import paper, results, stats
from mapfbench.analysis.results import ResultsError, load_results


def write_lines(directory, name, lines):
    path = os.path.join(directory, name)
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    return path


def log_t_by_hand(xs, t_crit):
    """The log-space t interval computed without the module: for checking it."""
    logs = [math.log(x) for x in xs]
    n = len(logs)
    m = sum(logs) / n
    s = math.sqrt(sum((v - m) ** 2 for v in logs) / (n - 1))
    h = t_crit * s / math.sqrt(n)
    return math.exp(m), math.exp(m - h), math.exp(m + h)


class PositiveInterval(unittest.TestCase):
    def test_geometric_mean_and_log_t_interval_of_three_values(self):
        s = stats.positive_interval([10, 12, 14])
        # t(0.975, 2) = 4.302653 from any table; gmean = 1680^(1/3) = 11.887844
        center, lo, hi = log_t_by_hand([10, 12, 14], 4.302653)
        self.assertEqual(s.n, 3)
        self.assertAlmostEqual(s.center, 11.887844, places=5)
        self.assertAlmostEqual(s.center, center, places=9)
        self.assertAlmostEqual(s.lo, lo, places=5)
        self.assertAlmostEqual(s.hi, hi, places=5)

    def test_five_values_at_99_percent(self):
        xs = [1.0, 2.0, 3.0, 4.0, 5.0]
        s = stats.positive_interval(xs, level=0.99)
        _, lo, hi = log_t_by_hand(xs, 4.604095)  # t(0.995, 4)
        self.assertAlmostEqual(s.lo, lo, places=5)
        self.assertAlmostEqual(s.hi, hi, places=5)

    def test_interval_never_leaves_the_positive_axis(self):
        # Symmetric Student-t on these gives 0.120 +- 0.379: a negative lower bound for a time.
        xs = [0.01, 0.05, 0.3]
        mean = sum(xs) / 3
        sd = math.sqrt(sum((x - mean) ** 2 for x in xs) / 2)
        self.assertLess(mean - 4.302653 * sd / math.sqrt(3), 0)
        for method in stats.METHODS:
            s = stats.positive_interval(xs, method=method)
            self.assertGreater(s.lo, 0, method)
            self.assertLess(s.lo, s.center, method)
            self.assertGreater(s.hi, s.center, method)

    def test_ratio_and_its_inverse_have_reciprocal_geometric_means(self):
        xs = [0.5, 0.25, 2.0, 0.8]
        a = stats.positive_interval(xs)
        b = stats.positive_interval([1 / x for x in xs])
        self.assertAlmostEqual(a.center * b.center, 1.0)
        self.assertAlmostEqual(a.lo * b.hi, 1.0)

    def test_bootstrap_is_deterministic_and_brackets_the_geometric_mean(self):
        xs = [3.1, 2.7, 4.4, 3.9, 2.2, 5.0, 3.3]
        a = stats.positive_interval(xs, method="bootstrap")
        b = stats.positive_interval(xs, method="bootstrap")
        self.assertEqual(a, b)
        self.assertTrue(a.lo < a.center < a.hi)

    def test_missing_values_are_dropped_and_one_value_has_no_interval(self):
        s = stats.positive_interval([None, 1.0, float("nan"), 4.0])
        self.assertEqual(s.n, 2)
        self.assertAlmostEqual(s.center, 2.0)
        one = stats.positive_interval([5.0])
        self.assertEqual(one.n, 1)
        self.assertAlmostEqual(one.center, 5.0)
        self.assertTrue(math.isnan(one.lo) and math.isnan(one.hi))
        self.assertEqual(stats.positive_interval([]).n, 0)

    def test_bad_arguments(self):
        with self.assertRaises(ValueError):
            stats.positive_interval([1, 2], level=1.5)
        with self.assertRaises(ValueError):
            stats.positive_interval([1, 2], method="student")


class Loading(unittest.TestCase):
    def test_sample_loads_every_record_into_one_flat_frame(self):
        df = load_results(SAMPLE)
        self.assertEqual(len(df), 90)
        self.assertEqual(df["planner"].value_counts().to_dict(),
                         {"fhhf": 36, "lacam_star": 36, "pibt": 18})
        self.assertEqual(sorted(set(df["map_name"])),
                         ["random-32-32-10", "warehouse-10-20-10-2-1"])
        # params, stats and components become dotted columns
        for column in ("params.horizon", "params.congestion.max_rounds", "stats.groups_mean",
                       "stats.nodes", "components.grouper", "source", "ok", "soc_ratio"):
            self.assertIn(column, df.columns)
        first = json.loads(sample_lines()[0])
        row = df.iloc[0]
        self.assertEqual(row["params.horizon"], first["params"]["horizon"])
        self.assertEqual(row["components.grouper"], first["components"]["grouper"])
        self.assertAlmostEqual(row["soc_ratio"], first["soc"] / first["soc_lb"])
        self.assertEqual(row["source"], "%s:1" % SAMPLE)

    def test_integers_stay_integers(self):
        df = load_results(SAMPLE)
        self.assertEqual(str(df["agents"].dtype), "int64")
        # one failed run has soc null: nullable Int64, not float
        self.assertEqual(str(df["soc"].dtype), "Int64")
        self.assertEqual(int(df["soc"].isna().sum()), 1)
        self.assertEqual(str(df["success"].dtype), "bool")

    def test_directory_is_read_through_results_jsonl(self):
        with tempfile.TemporaryDirectory() as d:
            write_lines(d, "results.jsonl", sample_lines())
            self.assertEqual(len(load_results(d)), 90)

    def test_torn_last_line_is_skipped_with_a_warning(self):
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            torn = load_results(SAMPLE_TORN)
        self.assertEqual(list(torn["run_id"]), list(load_results(SAMPLE)["run_id"]))
        self.assertIn("warning:", err.getvalue())
        self.assertIn("sample_results_torn.jsonl:91", err.getvalue())

    def test_trailing_empty_lines_are_fine(self):
        with tempfile.TemporaryDirectory() as d:
            path = write_lines(d, "r.jsonl", sample_lines()[:3] + ["", "", ""])
            self.assertEqual(len(load_results(path)), 3)

    def test_bad_middle_line_names_file_and_line(self):
        lines = sample_lines()[:4]
        lines[2] = lines[2][:40]  # torn, but not the last line: real corruption
        with tempfile.TemporaryDirectory() as d:
            path = write_lines(d, "r.jsonl", lines)
            with self.assertRaises(ResultsError) as ctx:
                load_results(path)
            self.assertIn("%s:3:" % path, str(ctx.exception))
            self.assertIn("unparsable", str(ctx.exception))

    def test_non_object_and_missing_keys_are_rejected(self):
        good = sample_lines()[0]
        broken = json.loads(good)
        del broken["success"]
        with tempfile.TemporaryDirectory() as d:
            path = write_lines(d, "a.jsonl", ["[1, 2]", good])
            with self.assertRaisesRegex(ResultsError, r"a\.jsonl:1: expected a JSON object"):
                load_results(path)
            path = write_lines(d, "b.jsonl", [good, json.dumps(broken)])
            with self.assertRaisesRegex(ResultsError, r"b\.jsonl:2: .*success"):
                load_results(path)

    def test_missing_path_and_directory_without_results(self):
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaisesRegex(ResultsError, "has no results.jsonl"):
                load_results(d)
            with self.assertRaisesRegex(ResultsError, "no such file"):
                load_results(os.path.join(d, "nope.jsonl"))

    def test_defaults_are_derived_from_the_record(self):
        rec = {"run_id": "x", "planner": "fhhf", "agents": 3, "success": True, "valid": True,
               "map": "maps/empty-8-8.map", "params": {"horizon": 7}}
        with tempfile.TemporaryDirectory() as d:
            row = load_results(write_jsonl(d, [rec])).iloc[0]
        self.assertEqual((row["map_name"], row["label"], row["horizon"]), ("empty-8-8", "fhhf", 7))

    def test_duplicates_keep_the_last_with_a_warning(self):
        recs = [{"run_id": r, "planner": "p", "agents": 1, "success": True, "valid": True,
                 "v": v} for r, v in (("a", 1), ("b", 2), ("a", 3))]
        err = io.StringIO()
        with tempfile.TemporaryDirectory() as d, contextlib.redirect_stderr(err):
            kept = load_results(write_jsonl(d, recs))
        self.assertEqual(list(zip(kept["run_id"], kept["v"])), [("b", 2), ("a", 3)])
        self.assertIn("appears 2 times", err.getvalue())


class OnePerInstance(unittest.TestCase):
    def test_summarize_counts_matched_copies_of_an_instance_once(self):
        df = load_results(SAMPLE)
        got = stats.summarize(df, "tnbe_ms", by=["map_name", "label", "agents"])
        row = got[(got["map_name"] == "random-32-32-10") & (got["label"] == "lacam_star") &
                  (got["agents"] == 50)].iloc[0]
        # 6 LaCAM* runs (matched to H=5 and to H=10) on 3 instances: n = 3, each instance the
        # median of its two copies.
        self.assertEqual(row["n"], 3)
        raw = [json.loads(line) for line in sample_lines()]
        per_instance = {}
        for r in raw:
            if (r["planner"], r["map_name"], r["agents"]) == ("lacam_star", "random-32-32-10", 50):
                per_instance.setdefault((r["scen"], r["seed"]), []).append(r["tnbe_ms"])
        medians = [sum(v) / 2 for v in per_instance.values()]
        self.assertEqual(len(medians), 3)
        gmean = math.exp(sum(math.log(m) for m in medians) / 3)
        self.assertAlmostEqual(row["gmean"], gmean)

    def test_summarize_leaves_out_runs_that_did_not_count(self):
        df = load_results(SAMPLE)
        got = stats.summarize(df, "tnbe_ms", by=["map_name", "label", "horizon", "agents"])
        row = got[(got["map_name"] == "random-32-32-10") & (got["label"] == "fhhf") &
                  (got["horizon"] == 5) & (got["agents"] == 150)].iloc[0]
        self.assertEqual(row["n"], 2)

    def test_exclusions_report_the_failed_run(self):
        df = load_results(SAMPLE)
        self.assertEqual(results.exclusions(df), {("random-32-32-10", "fhhf", 5): {"failed": 1}})
        self.assertIn("excluded 1 of 90 runs", results.exclusion_lines(df)[0])


class Pairing(unittest.TestCase):
    def setUp(self):
        self.df = load_results(SAMPLE)
        self.online = self.df[self.df["planner"] == "fhhf"]
        self.base = self.df[self.df["planner"] == "lacam_star"]

    def test_matched_run_id_pairs_each_fhhf_run_with_its_own_lacam_star(self):
        report = paper.pair_runs(self.online, self.base)
        self.assertEqual(len(report.pairs), 36)
        self.assertFalse(report.unpaired or report.ambiguous)
        for _, p in report.pairs.iterrows():
            self.assertEqual(p["how"], "matched")
            self.assertEqual(self.base.loc[p["baseline"], "matched_run_id"],
                             self.online.loc[p["online"], "run_id"])

    def test_falls_back_to_the_same_instance(self):
        # One unmatched baseline per instance, as a sweep with a fixed time limit produces.
        first = self.base.drop_duplicates(list(results.INSTANCE)).copy()
        first["matched_run_id"] = None
        report = paper.pair_runs(self.online, first)
        self.assertEqual(len(report.pairs), 36)
        for _, p in report.pairs.iterrows():
            self.assertEqual(p["how"], "instance")
            self.assertEqual(paper.instance_key(self.online.loc[p["online"]]),
                             paper.instance_key(first.loc[p["baseline"]]))

    def test_two_unmatched_candidates_are_ambiguous_not_guessed(self):
        base = self.base.copy()
        base["matched_run_id"] = None  # two per instance
        report = paper.pair_runs(self.online, base)
        self.assertEqual((len(report.pairs), len(report.ambiguous)), (0, 36))

    def test_a_baseline_matched_to_another_run_is_not_reused(self):
        h5 = self.online[self.online["horizon"] == 5]
        h10_ids = set(self.online.loc[self.online["horizon"] == 10, "run_id"])
        only_h10 = self.base[self.base["matched_run_id"].isin(h10_ids)]
        report = paper.pair_runs(self.online, only_h10)
        self.assertEqual(len(report.pairs), 18)
        self.assertEqual(set(self.online.loc[report.unpaired, "run_id"]), set(h5["run_id"]))


class ChoosingPlanners(unittest.TestCase):
    def test_defaults_and_what_the_results_hold(self):
        df = load_results(SAMPLE)
        self.assertEqual(paper.choose_planners(df), ("fhhf", "lacam_star"))
        no_star = df[df["planner"] != "lacam_star"]
        self.assertEqual(paper.choose_planners(no_star), ("fhhf", "pibt"))
        offline = df[df["planner"] != "fhhf"]
        self.assertEqual(paper.choose_planners(offline), (None, "lacam_star"))

    def test_a_named_planner_must_be_present(self):
        df = load_results(SAMPLE)
        with self.assertRaisesRegex(ResultsError, r"no runs of baseline planner 'lacam' "
                                                  r"\(planners/labels present: fhhf, "
                                                  r"lacam_star, pibt\)"):
            paper.choose_planners(df, baseline="lacam")


if __name__ == "__main__":
    unittest.main()
