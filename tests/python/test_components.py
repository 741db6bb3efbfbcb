"""Components written in Python, registered at run time and run by the C++ planner: a Python
grouper gives exactly its C++ twin's result, a Python resolver is deterministic at any thread
count, a whole online planner in Python is validated like every planner, errors name the
component, and registrations stay in this process."""

import json
import math
import subprocess
import sys
import threading
import unittest

import numpy as np

import mapfbench
from tests.python import (EMPTY_MAP, EMPTY_SCEN, RANDOM_MAP, RANDOM_SCEN, WAREHOUSE_MAP,
                          WAREHOUSE_SCEN, cli, stable)


class ConflictComponents(mapfbench.Grouper):
    """agents linked by detected conflicts share a group (Python twin of conflict_components)"""

    def group(self, ctx, agents, conflicts):
        position = {a: i for i, a in enumerate(agents.tolist())}
        parent = list(range(len(agents)))

        def find(x):
            while parent[x] != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x

        for a, b in conflicts.tolist():
            if a in position and b in position:
                ra, rb = find(position[a]), find(position[b])
                if ra != rb:
                    parent[max(ra, rb)] = min(ra, rb)
        return [find(i) for i in range(len(agents))]  # one label per agent


class GreedyResolver(mapfbench.Resolver):
    """prioritized greedy steps toward the goal, around committed agents and earlier members"""

    def __init__(self, params, ctx):
        self.wait_first = params.get("wait_first", False, "try waiting before moving")

    def resolve(self, ctx, group, committed):
        horizon, current, priority = ctx.horizon, ctx.current, ctx.priority
        order = sorted(range(len(group)), key=lambda i: (-priority[group[i]], group[i]))
        paths = np.zeros((len(group), horizon + 1), dtype=np.int32)
        taken = {}  # (cell, k) -> member
        for i in order:
            a = int(group[i])
            c = int(current[a])
            paths[i, 0] = c
            for k in range(1, horizon + 1):
                moves = sorted(ctx.neighbors(c), key=lambda v: (ctx.dist(a, v), v))
                options = [c] + moves if self.wait_first else moves + [c]
                for v in options:
                    if not committed.move_allowed(c, v, k) or (v, k) in taken:
                        continue
                    j = taken.get((c, k))  # a member arriving where i is: no swap with it
                    if j is not None and v != c and paths[j, k - 1] == v:
                        continue
                    break
                else:
                    return None
                taken[(v, k)] = i
                paths[i, k] = v
                c = v
        return paths


class Enlarge(mapfbench.CongestionModule):
    """releases committed agents near a failed group (Python twin of enlarge)"""

    def __init__(self, params, ctx):
        self.max_rounds = params.get("max_rounds", 3, "rounds before the fallback", at_least=0)
        self.radius = params.get("radius", 2, "release radius of the first round", at_least=0)
        self.growth = params.get("growth", 2.0, "radius factor per round", at_least=1.0)

    def enlarge(self, ctx, round, group, committed, paths):
        if round >= self.max_rounds:
            return None
        r = int(math.floor(self.radius * self.growth ** round + 0.5))  # lround, as C++
        depth = {int(ctx.current[a]): 0 for a in group}
        frontier = list(depth)
        for c in frontier:  # breadth first: the list grows while it is walked
            if depth[c] < r:
                for v in ctx.neighbors(c):
                    if v not in depth:
                        depth[v] = depth[c] + 1
                        frontier.append(v)
        released = [a for a in np.flatnonzero(committed)
                    if int(paths[a, 0]) in depth or int(paths[a, 1]) in depth]
        return sorted(set(group.tolist()) | set(int(a) for a in released))


class Registered(unittest.TestCase):
    """Registers the test components for one test and removes them after it."""

    def setUp(self):
        self.registrations = [
            mapfbench.register("grouper", "py_conflict_components", ConflictComponents),
            mapfbench.register("resolver", "py_greedy", GreedyResolver),
        ]

    def tearDown(self):
        for r in self.registrations:
            r.remove()
        self.assertEqual(mapfbench.registered(), [])


