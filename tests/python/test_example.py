"""python/examples/notebook.py runs as written and produces what it says."""

import os
import subprocess
import sys
import tempfile
import unittest

from tests.python import REPO


class NotebookExample(unittest.TestCase):
    def test_runs_end_to_end(self):
        with tempfile.TemporaryDirectory() as out:
            r = subprocess.run([sys.executable, os.path.join(REPO, "python", "examples",
                                                             "notebook.py"), out],
                               cwd=REPO, capture_output=True, text=True, timeout=900,
                               env=dict(os.environ, MPLBACKEND="Agg"))
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertRegex(r.stdout, r"python grouper: SOC (\d+), its C\+\+ twin: SOC \1, "
                                       r"same solution: True")
            self.assertIn("sweep: 36 runs, 0 failed", r.stdout)
            with open(os.path.join(out, "tnbe.png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            self.assertTrue(os.path.isfile(os.path.join(out, "results", "results.jsonl")))


if __name__ == "__main__":
    unittest.main()
