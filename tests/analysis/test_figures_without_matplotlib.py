"""analysis/figures.py where matplotlib is missing: importing it raises ImportError (it never
exits the importer), the command prints one error line and exits 2, and the figure tests skip
instead of erroring. Each case runs a child interpreter in which `import matplotlib` fails."""

import os
import re
import subprocess
import sys
import unittest

from tests.analysis import ANALYSIS, REPO, SAMPLE

# Makes every later `import matplotlib` fail, as on an interpreter without it.
BLOCK = "import sys; sys.modules['matplotlib'] = None\n"


def run_child(code, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, "-c", BLOCK + code, *args], cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=120)


class WithoutMatplotlib(unittest.TestCase):
    def test_import_raises_import_error_naming_matplotlib(self):
        # A SystemExit at import would end the child with its code instead of reaching print().
        r = run_child("sys.path.insert(0, sys.argv[1])\n"
                      "try:\n"
                      "    import figures\n"
                      "except ImportError as e:\n"
                      "    print('ImportError', e.name, e)\n"
                      "    sys.exit(0)\n"
                      "sys.exit(3)\n", ANALYSIS)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertTrue(r.stdout.startswith("ImportError matplotlib matplotlib is not importable by "),
                        r.stdout)
        self.assertIn("python3-matplotlib", r.stdout)

    def test_command_prints_one_error_line_and_exits_2(self):
        r = run_child("import runpy\n"
                      "sys.argv = [sys.argv[1], sys.argv[2]]\n"
                      "runpy.run_path(sys.argv[0], run_name='__main__')\n",
                      os.path.join(ANALYSIS, "figures.py"), SAMPLE)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertEqual(r.stdout, "")
        lines = r.stderr.splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertTrue(lines[0].startswith("error: matplotlib is not importable by "), lines[0])

    def test_figure_tests_skip_not_error(self):
        r = run_child("import unittest\n"
                      "unittest.main(module=None, argv=['unittest', '-v', sys.argv[1]])\n",
                      "tests.analysis.test_figures")
        self.assertEqual(r.returncode, 0, r.stderr)
        ran = re.search(r"^Ran (\d+) tests?", r.stderr, re.M)
        skipped = re.search(r"^OK \(skipped=(\d+)\)$", r.stderr, re.M)
        self.assertTrue(ran and skipped, r.stderr)
        self.assertGreater(int(ran.group(1)), 0)
        self.assertEqual(ran.group(1), skipped.group(1), r.stderr)  # every one skipped
        self.assertRegex(r.stderr, r"skipped ['\"]figures\.py cannot run here: matplotlib is not "
                                   r"importable by ")

if __name__ == "__main__":
    unittest.main()