class PythonGrouper(Registered):
    def test_same_solution_and_soc_as_its_cpp_twin(self):
        for map_path, scen, agents, seed in ((WAREHOUSE_MAP, WAREHOUSE_SCEN, 150, 3),
                                             (RANDOM_MAP, RANDOM_SCEN, 120, 1)):
            for threads in (1, 2):
                cpp = mapfbench.solve(map_path, scen, agents, "fhhf",
                                      {"horizon": 5, "grouper": "conflict_components"},
                                      seed=seed, threads=threads)
                py = mapfbench.solve(map_path, scen, agents, "fhhf",
                                     {"horizon": 5, "grouper": "py_conflict_components"},
                                     seed=seed, threads=threads)
                self.assertTrue(cpp.record["success"], cpp.record["error"])
                self.assertEqual(py.record["soc"], cpp.record["soc"])
                np.testing.assert_array_equal(py.solution, cpp.solution)
                # The statistics of grouping are the same too (the C++ twin grouped alike).
                for key in ("groups_mean", "largest_group_max", "congestion_events"):
                    self.assertEqual(py.record["stats"][key], cpp.record["stats"][key], key)
                # The record names the Python component like any other.
                self.assertEqual(py.record["components"]["grouper"], "py_conflict_components")
                self.assertEqual(py.record["params"]["grouper"], "py_conflict_components")

    def test_a_list_of_groups_in_any_order_is_accepted(self):
        class Reversed(ConflictComponents):
            def group(self, ctx, agents, conflicts):
                labels = super().group(ctx, agents, conflicts)
                groups = {}
                for a, label in zip(agents.tolist(), labels):
                    groups.setdefault(label, []).append(a)
                return [sorted(g, reverse=True) for g in reversed(list(groups.values()))]

        with mapfbench.register("grouper", "py_reversed", Reversed):
            a = mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 100, "fhhf",
                                {"horizon": 5, "grouper": "py_reversed"}, seed=2)
        b = mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 100, "fhhf",
                            {"horizon": 5, "grouper": "conflict_components"}, seed=2)
        np.testing.assert_array_equal(a.solution, b.solution)


class PythonResolver(Registered):
    def test_valid_and_the_same_at_one_and_two_threads(self):
        runs = [mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 100, "fhhf",
                                {"horizon": 5, "resolver": "py_greedy"}, seed=3, threads=t)
                for t in (1, 2, 2)]
        for r in runs:
            self.assertTrue(r.record["success"], r.record["error"])
            mapfbench.validate(r.instance, r.solution)
            self.assertEqual(r.record["components"]["resolver"], "py_greedy")
            self.assertIs(r.record["params"]["resolver.wait_first"], False)
        for r in runs[1:]:
            np.testing.assert_array_equal(r.solution, runs[0].solution)
            self.assertEqual(stable(r.record)["soc"], stable(runs[0].record)["soc"])

    def test_its_parameters_are_read_recorded_and_checked(self):
        r = mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 60, "fhhf",
                            {"horizon": 5, "resolver": {"name": "py_greedy", "wait_first": True}})
        self.assertTrue(r.record["success"], r.record["error"])
        self.assertIs(r.record["params"]["resolver.wait_first"], True)
        with self.assertRaisesRegex(mapfbench.Error, r"planner 'fhhf': unknown parameter "
                                                     r"'resolver.speed'; accepted: .*"
                                                     r"resolver.wait_first"):
            mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "fhhf",
                            {"resolver": "py_greedy", "resolver.speed": 2})
        with self.assertRaisesRegex(mapfbench.Error, r"parameter 'resolver.wait_first' expects "
                                                     r"a bool, got 'often'"):
            mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "fhhf",
                            {"resolver": "py_greedy", "resolver.wait_first": "often"})
        listed = next(c for c in mapfbench.components("resolver") if c["name"] == "py_greedy")
        self.assertEqual(listed["doc"], "prioritized greedy steps toward the goal, around "
                                        "committed agents and earlier members")
        self.assertEqual([(p["key"], p["type"], p["default"]) for p in listed["params"]],
                         [("wait_first", "bool", "false")])

    def test_a_path_that_breaks_the_rules_is_an_error_naming_the_component(self):
        class Teleport(mapfbench.Resolver):
            def resolve(self, ctx, group, committed):
                paths = np.tile(ctx.current[group][:, None], (1, ctx.horizon + 1))
                paths[0, 1:] = ctx.goals[group[0]]
                return paths

        with mapfbench.register("resolver", "py_teleport", Teleport):
            r = mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 100, "fhhf",
                                {"horizon": 5, "resolver": "py_teleport"})
        self.assertEqual(r.record["status"], "error")
        self.assertRegex(r.record["error"], r"^planner threw: resolver 'py_teleport': agent \d+ "
                                            r"(jumps from \(\d+,\d+\) to \(\d+,\d+\) at offset 1|"
                                            r"is on a blocked)")


