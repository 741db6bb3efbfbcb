"""planners/fhhf/scripts/delay_breakdown.py: the delay split on a hand-made solution with one
departure from a reached goal, and a clear error on a solution that is not in LaCAM format."""

import importlib.util
import os
import tempfile
import unittest

SCRIPT = os.path.join("planners", "fhhf", "scripts", "delay_breakdown.py")
spec = importlib.util.spec_from_file_location("delay_breakdown", SCRIPT)
delay_breakdown = importlib.util.module_from_spec(spec)
spec.loader.exec_module(delay_breakdown)

MAP = "type octile\nheight 1\nwidth 4\nmap\n....\n"
# Agent 0: (0,0) -> (1,0), distance 1, arrives at t = 1, steps off at t = 3, back at t = 4:
# cost 4, delay 3, all of it lost to the departure. Agent 1: (3,0) -> (2,0), distance 1, waits
# one step first, arrives at t = 2: delay 1 before its first arrival.
SOLUTION = """agents=2
goals=(1,0),(2,0)
solution=
0:(0,0),(3,0)
1:(1,0),(3,0)
2:(1,0),(2,0)
3:(0,0),(2,0)
4:(1,0),(2,0)
"""


class DelayBreakdownTest(unittest.TestCase):
    def write(self, d, name, text):
        path = os.path.join(d, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_splits_the_delay_into_before_arrival_and_departures(self):
        with tempfile.TemporaryDirectory() as d:
            width, height, rows = delay_breakdown.read_map(self.write(d, "m.map", MAP))
            goals, steps = delay_breakdown.read_solution(self.write(d, "s.txt", SOLUTION))
            b = delay_breakdown.breakdown(width, height, rows, goals, steps)
        self.assertEqual(b["delay"], 4)
        self.assertEqual(b["before_first_arrival"], 1)
        self.assertEqual(b["lost_to_departures"], 3)
        self.assertEqual(b["departures"], 1)
        self.assertEqual(b["departing_agents"], 1)

    def test_refuses_a_file_without_goals(self):
        with tempfile.TemporaryDirectory() as d:
            path = self.write(d, "s.txt", "agents=1\n")
            with self.assertRaises(SystemExit) as e:
                delay_breakdown.read_solution(path)
        self.assertIn("no goals= line", str(e.exception))


if __name__ == "__main__":
    unittest.main()
