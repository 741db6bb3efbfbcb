"""mapfbench.lifelong against the CLI: the same run gives the same record, solution and finished
errands; a Python online planner with set_goals runs for the one call; bad input raises
mapfbench.Error with the CLI's message."""

import json
import os
import tempfile
import unittest

import numpy as np

import mapfbench
from tests.python import WAREHOUSE_MAP, cli, read_lacam, stable

TINY = os.path.join("tests", "data", "lifelong", "tiny.domain", "tiny_4.json")


def cli_lifelong(*args):
    """The CLI's record, solution and events (array (E, 6)) for one lifelong run."""
    with tempfile.TemporaryDirectory() as d:
        out, ev = os.path.join(d, "solution.txt"), os.path.join(d, "events.jsonl")
        r = cli("lifelong", *args, "--output", out, "--events", ev)
        assert r.returncode == 0, r.stderr
        record = json.loads(r.stdout.splitlines()[-1])
        with open(ev, encoding="utf-8") as f:
            events = [json.loads(line) for line in f]
        rows = [[e[k] for k in ("t", "agent", "task", "errand", "x", "y")] for e in events]
        return record, read_lacam(out), np.array(rows, dtype=np.int32).reshape(-1, 6)


class Greedy(mapfbench.OnlinePlanner):
    """steps each agent into a free neighbour closer to its goal; goals via set_goals"""

    def reset(self, instance):
        self.map = instance.map
        self.cur = instance.start_cells.tolist()
        self.goals = instance.goal_cells.tolist()
        self.calls = 0

    def set_goals(self, goals):
        self.calls += 1
        self.goals = goals.tolist()

    def d(self, a, c):
        (gx, gy), (x, y) = self.map.xy(self.goals[a]), self.map.xy(c)
        return abs(gx - x) + abs(gy - y)

    def step(self):
        occupied, nxt = set(self.cur), list(self.cur)
        for a in range(len(nxt)):
            c = self.cur[a]
            best = min(self.map.neighbors(c), key=lambda v: (self.d(a, v), v))
            if self.d(a, best) < self.d(a, c) and best not in occupied:
                occupied.add(best)
                nxt[a] = best
        self.cur = nxt
        return nxt

    def stats(self):
        return {"set_goals_calls": self.calls}


class TestLifelong(unittest.TestCase):
    def test_a_generated_instance_gives_the_cli_record_solution_and_events(self):
        for planner in ("pibt", "fhhf"):
            with self.subTest(planner=planner):
                record, solution, events = mapfbench.lifelong(
                    map=WAREHOUSE_MAP, agents=30, tasks_seed=3, planner=planner,
                    params={"horizon": 5} if planner == "fhhf" else None, steps=200, threads=2)
                sets = ["--set", "horizon=5"] if planner == "fhhf" else []
                c_record, c_solution, c_events = cli_lifelong(
                    "--map", WAREHOUSE_MAP, "--agents", 30, "--tasks-seed", 3, "--planner",
                    planner, *sets, "--steps", 200, "--threads", 2)
                self.assertEqual(stable(record), stable(c_record))
                self.assertEqual(record["status"], "completed")
                self.assertEqual(solution.shape, (201, 30, 2))
                np.testing.assert_array_equal(solution, c_solution)
                np.testing.assert_array_equal(events, c_events)
                # Every event is an agent standing on its errand at that step.
                for t, agent, _task, _errand, x, y in events:
                    self.assertEqual(tuple(solution[t, agent]), (x, y))
                self.assertEqual(len(events), record["errands_finished"])

    def test_a_lorr_problem_with_fewer_agents_and_another_scheduler(self):
        result = mapfbench.lifelong(TINY, "windowed", steps=60, agents=3, scheduler="fcfs",
                                    step_time_limit=1000, label="w")
        c_record, c_solution, _ = cli_lifelong("--problem", TINY, "--planner", "windowed",
                                               "--steps", 60, "--agents", 3, "--scheduler",
                                               "fcfs", "--step-time-limit", 1000, "--label", "w")
        self.assertEqual(stable(result.record), stable(c_record))
        self.assertEqual((result.record["agents"], result.record["label"]), (3, "w"))
        np.testing.assert_array_equal(result.solution, c_solution)
        self.assertIn("throughput=", repr(result))

    def test_solution_false_keeps_no_solution(self):
        record, solution, events = mapfbench.lifelong(TINY, "pibt", steps=30, solution=False)
        self.assertEqual((solution, events), (None, None))
        self.assertEqual(record["steps"], 30)

    def test_a_python_planner_class_runs_for_this_call_only(self):
        before = mapfbench.registered()
        record, solution, events = mapfbench.lifelong(map=WAREHOUSE_MAP, agents=12,
                                                      planner=Greedy, steps=150)
        self.assertEqual(mapfbench.registered(), before)
        self.assertEqual((record["status"], record["label"]), ("completed", "Greedy"))
        self.assertTrue(record["valid"])
        self.assertEqual(record["stats"]["set_goals_calls"], 150)
        self.assertGreater(record["tasks_finished"], 12)
        self.assertEqual(len(events), record["errands_finished"])
        # The executed steps, checked here too: waits or unit moves, no two agents on a cell.
        self.assertEqual(int(np.abs(np.diff(solution, axis=0)).sum(axis=2).max()), 1)
        for config in solution:
            self.assertEqual(len({tuple(c) for c in config}), 12)

        class OneShot(Greedy):
            set_goals = None

        with self.assertRaisesRegex(mapfbench.Error, r"cannot run lifelong MAPF: it is not an "
                                                     r"online planner that accepts new goals"):
            mapfbench.lifelong(map=WAREHOUSE_MAP, agents=12, planner=OneShot, steps=10)
        self.assertEqual(mapfbench.registered(), before)

    def test_bad_input_raises_the_cli_messages(self):
        with self.assertRaisesRegex(TypeError, "needs the planner"):
            mapfbench.lifelong(TINY, steps=10)
        with self.assertRaisesRegex(TypeError, "a problem file, or map= with agents="):
            mapfbench.lifelong(TINY, "pibt", map=WAREHOUSE_MAP, steps=10)
        with self.assertRaisesRegex(TypeError, "needs agents="):
            mapfbench.lifelong(map=WAREHOUSE_MAP, planner="pibt", steps=10)
        with self.assertRaisesRegex(mapfbench.Error, r"^steps: expects an int >= 1, got 0$"):
            mapfbench.lifelong(TINY, "pibt", steps=0)
        with self.assertRaisesRegex(mapfbench.Error, r"^scheduler_params\['nope'\]: scheduler "
                                                     r"'greedy': unknown parameter 'nope'; "
                                                     r"accepted: whole_task$"):
            mapfbench.lifelong(TINY, "pibt", steps=10, scheduler_params={"nope": 1})
        with self.assertRaisesRegex(mapfbench.Error, "nope.json"):
            mapfbench.lifelong("nope.json", "pibt", steps=10)


if __name__ == "__main__":
    unittest.main()
