"""mapfbench.Sweep: the C++ sweep runner from Python, with a progress callback, the same runs as
`mapfbench sweep`, Python components in the sweep, and its results as a DataFrame."""

import json
import os
import shutil
import tempfile
import unittest

import mapfbench
from tests.python import cli, stable
from tests.python.test_components import ConflictComponents

CONFIG = {
    "name": "py-sweep",
    "maps": ["data/maps/warehouse-small.map"],
    "scenarios": {"files": "data/scen/warehouse-small-random-1.scen"},
    "agents": [20, 40],
    "seeds": [0, 1],
    "horizons": [5],
    "time_limit_s": 30,
    "planners": [
        {"planner": "fhhf", "label": "fhhf-cc", "params": {"grouper": "conflict_components"}},
        {"planner": "fhhf", "label": "fhhf-py", "params": {"grouper": "py_cc"}},
        {"planner": "pibt"},
    ],
}


def read_jsonl(path):
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


class Sweeps(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="mapfbench-pysweep-")
        self.reg = mapfbench.register("grouper", "py_cc", ConflictComponents)

    def tearDown(self):
        self.reg.remove()
        shutil.rmtree(self.dir, ignore_errors=True)

    def test_run_with_a_progress_callback_and_read_the_results(self):
        sweep = mapfbench.Sweep(CONFIG)
        self.assertEqual(sweep.name, "py-sweep")
        self.assertEqual(sweep.default_out, "results/py-sweep")
        plan = sweep.plan(self.dir)
        self.assertEqual(len(plan), 12)  # 2 N x 2 seeds x 3 planners
        seen = []
        out = os.path.join(self.dir, "out")
        summary = sweep.run(out, progress=lambda rec, done, total: seen.append(
            (rec["run_id"], rec["label"], done, total)))
        self.assertEqual((summary["planned"], summary["ran"], summary["failed"]), (12, 12, 0))
        self.assertEqual([s[2:] for s in seen], [(i, 12) for i in range(1, 13)])
        records = read_jsonl(os.path.join(out, "results.jsonl"))
        self.assertEqual([r["run_id"] for r in records], [s[0] for s in seen])
        self.assertEqual(sorted(r["run_id"] for r in records), sorted(p["run_id"] for p in plan))
        # The Python grouper's runs are the C++ twin's runs, named as such in the record.
        by = {(r["label"], r["agents"], r["seed"]): r for r in records}
        for n in (20, 40):
            for seed in (0, 1):
                self.assertEqual(by[("fhhf-py", n, seed)]["soc"], by[("fhhf-cc", n, seed)]["soc"])
                self.assertEqual(by[("fhhf-py", n, seed)]["components"]["grouper"], "py_cc")
        df = sweep.results(out)
        self.assertEqual(len(df), 12)
        self.assertTrue(df["ok"].all())
        self.assertEqual(set(df["components.grouper"].dropna()), {"conflict_components", "py_cc"})
        # Resumed: nothing left to run, no callback.
        again = sweep.run(out, resume=True, progress=lambda *a: self.fail("nothing to run"))
        self.assertEqual((again["skipped"], again["ran"]), (12, 0))

    def test_the_same_runs_as_the_cli(self):
        config = dict(CONFIG, planners=[CONFIG["planners"][0], CONFIG["planners"][2]])
        path = os.path.join(self.dir, "cfg.json")  # JSON is YAML
        with open(path, "w") as f:
            json.dump(dict(config, maps=[os.path.abspath(config["maps"][0])],
                           scenarios={"files": os.path.abspath(config["scenarios"]["files"])}),
                      f)
        r = cli("sweep", path, "--out", os.path.join(self.dir, "cli"), "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        mapfbench.Sweep(path).run(os.path.join(self.dir, "py"), progress=False)
        a = read_jsonl(os.path.join(self.dir, "cli", "results.jsonl"))
        b = read_jsonl(os.path.join(self.dir, "py", "results.jsonl"))
        self.assertEqual([stable(x) for x in a], [stable(x) for x in b])

    def test_parallel_jobs_with_a_python_component_give_the_same_records(self):
        one = os.path.join(self.dir, "one")
        two = os.path.join(self.dir, "two")
        calls = []
        mapfbench.Sweep(CONFIG).run(one, progress=False)
        mapfbench.Sweep(CONFIG).run(two, jobs=2, progress=lambda r, d, t: calls.append(d))
        self.assertEqual(sorted(calls), list(range(1, 13)))
        key = lambda r: r["run_id"]  # noqa: E731 - jobs=2 records in completion order
        a = sorted(read_jsonl(os.path.join(one, "results.jsonl")), key=key)
        b = sorted(read_jsonl(os.path.join(two, "results.jsonl")), key=key)
        self.assertEqual([stable(x) for x in a], [stable(x) for x in b])

    def test_a_callback_that_raises_stops_the_sweep_keeping_what_ran(self):
        def stop(rec, done, total):
            if done == 2:
                raise KeyboardInterrupt("enough")

        out = os.path.join(self.dir, "out")
        with self.assertRaises(KeyboardInterrupt):
            mapfbench.Sweep(CONFIG).run(out, progress=stop)
        self.assertEqual(len(read_jsonl(os.path.join(out, "results.jsonl"))), 2)
        summary = mapfbench.Sweep(CONFIG).run(out, resume=True, progress=False)
        self.assertEqual((summary["skipped"], summary["ran"]), (2, 10))

    def test_process_isolation_refuses_python_components(self):
        sweep = mapfbench.Sweep(dict(CONFIG, isolation="process"))
        with self.assertRaisesRegex(mapfbench.Error, r"planner entry 'fhhf-py' uses the Python "
                                                     r"component 'py_cc', which cannot run under "
                                                     r"isolation: process"):
            sweep.run(os.path.join(self.dir, "out"), progress=False)
        # Without Python components, process isolation works from Python too.
        plain = dict(CONFIG, isolation="process", agents=[20], seeds=[0],
                     planners=[CONFIG["planners"][2]])
        summary = mapfbench.Sweep(plain).run(os.path.join(self.dir, "plain"), progress=False)
        self.assertEqual((summary["ran"], summary["failed"]), (1, 0))

    def test_a_python_planner_that_takes_goal_changes_runs_lifelong(self):
        class Greedy(mapfbench.OnlinePlanner):
            """steps each agent into a free neighbour closer to its goal; goals via set_goals"""

            def reset(self, instance):
                self.map = instance.map
                self.cur = instance.start_cells.tolist()
                self.goals = instance.goal_cells.tolist()
                self.calls = self.changed = 0

            def set_goals(self, goals):
                self.calls += 1
                self.changed += sum(1 for a, g in zip(self.goals, goals.tolist()) if a != g)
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
                return {"set_goals_calls": self.calls, "goals_changed": self.changed}

        class OneShot(Greedy):
            set_goals = None  # no set_goals: a one-shot planner

        lifelong = {"name": "py-lifelong", "maps": CONFIG["maps"], "agents": [12],
                    "time_limit_s": 30, "lifelong": {"steps": 150, "tasks": {"seeds": [0]}},
                    "planners": [{"planner": "py_greedy"}]}
        with mapfbench.register("planner", "py_greedy", Greedy), \
                mapfbench.register("planner", "py_oneshot", OneShot):
            out = os.path.join(self.dir, "lifelong")
            summary = mapfbench.Sweep(lifelong).run(out, progress=False)
            self.assertEqual((summary["ran"], summary["failed"]), (1, 0))
            [r] = read_jsonl(os.path.join(out, "results.jsonl"))
            self.assertEqual((r["mode"], r["status"], r["steps"]), ("lifelong", "completed", 150))
            self.assertTrue(r["valid"])
            # Goals reach the planner before every step; a goal changes only after a finished
            # errand (one-errand tasks), and the tasks got finished by following them.
            self.assertEqual(r["stats"]["set_goals_calls"], 150)
            self.assertGreater(r["tasks_finished"], 12)
            self.assertGreater(r["stats"]["goals_changed"], 0)
            self.assertLessEqual(r["stats"]["goals_changed"], r["errands_finished"])
            self.assertAlmostEqual(r["throughput"], r["tasks_finished"] / 150)
            refused = dict(lifelong, planners=[{"planner": "py_oneshot"}])
            with self.assertRaisesRegex(mapfbench.Error, r"planners\[0\] \('py_oneshot'\): "
                                                         r"planner 'py_oneshot' cannot run "
                                                         r"lifelong MAPF: it is not an online "
                                                         r"planner that accepts new goals "
                                                         r"between steps$"):
                mapfbench.Sweep(refused).run(os.path.join(self.dir, "no"), progress=False)

    def test_bad_configs_raise_the_cli_messages(self):
        with self.assertRaisesRegex(mapfbench.Error, r"^<sweep yaml>:2: unknown key 'agent' in "
                                                     r"the sweep configuration; accepted: "):
            mapfbench.Sweep.from_yaml("maps: [data/maps/warehouse-small.map]\nagent: [3]\n")
        with self.assertRaisesRegex(mapfbench.Error, "nope.yaml"):
            mapfbench.Sweep("nope.yaml")


if __name__ == "__main__":
    unittest.main()
