"""analysis/lifelong.py: grouping, medians over runs, both tables, the figure, bad input."""

import contextlib
import io
import json
import os
import sys
import tempfile
import unittest

from tests.analysis import ANALYSIS

# analysis/lifelong.py is a script, not a module of the package: imported from its folder.
sys.path.insert(0, ANALYSIS)
import lifelong  # noqa: E402


def record(label, agents, throughput, p99, seed=0, problem=None, map_name="wh", success=True):
    return {"run_id": "%s-%d-%d" % (label, agents, seed), "mode": "lifelong", "planner": label,
            "label": label, "problem": problem, "map_name": map_name, "agents": agents,
            "seed": seed, "success": success, "valid": success,
            "status": "completed" if success else "timeout", "steps": 100,
            "throughput": throughput, "tasks_finished": int(throughput * 100),
            "step_ms_p50": p99 / 2, "step_ms_p99": p99, "step_ms_max": p99 * 2,
            "step_overruns": 0, "step_time_limit_ms": 100.0}


class Lifelong(unittest.TestCase):
    def write(self, records, extra_lines=()):
        d = tempfile.mkdtemp()
        path = os.path.join(d, "results.jsonl")
        with open(path, "w", encoding="utf-8") as f:
            for r in records:
                f.write(json.dumps(r) + "\n")
            for line in extra_lines:
                f.write(line + "\n")
        return d

    def test_medians_per_group_and_only_lifelong_records(self):
        recs = [record("fhhf", 200, 1.0, 10, seed=0), record("fhhf", 200, 2.0, 30, seed=1),
                record("fhhf", 200, 9.0, 50, seed=2), record("pibt", 200, 0.5, 1),
                record("pibt", 200, 0.7, 1, seed=1, success=False),
                {"run_id": "x", "planner": "lacam", "agents": 3, "success": True,
                 "valid": True}]
        rows = lifelong.summarize(lifelong.load([self.write(recs)]))
        self.assertEqual(len(rows), 2)
        fhhf = rows[0]
        self.assertEqual((fhhf["label"], fhhf["n"], fhhf["ok"]), ("fhhf", 3, 3))
        self.assertEqual(fhhf["throughput"], 2.0)
        self.assertEqual(fhhf["step_ms_p99"], 30)
        pibt = rows[1]
        # Failed runs count in n but not in the medians.
        self.assertEqual((pibt["n"], pibt["ok"], pibt["throughput"]), (2, 1, 0.5))

    def test_instances_are_problems_or_maps(self):
        self.assertEqual(lifelong.instance_of(record("a", 1, 1, 1, problem="x/random-example_400.json")),
                         "random-example_400")
        self.assertEqual(lifelong.instance_of(record("a", 1, 1, 1)), "wh")

    def test_tables(self):
        d = self.write([record("fhhf", 200, 1.25, 10.5), record("pibt", 200, 1.0, 2.0),
                        record("pibt", 1000, 3.0, 4.0)])
        rows = lifelong.summarize(lifelong.load([d]))
        long = lifelong.table(rows).splitlines()
        self.assertEqual(long[2], "| wh | 200 | fhhf | 1 (1) | 1.250 | 125 | 5.25 | 10.50 | 21.00 | 0 |")
        wide = lifelong.wide_table(rows).splitlines()
        self.assertEqual(wide[0], "| instance | N | fhhf | pibt |")
        self.assertEqual(wide[2], "| wh | 200 | **1.250 (10.5)** | 1.000 (2.0) |")
        self.assertEqual(wide[3], "| wh | 1000 | – | **3.000 (4.0)** |")

    def test_torn_last_line_is_skipped_a_bad_middle_line_is_an_error(self):
        d = self.write([record("fhhf", 200, 1.0, 10)], extra_lines=['{"run_id": "tor'])
        with contextlib.redirect_stderr(io.StringIO()) as err:
            self.assertEqual(len(lifelong.load([d])), 1)
        self.assertIn("torn last line skipped", err.getvalue())
        d = self.write([record("fhhf", 200, 1.0, 10)], extra_lines=["garbage", "{}"])
        with self.assertRaises(lifelong.LifelongError) as e:
            lifelong.load([d])
        self.assertIn("results.jsonl:2: not a JSON record", str(e.exception))

    def test_cli(self):
        d = self.write([record("fhhf", 200, 1.0, 10)])
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            self.assertEqual(lifelong.main(["table", d, "--wide"]), 0)
        self.assertIn("| wh | 200 | **1.000 (10.0)** |", out.getvalue())
        empty = self.write([])
        with contextlib.redirect_stderr(io.StringIO()) as err:
            self.assertEqual(lifelong.main(["table", empty]), 2)
        self.assertIn("error: no lifelong records", err.getvalue())

    def test_figure(self):
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            self.skipTest("matplotlib missing")
        d = self.write([record("fhhf", 200, 1.0, 10), record("fhhf", 1000, 3.0, 20),
                        record("pibt", 200, 0.9, 1), record("pibt", 1000, 2.0, 2)])
        png = os.path.join(d, "t.png")
        with contextlib.redirect_stdout(io.StringIO()):
            self.assertEqual(lifelong.main(["figure", d, "--out", png]), 0)
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")