class PythonCongestion(Registered):
    def test_same_solution_as_its_cpp_twin(self):
        with mapfbench.register("congestion", "py_enlarge", Enlarge):
            for params in ({}, {"max_rounds": 5, "radius": 1, "growth": 1.5}):
                cpp = mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 150, "fhhf",
                                      {"horizon": 5, "congestion": dict(params, name="enlarge")},
                                      seed=4, threads=2)
                py = mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 150, "fhhf",
                                     {"horizon": 5, "congestion": dict(params, name="py_enlarge")},
                                     seed=4, threads=2)
                self.assertTrue(cpp.record["success"], cpp.record["error"])
                # The congestion module was used, so the comparison says something.
                self.assertGreater(cpp.record["stats"]["congestion_rounds"], 0)
                for key in ("congestion_events", "congestion_rounds", "fallbacks"):
                    self.assertEqual(py.record["stats"][key], cpp.record["stats"][key], key)
                np.testing.assert_array_equal(py.solution, cpp.solution)
                self.assertEqual(py.record["components"]["congestion"], "py_enlarge")

    def test_an_enlarged_group_that_drops_a_member_is_an_error(self):
        class Dropper(mapfbench.CongestionModule):
            def enlarge(self, ctx, round, group, committed, paths):
                return group[1:] if round == 0 else None

        with mapfbench.register("congestion", "py_dropper", Dropper):
            r = mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 150, "fhhf",
                                {"horizon": 5, "congestion": "py_dropper"}, seed=4)
        self.assertRegex(r.record["error"] or "", r"^planner threw: congestion 'py_dropper': "
                                                  r"enlarge\(\) dropped agent \d+ from the group$")


