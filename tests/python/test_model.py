"""Maps, scenarios and instances in Python, and the independent validator: the CLI's verdicts
on the same solutions, the violation as an exception (or an object)."""

import json
import os
import tempfile
import unittest

import numpy as np

import mapfbench
from tests.python import EMPTY_MAP, EMPTY_SCEN, RANDOM_MAP, RANDOM_SCEN, cli


def write_lacam(path, instance, solution):
    """A LaCAM-format file the CLI's validate reads (header and solution lines)."""
    with open(path, "w", encoding="utf-8") as f:
        f.write("agents=%d\nmap_file=x.map\nsolver=test\nsolved=1\nsolution=\n"
                % instance.num_agents)
        for t, config in enumerate(solution):
            f.write("%d:%s\n" % (t, "".join("(%d,%d)," % (x, y) for x, y in config)))


class Maps(unittest.TestCase):
    def test_map_geometry_and_cells(self):
        m = mapfbench.load_map(RANDOM_MAP)
        self.assertEqual((m.width, m.height, m.name), (32, 32, "random-32-32-10-seed1"))
        self.assertEqual(m.path, RANDOM_MAP)
        passable = m.passable
        self.assertEqual((passable.shape, passable.dtype), ((32, 32), np.bool_))
        self.assertEqual(int(passable.sum()), m.num_passable)
        with open(RANDOM_MAP, encoding="utf-8") as f:
            rows = f.read().splitlines()[4:]
        for y in (0, 7, 31):
            for x in (0, 13, 31):
                self.assertEqual(bool(passable[y, x]), rows[y][x] in ".GS", (x, y))
        self.assertEqual(m.cell(3, 2), 2 * 32 + 3)
        self.assertEqual(m.xy(2 * 32 + 3), (3, 2))
        free = next((x, y) for y in range(32) for x in range(32) if passable[y, x])
        c = m.cell(*free)
        for n in m.neighbors(c):
            self.assertTrue(m.is_passable(n))
            nx, ny = m.xy(n)
            self.assertEqual(abs(nx - free[0]) + abs(ny - free[1]), 1)
        xy = np.array([[0, 0], [5, 7], [31, 31]])
        np.testing.assert_array_equal(m.coords(m.cells(xy)), xy)
        with self.assertRaisesRegex(mapfbench.Error, r"cell \(32,0\) is outside the 32x32 map"):
            m.cell(32, 0)

    def test_bad_files_raise_the_cli_message(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.map")
            with open(bad, "w") as f:
                f.write("type octile\nheight 2\nwidth 2\nmap\n..\n.\n")
            r = cli("solve", "--map", bad, "--scen", EMPTY_SCEN, "-N", 1, "-p", "pibt")
            with self.assertRaises(mapfbench.Error) as e:
                mapfbench.load_map(bad)
            self.assertEqual("error: " + str(e.exception), r.stderr.strip())
            self.assertIn(bad, str(e.exception))


class Instances(unittest.TestCase):
    def test_scenario_and_instance(self):
        s = mapfbench.load_scenario(EMPTY_SCEN)
        self.assertEqual(len(s), 32)
        inst = mapfbench.Instance(EMPTY_MAP, s, 5)
        self.assertEqual(inst.num_agents, 5)
        np.testing.assert_array_equal(inst.starts, s.starts[:5])
        np.testing.assert_array_equal(inst.goals, s.goals[:5])
        m = inst.map
        np.testing.assert_array_equal(inst.start_cells, m.cells(inst.starts))
        self.assertEqual(inst.map_path, EMPTY_MAP)
        self.assertEqual(inst.scen_path, EMPTY_SCEN)


class Validation(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.inst = mapfbench.Instance(RANDOM_MAP, RANDOM_SCEN, 40)
        cls.record, cls.solution = mapfbench.solve(cls.inst, planner="pibt", seed=1)

    def cli_verdict(self, solution):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "s.txt")
            write_lacam(path, self.inst, solution)
            r = cli("validate", "--map", RANDOM_MAP, "--scen", RANDOM_SCEN, "-N", 40,
                    "--solution", path, "--json")
        return r.returncode, json.loads(r.stdout)

    def test_a_valid_solution_gives_the_cli_metrics(self):
        metrics = mapfbench.validate(self.inst, self.solution)
        code, verdict = self.cli_verdict(self.solution)
        self.assertEqual(code, 0)
        for key in ("soc", "soc_lb", "makespan", "makespan_lb"):
            self.assertEqual(metrics[key], verdict[key], key)
        self.assertAlmostEqual(metrics["sub_optimality"], verdict["sub_optimality"])
        self.assertIsNone(mapfbench.find_violation(self.inst, self.solution))
        # cell ids work as well as coordinates
        cells = np.stack([self.inst.map.cells(c) for c in self.solution])
        self.assertEqual(mapfbench.validate(self.inst, cells)["soc"], metrics["soc"])

    def test_violations_are_the_cli_verdicts(self):
        s = self.solution
        t = 3
        n = s.shape[1]

        def adjacent(a, b):
            return int(abs(a - b).sum()) == 1

        # Agent i steps onto the cell agent j holds at t (a unit move): a vertex conflict.
        tv, i, j = next((u, i, j) for u in range(1, len(s)) for i in range(n) for j in range(n)
                        if i != j and adjacent(s[u - 1, i], s[u, j]))
        vertex = s.copy()
        vertex[tv, i] = s[tv, j]
        # Two neighbours exchange their cells: a swap conflict.
        ts, a, b = next((u, a, b) for u in range(1, len(s)) for a in range(n)
                        for b in range(a + 1, n) if adjacent(s[u - 1, a], s[u - 1, b]))
        swap = s.copy()
        swap[ts, a], swap[ts, b] = s[ts - 1, b], s[ts - 1, a]
        jump = s.copy()
        jump[t, 2] = jump[t, 2] + [5, 0] if jump[t, 2, 0] + 5 < 32 else jump[t, 2] - [5, 0]
        start = s.copy()
        start[0, 0] = s[1, 0] if not np.array_equal(s[1, 0], s[0, 0]) else s[0, 1]
        short = s[:2]
        kinds = []
        for bad in (vertex, swap, jump, start, short):
            code, verdict = self.cli_verdict(bad)
            self.assertEqual(code, 1)
            with self.assertRaises(mapfbench.InvalidSolution) as e:
                mapfbench.validate(self.inst, bad)
            err = e.exception
            self.assertIsInstance(err, mapfbench.Error)
            self.assertEqual((err.kind, err.timestep, err.agent, err.other),
                             (verdict["violation"], verdict["timestep"], verdict["agent"],
                              verdict["other"]))
            self.assertEqual(err.violation.message, verdict["message"])
            self.assertEqual(str(err), "invalid solution (%s) at t=%d: %s"
                             % (verdict["violation"], verdict["timestep"], verdict["message"]))
            v = mapfbench.find_violation(self.inst, bad)
            self.assertEqual((v.kind, v.timestep), (err.kind, err.timestep))
            kinds.append(err.kind)
        self.assertEqual(kinds, ["vertex_conflict", "swap_conflict", "jump", "wrong_start",
                                 "goal_not_reached"])

    def test_malformed_arrays_are_errors_not_verdicts(self):
        with self.assertRaisesRegex(mapfbench.Error, r"solution\[0, 0\]: cell \(40,0\) is outside "
                                                     r"the 32x32 map"):
            bad = self.solution.copy()
            bad[0, 0] = [40, 0]
            mapfbench.validate(self.inst, bad)
        with self.assertRaisesRegex(mapfbench.Error, r"expected shape \(T, N, 2\)"):
            mapfbench.validate(self.inst, self.solution[:, :, :1])
        with self.assertRaisesRegex(mapfbench.Error, "expected integer cells"):
            mapfbench.validate(self.inst, self.solution.astype(float))


if __name__ == "__main__":
    unittest.main()