class Trips(unittest.TestCase):
    # A 5 x 3 map with a wall: from (0,0) to (4,0) is 4 by Manhattan but 8 around the wall.
    MAP = "type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n.....\n"

    def files(self, solution, events):
        d = tempfile.mkdtemp()
        paths = []
        for name, text in (("m.map", self.MAP), ("s.txt", solution), ("e.jsonl", events)):
            paths.append(os.path.join(d, name))
            with open(paths[-1], "w", encoding="utf-8") as f:
                f.write(text)
        return paths

    def test_trips_against_the_shortest_distances(self):
        # Agent 0 goes around the wall in 8 steps (its shortest path), finishing (4,0) at t=8;
        # agent 1 waits a step, then takes 2 steps to (1,2), distance 2: one step of excess.
        path0 = [(0, 0), (0, 1), (0, 2), (1, 2), (2, 2), (3, 2), (4, 2), (4, 1), (4, 0)]
        path1 = [(1, 0), (1, 0), (1, 1), (1, 2)] + [(1, 2)] * 5
        solution = "agents=2\nlifelong=1\nsolution=\n" + "".join(
            "%d:(%d,%d),(%d,%d),\n" % (t, a[0], a[1], b[0], b[1])
            for t, (a, b) in enumerate(zip(path0, path1)))
        events = ('{"t": 3, "agent": 1, "task": 0, "errand": 0, "x": 1, "y": 2}\n'
                  '{"t": 8, "agent": 0, "task": 1, "errand": 0, "x": 4, "y": 0}\n')
        m, sol, ev = self.files(solution, events)
        rows = lifelong.trips(m, sol, ev)
        self.assertEqual(rows, [(1, 0, 3, 3, 2), (0, 0, 8, 8, 8)])
        self.assertEqual(lifelong.trip_summary(rows).splitlines()[2],
                         "| 2 | 5.500 | 5.000 | 0.5000 | 50.00 % |")
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            self.assertEqual(lifelong.main(["trips", "--map", m, "--solution", sol,
                                            "--events", ev]), 0)
        self.assertIn("| 2 | 5.500 |", out.getvalue())

    def test_bad_trip_inputs(self):
        m, sol, ev = self.files("solution=\n0:(0,0),\n", '{"t": 5, "agent": 0, "x": 1, "y": 1}\n')
        with self.assertRaisesRegex(lifelong.LifelongError, r"e.jsonl:1: agent 0 at t=5 is not in"):
            lifelong.trips(m, sol, ev)
        m, sol, ev = self.files("solution=\n0:(0,0),\n", "not json\n")
        with self.assertRaisesRegex(lifelong.LifelongError, r"e.jsonl:1: expected an event"):
            lifelong.trips(m, sol, ev)
        m, sol, ev = self.files("agents=1\n", "")
        with self.assertRaisesRegex(lifelong.LifelongError, r"s.txt: no 'solution=' section"):
            lifelong.trips(m, sol, ev)


