"""planners/fhhf/scripts/quality_table.py: the paired line of every fhhf_plus variant that a
lacam_star run was matched to (fhhf_plus itself and a labelled variant such as fhhf_plus-guide)."""

import contextlib
import importlib.util
import io
import json
import os
import tempfile
import unittest

SCRIPT = os.path.join("planners", "fhhf", "scripts", "quality_table.py")
spec = importlib.util.spec_from_file_location("quality_table", SCRIPT)
quality_table = importlib.util.module_from_spec(spec)
spec.loader.exec_module(quality_table)


def run(run_id, label, soc, matched=None, tnbe=1.0):
    return {"run_id": run_id, "label": label, "map_name": "m", "agents": 10, "scen": "s1",
            "horizon": None, "success": True, "soc": soc, "soc_lb": 100, "tnbe_ms": tnbe,
            "total_ms": 5.0, "step_ms_p99": None, "matched_run_id": matched}


class QualityTableTest(unittest.TestCase):
    def test_pairs_each_fhhf_plus_variant_with_its_matched_lacam_star(self):
        rows = [run("a", "fhhf_plus", 130, tnbe=2.0), run("b", "lacam_star", 120, "a"),
                run("c", "fhhf_plus-guide", 121), run("d", "lacam_star", 124, "c"),
                run("e", "lacam", 150, tnbe=4.0)]
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "results.jsonl"), "w") as f:
                f.write("\n".join(json.dumps(r) for r in rows) + "\n")
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                quality_table.main([d])
        text = out.getvalue()
        self.assertIn("fhhf_plus − lacam_star (matched), SOC/LB, per instance: median 0.100 over "
                      "1 pairs (0.100); fhhf_plus TNBE / lacam TNBE: median 0.50 over 1.", text)
        self.assertIn("fhhf_plus-guide − lacam_star (matched), SOC/LB, per instance: median "
                      "-0.030 over 1 pairs (-0.030); fhhf_plus-guide TNBE / lacam TNBE: median "
                      "0.25 over 1.", text)
        self.assertIn("| fhhf_plus-guide | - | 1/1 | 1.210 |", text)


if __name__ == "__main__":
    unittest.main()