class CallsAndErrors(Registered):
    def test_an_exception_becomes_the_run_error_with_type_and_message(self):
        class Broken(mapfbench.Grouper):
            def group(self, ctx, agents, conflicts):
                raise ValueError("no groups at t=%d" % ctx.t)

        with mapfbench.register("grouper", "py_broken", Broken):
            r = mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 150, "fhhf",
                                {"horizon": 5, "grouper": "py_broken"})
        self.assertFalse(r.record["success"])
        self.assertEqual(r.record["status"], "error")
        self.assertTrue(r.record["error"].startswith(
            "planner threw: grouper 'py_broken': ValueError: no groups at t="), r.record["error"])
        self.assertIn("in group", r.record["error"].replace("): group", "in group"))

    def test_a_constructor_error_is_bad_input_with_its_own_message(self):
        class Picky(mapfbench.Grouper):
            def __init__(self, params, ctx):
                if params.get("size", 0, "must be positive") <= 0:
                    raise mapfbench.Error("%s: grouper.size must be positive" % params.owner)

            def group(self, ctx, agents, conflicts):
                return [agents]

        with mapfbench.register("grouper", "py_picky", Picky):
            with self.assertRaises(mapfbench.Error) as e:
                mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "fhhf", {"grouper": "py_picky"})
            self.assertEqual(str(e.exception), "planner 'fhhf': grouper.size must be positive")
            ok = mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "fhhf",
                                 {"grouper": "py_picky", "grouper.size": 3})
            self.assertTrue(ok.record["success"])

    def test_a_declared_range_is_checked_and_listed_as_for_cpp_components(self):
        class Banded(ConflictComponents):
            def __init__(self, params, ctx):
                self.band = params.get("band", 4, "rows per band", at_least=1)
                self.share = params.get("share", 0.5, "a fraction", greater_than=0.0,
                                        at_most=1.0)

        with mapfbench.register("grouper", "py_banded", Banded):
            listed = next(c for c in mapfbench.components("grouper") if c["name"] == "py_banded")
            self.assertEqual([(p["key"], p["range"]) for p in listed["params"]],
                             [("band", ">= 1"), ("share", "in (0, 1]")])
            with self.assertRaises(mapfbench.Error) as e:
                mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "fhhf",
                                {"grouper": "py_banded", "grouper.band": 0})
            self.assertEqual(str(e.exception), "params['grouper.band']: planner 'fhhf': parameter "
                                               "'grouper.band' expects an int >= 1, got 0")
            with self.assertRaisesRegex(mapfbench.Error, r"'grouper.share' expects a float in "
                                                         r"\(0, 1\], got 1.5"):
                mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "fhhf",
                                {"grouper": "py_banded", "grouper.share": 1.5})
            r = mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "fhhf",
                                {"grouper": "py_banded", "grouper.band": 2})
            self.assertEqual(r.record["params"]["grouper.band"], 2)

    def test_a_partition_that_loses_an_agent_is_an_error(self):
        class Lossy(mapfbench.Grouper):
            def group(self, ctx, agents, conflicts):
                return [agents[1:]]

        with mapfbench.register("grouper", "py_lossy", Lossy):
            r = mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 150, "fhhf",
                                {"horizon": 5, "grouper": "py_lossy"})
        self.assertRegex(r.record["error"], r"^planner threw: grouper 'py_lossy': group\(\) left "
                                            r"agent \d+ out of every group$")

    def test_a_context_kept_after_its_call_is_dead_not_dangling(self):
        kept = []

        class Keeper(ConflictComponents):
            def group(self, ctx, agents, conflicts):
                kept.append(ctx)
                self.horizon = ctx.horizon
                self.cells = ctx.map.num_cells
                return super().group(ctx, agents, conflicts)

        with mapfbench.register("grouper", "py_keeper", Keeper):
            r = mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 150, "fhhf",
                                {"horizon": 5, "grouper": "py_keeper"})
        self.assertTrue(r.record["success"], r.record["error"])
        self.assertTrue(kept)
        with self.assertRaisesRegex(mapfbench.Error, "this stage context was valid only during "
                                                     "the call that received it"):
            kept[0].current

    def test_a_python_online_planner_is_run_and_validated_like_any(self):
        class FreeCells(mapfbench.OnlinePlanner):
            """steps each agent into a free cell closer to its goal"""
            max_steps = 100

            def reset(self, instance):
                self.map = instance.map
                self.cur = instance.start_cells.tolist()
                self.goals = instance.goal_cells.tolist()

            def d(self, a, c):
                (gx, gy), (x, y) = self.map.xy(self.goals[a]), self.map.xy(c)
                return abs(gx - x) + abs(gy - y)

            def step(self):
                occupied, nxt = set(self.cur), list(self.cur)
                for a in sorted(range(len(nxt)), key=lambda a: (-self.d(a, self.cur[a]), a)):
                    c = self.cur[a]
                    best = min(self.map.neighbors(c), key=lambda v: (self.d(a, v), v))
                    if self.d(a, best) < self.d(a, c) and best not in occupied:
                        occupied.add(best)
                        nxt[a] = best
                self.cur = nxt
                return self.map.coords(nxt)  # (x, y) works as well as cell ids

            def stats(self):
                return {"style": "free cells"}

        class Jumper(FreeCells):
            def step(self):
                return np.array(self.goals)  # everyone at the goal at once: not a unit move

        with mapfbench.register("planner", "py_free", FreeCells), \
                mapfbench.register("planner", "py_jumper", Jumper):
            good = mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 3, "py_free", seed=1)
            self.assertTrue(good.record["success"], good.record["error"])
            self.assertEqual(mapfbench.validate(good.instance, good.solution)["soc"],
                             good.record["soc"])
            self.assertEqual(good.record["params"], {"max_steps": 100})
            self.assertEqual(good.record["stats"]["style"], "free cells")
            self.assertIsNotNone(good.record["tnbe_ms"])
            self.assertIsNotNone(good.record["step_ms_p50"])
            limited = mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 3, "py_free", {"max_steps": 2})
            self.assertFalse(limited.record["success"])
            self.assertEqual(limited.record["error"],
                             "step limit 2 reached before all agents arrived")
            bad = mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 3, "py_jumper")
            self.assertEqual(bad.record["status"], "failed")
            self.assertIn("jump", bad.record["error"])
            self.assertIsNone(bad.solution)


