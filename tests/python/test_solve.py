"""mapfbench.solve against the CLI: the same run gives the same solution, SOC and record, and bad
input raises mapfbench.Error with the CLI's message."""

import json
import os
import tempfile
import unittest

import numpy as np

import mapfbench
from tests.python import (EMPTY_MAP, EMPTY_SCEN, RANDOM_MAP, RANDOM_SCEN, WAREHOUSE_MAP,
                          WAREHOUSE_SCEN, cli, read_lacam, stable)


def cli_solve(map_path, scen, agents, planner, sets=(), seed=0, threads=1, time_limit=60):
    """The CLI's record and solution for one run."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "solution.txt")
        args = ["solve", "--map", map_path, "--scen", scen, "--agents", agents, "--planner",
                planner, "--seed", seed, "--threads", threads, "--time-limit", time_limit,
                "--output", out]
        for s in sets:
            args += ["--set", s]
        r = cli(*args)
        assert r.returncode in (0, 1), r.stderr
        record = json.loads(r.stdout.splitlines()[-1])
        solution = read_lacam(out) if record["success"] else None
    # --output names the file in the record; solve() writes none (it returns the solution).
    assert record["solution_file"] in (out, None), record["solution_file"]
    record["solution_file"] = None
    return record, solution


def cli_error(*args):
    r = cli(*args)
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    line = r.stderr.strip()
    assert line.startswith("error: "), line
    return line[len("error: "):]


class SameAsTheCli(unittest.TestCase):
    def check(self, map_path, scen, agents, planner, params, sets, seed=0, threads=1):
        rec, sol = cli_solve(map_path, scen, agents, planner, sets, seed, threads)
        got = mapfbench.solve(map_path, scen, agents, planner, params, seed=seed,
                              threads=threads)
        self.assertEqual(got.record["soc"], rec["soc"])
        self.assertEqual(stable(got.record), stable(rec))
        self.assertEqual(got.solution.dtype, np.int32)
        self.assertEqual(got.solution.shape, (rec["steps"] + 1, agents, 2))
        np.testing.assert_array_equal(got.solution, sol)
        # The record's keys in the documented order, as the CLI prints them.
        self.assertEqual(list(got.record), list(rec))
        return got

    def test_pibt(self):
        self.check(RANDOM_MAP, RANDOM_SCEN, 100, "pibt", {}, [], seed=1)

    def test_fhhf_with_parameters_and_two_threads(self):
        got = self.check(WAREHOUSE_MAP, WAREHOUSE_SCEN, 80, "fhhf",
                         {"horizon": 7, "congestion": {"name": "enlarge", "max_rounds": 5}},
                         ["horizon=7", "congestion=enlarge", "congestion.max_rounds=5"], seed=2,
                         threads=2)
        self.assertEqual(got.record["params"]["congestion.max_rounds"], 5)
        self.assertEqual(got.record["horizon"], 7)

    def test_lacam(self):
        self.check(EMPTY_MAP, EMPTY_SCEN, 20, "lacam", {}, [], seed=3)

    def test_an_unsolved_run_is_a_record_not_an_exception(self):
        got = mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 20, "pibt", {"max_steps": 1})
        rec, _ = cli_solve(EMPTY_MAP, EMPTY_SCEN, 20, "pibt", ["max_steps=1"])
        self.assertFalse(got.record["success"])
        self.assertIsNone(got.solution)
        self.assertEqual(stable(got.record), stable(rec))


class Arguments(unittest.TestCase):
    def test_unpacks_as_record_and_solution(self):
        record, solution = mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 5, "pibt")
        self.assertTrue(record["success"])
        self.assertEqual(solution[0].tolist(),
                         mapfbench.Instance(EMPTY_MAP, EMPTY_SCEN, 5).starts.tolist())

    def test_an_instance_or_loaded_files_instead_of_paths(self):
        by_path = mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 6, "pibt", seed=4)
        inst = mapfbench.Instance(EMPTY_MAP, EMPTY_SCEN, 6)
        by_instance = mapfbench.solve(inst, planner="pibt", seed=4)
        by_objects = mapfbench.solve(mapfbench.load_map(EMPTY_MAP),
                                     mapfbench.load_scenario(EMPTY_SCEN), 6, "pibt", seed=4)
        for other in (by_instance, by_objects):
            np.testing.assert_array_equal(other.solution, by_path.solution)
            self.assertEqual(stable(other.record), stable(by_path.record))
        self.assertEqual(by_instance.instance.map.name, "empty-8-8")

    def test_the_solution_validates_independently(self):
        got = mapfbench.solve(RANDOM_MAP, RANDOM_SCEN, 60, "fhhf", {"horizon": 5}, threads=2)
        metrics = mapfbench.validate(got.instance, got.solution)
        self.assertEqual(metrics["soc"], got.record["soc"])
        self.assertEqual(metrics["makespan"], got.record["makespan"])
        self.assertEqual(metrics["soc_lb"], got.record["soc_lb"])

    def test_label_seed_threads_time_limit_reach_the_record(self):
        r = mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "fhhf", seed=9, threads=2, time_limit=5,
                            label="mine").record
        self.assertEqual((r["label"], r["seed"], r["threads"], r["time_limit_s"]),
                         ("mine", 9, 2, 5.0))

    def test_python_argument_errors(self):
        with self.assertRaises(TypeError):
            mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4)
        with self.assertRaises(TypeError):
            mapfbench.solve(EMPTY_MAP, planner="pibt")
        # As the CLI says it of --threads and --time-limit.
        with self.assertRaisesRegex(mapfbench.Error, r"^threads: expects an int >= 1, got 0$"):
            mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "pibt", threads=0)
        with self.assertRaisesRegex(mapfbench.Error, r"^time_limit: expects a float > 0, got -1$"):
            mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "pibt", time_limit=-1)
        with self.assertRaisesRegex(mapfbench.Error, r"params\['swap'\]: None is not a parameter"):
            mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "pibt", {"swap": None})


class SameErrorsAsTheCli(unittest.TestCase):
    def test_unknown_planner(self):
        msg = cli_error("solve", "--map", EMPTY_MAP, "--scen", EMPTY_SCEN, "-N", 4, "-p", "nope")
        with self.assertRaises(mapfbench.Error) as e:
            mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "nope")
        self.assertEqual(str(e.exception), msg)
        self.assertTrue(msg.startswith("unknown planner 'nope'; available: fhhf,"), msg)

    def test_missing_map_and_too_many_agents(self):
        msg = cli_error("solve", "--map", "nope.map", "--scen", EMPTY_SCEN, "-N", 4, "-p", "pibt")
        with self.assertRaises(mapfbench.Error) as e:
            mapfbench.solve("nope.map", EMPTY_SCEN, 4, "pibt")
        self.assertEqual(str(e.exception), msg)
        msg = cli_error("solve", "--map", EMPTY_MAP, "--scen", EMPTY_SCEN, "-N", 400, "-p", "pibt")
        with self.assertRaises(mapfbench.Error) as e:
            mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 400, "pibt")
        self.assertEqual(str(e.exception), msg)
        with self.assertRaises(mapfbench.Error) as e:
            mapfbench.Instance(EMPTY_MAP, EMPTY_SCEN, 400)
        self.assertEqual(str(e.exception), msg)

    def test_parameter_errors_name_the_value_as_python_gave_it(self):
        # The CLI names the value's source "--set KEY", Python "params['KEY']"; the rest of the
        # message is the same.
        for key, value, text in (("hoizon", 3, "3"), ("horizon", "abc", "abc"),
                                 ("grouper", "nope", "nope")):
            msg = cli_error("solve", "--map", EMPTY_MAP, "--scen", EMPTY_SCEN, "-N", 4, "-p",
                            "fhhf", "--set", "%s=%s" % (key, text))
            with self.assertRaises(mapfbench.Error) as e:
                mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "fhhf", {key: value})
            self.assertEqual(str(e.exception).replace("params['%s']" % key, "--set %s" % key),
                             msg)


class Listing(unittest.TestCase):
    def test_planners_and_components_are_the_cli_catalogue(self):
        r = cli("list", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(mapfbench.catalog(), json.loads(r.stdout))
        names = [p["name"] for p in mapfbench.planners()]
        self.assertEqual(names, ["fhhf", "fhhf_plus", "lacam", "lacam_star", "pibt", "windowed"])
        pibt = next(p for p in mapfbench.planners() if p["name"] == "pibt")
        self.assertEqual(pibt["params"][0]["key"], "max_steps")
        groupers = [c["name"] for c in mapfbench.components("grouper")]
        self.assertIn("conflict_components", groupers)
        self.assertIn("resolver", mapfbench.components())
        with self.assertRaisesRegex(mapfbench.Error, "unknown role 'nope'; available: "):
            mapfbench.components("nope")


if __name__ == "__main__":
    unittest.main()