class Seeds(unittest.TestCase):
    def rec(self, label, tasks_seed, throughput, agents=200, success=True):
        r = record(label, agents, throughput, 1.0, success=success)
        r["tasks_seed"] = tasks_seed
        r["run_id"] = "%s-%d-%d" % (label, agents, tasks_seed)
        return r

    def write(self, records):
        d = tempfile.mkdtemp()
        with open(os.path.join(d, "results.jsonl"), "w", encoding="utf-8") as f:
            for r in records:
                f.write(json.dumps(r) + "\n")
        return d

    def test_per_seed_rows_and_family_figures(self):
        # Seeds 0-3: fhhf ahead on 1 and 3, behind on 0, equal on 2; seed 4 has no pibt run,
        # seed 5's pibt run failed: both left out of the pairs.
        recs = [self.rec("pibt", 0, 10.0), self.rec("fhhf", 0, 9.0),
                self.rec("pibt", 1, 10.0), self.rec("fhhf", 1, 12.0),
                self.rec("pibt", 2, 8.0), self.rec("fhhf", 2, 8.0),
                self.rec("pibt", 3, 5.0), self.rec("fhhf", 3, 6.0),
                self.rec("fhhf", 4, 7.0),
                self.rec("pibt", 5, 1.0, success=False), self.rec("fhhf", 5, 7.0),
                self.rec("pibt", 0, 50.0, agents=1000), self.rec("fhhf", 0, 55.0, agents=1000),
                self.rec("windowed", 0, 99.0)]
        families, unpaired = lifelong.pair_seeds(lifelong.load([self.write(recs)]), "pibt", "fhhf")
        self.assertEqual(families[("wh", 200)],
                         [(0, 10.0, 9.0), (1, 10.0, 12.0), (2, 8.0, 8.0), (3, 5.0, 6.0)])
        self.assertEqual(unpaired, 3)
        s = lifelong.seeds_summary(families[("wh", 200)])
        self.assertEqual((s["n"], s["ahead"], s["behind"], s["equal"]), (4, 2, 1, 1))
        self.assertAlmostEqual(s["base_mean"], 8.25)
        self.assertAlmostEqual(s["other_mean"], 8.75)
        self.assertAlmostEqual(s["base_median"], 9.0)
        self.assertAlmostEqual(s["other_median"], 8.5)
        # Ratios 0.9, 1.2, 1.0, 1.2: median 1.1.
        self.assertAlmostEqual(s["ratio_median"], 1.1)
        self.assertAlmostEqual(s["ratio_geomean"], (0.9 * 1.2 * 1.0 * 1.2) ** 0.25)
        # Two ahead and one behind (the tie dropped): P(split at least this uneven) = 1.
        self.assertEqual(s["p"], 1.0)
        text = lifelong.seeds_tables(families, "pibt", "fhhf", unpaired).splitlines()
        self.assertEqual(text[0], "wh, N = 200")
        self.assertEqual(text[2], "| tasks seed | pibt | fhhf | fhhf / pibt |")
        self.assertEqual(text[4], "| 0 | 10.0000 | 9.0000 | 0.9000 |")
        self.assertIn("| wh | 200 | 4 | 8.2500 | 8.7500 | 9.0000 | 8.5000 | 1.1000 |", "\n".join(text))
        self.assertIn("| 2 / 1 / 1 | 1.000 |", "\n".join(text))
        self.assertIn("| wh | 1000 | 1 |", "\n".join(text))
        self.assertEqual(text[-1], "3 run(s) without a completed partner left out.")

    def test_sign_test(self):
        self.assertEqual(lifelong.sign_test_p(0, 0), 1.0)
        # 10 of 10 one way: 2 / 1024.
        self.assertAlmostEqual(lifelong.sign_test_p(10, 0), 2.0 / 1024)
        # 12 against 8: the tails up to 8 of 20, doubled.
        tail = sum(__import__("math").comb(20, i) for i in range(9)) / 2.0 ** 20
        self.assertAlmostEqual(lifelong.sign_test_p(12, 8), 2 * tail)

    def test_cli_and_errors(self):
        d = self.write([self.rec("pibt", 0, 10.0), self.rec("fhhf", 0, 11.0)])
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            self.assertEqual(lifelong.main(["seeds", d, "--base", "pibt", "--other", "fhhf"]), 0)
        self.assertIn("| 0 | 10.0000 | 11.0000 | 1.1000 |", out.getvalue())
        with contextlib.redirect_stderr(io.StringIO()) as err:
            self.assertEqual(lifelong.main(["seeds", d, "--base", "pibt", "--other", "x"]), 2)
        self.assertIn("error: no tasks seed has completed runs of both pibt and x", err.getvalue())
        twice = self.write([self.rec("pibt", 0, 10.0), self.rec("pibt", 0, 10.5)])
        with self.assertRaisesRegex(lifelong.LifelongError,
                                    r"results.jsonl:2: a second pibt run for wh N=200 tasks seed 0"):
            lifelong.pair_seeds(lifelong.load([twice]), "pibt", "fhhf")


if __name__ == "__main__":
    unittest.main()