class Registration(unittest.TestCase):
    def tearDown(self):
        for role, name in mapfbench.registered():
            mapfbench.unregister(role, name)

    def test_names_are_unique_and_built_ins_are_never_replaced(self):
        mapfbench.register("grouper", "py_cc", ConflictComponents)
        with self.assertRaisesRegex(mapfbench.Error, r"grouper 'py_cc' is already registered "
                                                     r"\(from Python; unregister it first, or "
                                                     r"pass replace=True\)"):
            mapfbench.register("grouper", "py_cc", ConflictComponents)
        mapfbench.register("grouper", "py_cc", ConflictComponents, doc="again", replace=True)
        self.assertEqual(next(c for c in mapfbench.components("grouper")
                              if c["name"] == "py_cc")["doc"], "again")
        with self.assertRaisesRegex(mapfbench.Error, r"grouper 'reachability' is already "
                                                     r"registered \(a built-in component"):
            mapfbench.register("grouper", "reachability", ConflictComponents, replace=True)
        with self.assertRaisesRegex(mapfbench.Error, "is a built-in component; only components "
                                                     "registered from Python can be unregistered"):
            mapfbench.unregister("grouper", "reachability")
        self.assertTrue(mapfbench.unregister("grouper", "py_cc"))
        self.assertFalse(mapfbench.unregister("grouper", "py_cc"))
        with self.assertRaisesRegex(mapfbench.Error, r"unknown grouper 'py_cc'; available: "):
            mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 4, "fhhf", {"grouper": "py_cc"})

    def test_decorator_context_manager_and_checks(self):
        @mapfbench.register("grouper", "py_single")
        class Single(mapfbench.Grouper):
            def group(self, ctx, agents, conflicts):
                return [agents]

        self.assertIn(("grouper", "py_single"), mapfbench.registered())
        self.assertTrue(mapfbench.unregister("grouper", "py_single"))
        with mapfbench.register("grouper", "py_single", Single) as reg:
            self.assertEqual((reg.role, reg.name), ("grouper", "py_single"))
            r = mapfbench.solve(EMPTY_MAP, EMPTY_SCEN, 6, "fhhf", {"grouper": "py_single"})
            self.assertTrue(r.record["success"], r.record["error"])
        self.assertNotIn(("grouper", "py_single"), mapfbench.registered())
        with self.assertRaisesRegex(mapfbench.Error, "unknown role 'detector' for a Python "
                                                     "component; available: congestion, "
                                                     "grouper, planner, resolver"):
            mapfbench.register("detector", "x", Single)
        with self.assertRaisesRegex(mapfbench.Error, "has no resolve\\(\\) method"):
            mapfbench.register("resolver", "x", Single)

    def test_registrations_stay_in_this_process(self):
        mapfbench.register("grouper", "py_cc", ConflictComponents)
        catalog = json.loads(cli("list", "--json").stdout)
        groupers = next(r for r in catalog if r["role"] == "grouper")["components"]
        self.assertNotIn("py_cc", [c["name"] for c in groupers])
        r = cli("solve", "--map", EMPTY_MAP, "--scen", EMPTY_SCEN, "-N", 4, "-p", "fhhf",
                "--set", "grouper=py_cc")
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown grouper 'py_cc'", r.stderr)
        child = subprocess.run([sys.executable, "-c",
                                "import mapfbench; print(mapfbench.registered())"],
                               capture_output=True, text=True, timeout=120)
        self.assertEqual(child.stdout.strip(), "[]", child.stderr)

    def test_two_planners_side_by_side(self):
        # Two FHHF runs at once in two threads, one with the Python grouper and one with its
        # C++ twin, each twice: every run gives what it gives alone.
        mapfbench.register("grouper", "py_cc", ConflictComponents)
        alone = {g: mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 120, "fhhf",
                                    {"horizon": 5, "grouper": g}, seed=5, threads=2)
                 for g in ("py_cc", "conflict_components")}
        results, errors = {}, []

        def run(key, grouper):
            try:
                results[key] = mapfbench.solve(WAREHOUSE_MAP, WAREHOUSE_SCEN, 120, "fhhf",
                                               {"horizon": 5, "grouper": grouper}, seed=5,
                                               threads=2)
            except Exception as e:  # noqa: BLE001 - reported below
                errors.append(e)

        threads = [threading.Thread(target=run, args=((g, i), g))
                   for g in ("py_cc", "conflict_components") for i in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(errors, [])
        for (g, _), r in results.items():
            np.testing.assert_array_equal(r.solution, alone[g].solution)
        # Registering while a run is under way is refused rather than racing it.
        started, release = threading.Event(), threading.Event()

        class Blocking(ConflictComponents):
            def group(self, ctx, agents, conflicts):
                started.set()
                release.wait(120)  # waits without the GIL
                return super().group(ctx, agents, conflicts)

        mapfbench.register("grouper", "py_blocking", Blocking)
        worker = threading.Thread(target=run, args=("blocking", "py_blocking"))
        worker.start()
        try:
            self.assertTrue(started.wait(120))
            with self.assertRaisesRegex(mapfbench.Error, "^cannot register a component while a "
                                                         "solve or a sweep is running in another "
                                                         "thread$"):
                mapfbench.register("grouper", "py_other", Blocking)
        finally:
            release.set()
            worker.join()
        self.assertEqual(errors, [])
        self.assertTrue(results["blocking"].record["success"])

if __name__ == "__main__":
    unittest.main()
