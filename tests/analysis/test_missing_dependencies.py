"""The analysis where a dependency is missing: without matplotlib, importing the figures module
raises ImportError (it never exits the importer), the command prints one error line and exits
2, and the figure tests skip instead of erroring; without pandas, the same for the whole
analysis; without the compiled extension, the analysis works and the bindings say what is
missing. Each case runs a child interpreter in which the module cannot be imported."""

import os
import re
import subprocess
import sys
import unittest

from tests.analysis import ANALYSIS, PYTHON, REPO, SAMPLE


def block(*modules):
    """Code that makes every later `import MODULE` fail, as on an interpreter without it."""
    return "import sys\n" + "".join("sys.modules[%r] = None\n" % m for m in modules)


def run_child(blocked, code, *args):
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=PYTHON)
    return subprocess.run([sys.executable, "-c", block(*blocked) + code, *args], cwd=REPO,
                          env=env, capture_output=True, text=True, timeout=300)


class WithoutMatplotlib(unittest.TestCase):
    def test_import_raises_import_error_naming_matplotlib(self):
        # A SystemExit at import would end the child with its code instead of reaching print().
        r = run_child(["matplotlib"],
                      "try:\n"
                      "    import mapfbench.analysis.figures\n"
                      "except ImportError as e:\n"
                      "    print('ImportError', e.name, e)\n"
                      "    sys.exit(0)\n"
                      "sys.exit(3)\n")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertTrue(r.stdout.startswith("ImportError matplotlib matplotlib is not importable by "),
                        r.stdout)
        self.assertIn("python3-matplotlib", r.stdout)

    def test_command_prints_one_error_line_and_exits_2(self):
        for script in ([os.path.join(ANALYSIS, "figures.py")],
                       ["-m", "mapfbench.analysis", "figures"]):
            code = ("import runpy\n"
                    "sys.argv = [sys.argv[1]] + sys.argv[2:]\n"
                    + ("runpy.run_module('mapfbench.analysis', run_name='__main__')\n"
                       if script[0] == "-m" else
                       "runpy.run_path(sys.argv[0], run_name='__main__')\n"))
            args = (["mapfbench.analysis", "figures", SAMPLE] if script[0] == "-m"
                    else [script[0], SAMPLE])
            r = run_child(["matplotlib"], code, *args)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertEqual(r.stdout, "")
            lines = r.stderr.splitlines()
            self.assertEqual(len(lines), 1, r.stderr)
            self.assertTrue(lines[0].startswith("error: matplotlib is not importable by "),
                            lines[0])

    def test_tables_and_compare_need_no_matplotlib(self):
        r = run_child(["matplotlib"],
                      "import runpy\nsys.argv = sys.argv[1:]\n"
                      "runpy.run_path(sys.argv[0], run_name='__main__')\n",
                      os.path.join(ANALYSIS, "tables.py"), SAMPLE, "--format", "markdown")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("### random-32-32-10: FHHF vs LaCAM*", r.stdout)

    def test_figure_tests_skip_not_error(self):
        r = run_child(["matplotlib"],
                      "import unittest\n"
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


class WithoutPandas(unittest.TestCase):
    def test_the_package_imports_and_a_name_says_what_is_missing(self):
        r = run_child(["pandas"],
                      "import mapfbench.analysis\n"
                      "try:\n"
                      "    mapfbench.analysis.load_results\n"
                      "except ImportError as e:\n"
                      "    print('ImportError', e)\n")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("ImportError the analysis needs pandas and scipy", r.stdout)
        self.assertIn("python3-pandas", r.stdout)

    def test_command_prints_one_error_line_and_exits_2(self):
        r = run_child(["pandas"],
                      "import runpy\nsys.argv = sys.argv[1:]\n"
                      "runpy.run_path(sys.argv[0], run_name='__main__')\n",
                      os.path.join(ANALYSIS, "compare.py"), SAMPLE, SAMPLE)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        lines = r.stderr.splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertTrue(lines[0].startswith("error: the analysis needs pandas and scipy"),
                        lines[0])


class WithoutTheExtension(unittest.TestCase):
    def test_analysis_works_and_the_bindings_say_what_is_missing(self):
        r = run_child(["mapfbench._core"],
                      "import mapfbench\n"
                      "from mapfbench.analysis import load_results, summarize\n"
                      "df = load_results(sys.argv[1])\n"
                      "print(len(df), int(summarize(df, 'tnbe_ms').loc[0, 'n']))\n"
                      "print(issubclass(mapfbench.Grouper, object))\n"
                      "try:\n"
                      "    mapfbench.solve\n"
                      "except ImportError as e:\n"
                      "    print('ImportError', e)\n", SAMPLE)
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.splitlines()
        self.assertEqual(lines[0], "90 18")  # 2 maps x 3 N x 3 seeds (scenarios) = 18 instances
        self.assertEqual(lines[1], "True")
        self.assertTrue(lines[2].startswith("ImportError mapfbench.solve needs the compiled "
                                            "extension mapfbench._core"), lines[2])


if __name__ == "__main__":
    unittest.main()
