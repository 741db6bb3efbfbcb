"""`pip install --no-build-isolation .` into a venv with --system-site-packages, offline
(--no-index), then the installed package outside the checkout: import, solve, and
`python -m mapfbench` / `python -m mapfbench.analysis`. To stay within the test budget the
CMake build is not repeated: MAPFBENCH_PREBUILT points setup.py at the package this build
staged (.ci/run installs from scratch)."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import mapfbench
from tests.python import REPO

STAGED = os.path.dirname(os.path.dirname(os.path.abspath(mapfbench.__file__)))


def run(cmd, **kwargs):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kwargs)


class PipInstall(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="mapfbench-pip-")
        venv = os.path.join(cls.tmp, "venv")
        r = run([sys.executable, "-m", "venv", "--system-site-packages", venv])
        if r.returncode != 0:
            raise unittest.SkipTest("no venv here (python3-venv): %s" % r.stderr.strip())
        cls.python = os.path.join(venv, "bin", "python")
        # What `pip install .` needs of the checkout, copied so the test writes nothing there.
        src = os.path.join(cls.tmp, "src")
        os.makedirs(os.path.join(src, "python"))
        for f in ("setup.py", "pyproject.toml", "README.md"):
            shutil.copy(os.path.join(REPO, f), src)
        shutil.copytree(os.path.join(REPO, "python", "mapfbench"),
                        os.path.join(src, "python", "mapfbench"),
                        ignore=shutil.ignore_patterns("__pycache__"))
        env = dict(os.environ, MAPFBENCH_PREBUILT=STAGED, PIP_NO_INPUT="1")
        env.pop("PYTHONPATH", None)
        cls.install = run([cls.python, "-m", "pip", "install", "--no-build-isolation",
                           "--no-index", src], cwd=src, env=env)
        cls.env = dict(os.environ, MPLBACKEND="Agg")
        cls.env.pop("PYTHONPATH", None)
        cls.env.pop("MAPFBENCH_BINARY", None)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def installed(self, *args):
        return run([self.python] + list(args), cwd=self.tmp, env=self.env)

    def test_installs_offline(self):
        self.assertEqual(self.install.returncode, 0, self.install.stdout + self.install.stderr)

    def test_the_installed_package_solves_outside_the_checkout(self):
        self.assertEqual(self.install.returncode, 0, self.install.stderr)
        m = os.path.join(REPO, "tests", "data", "empty-8-8.map")
        s = os.path.join(REPO, "tests", "data", "empty-8-8-random-1.scen")
        r = self.installed("-c", "import mapfbench, sys\n"
                                 "print(mapfbench.__file__.startswith(sys.prefix))\n"
                                 "rec, sol = mapfbench.solve(%r, %r, 5, 'pibt')\n"
                                 "print(rec['status'], sol.shape[1])\n" % (m, s))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout.split(), ["True", "solved", "5"])

    def test_python_m_mapfbench_is_the_cli(self):
        self.assertEqual(self.install.returncode, 0, self.install.stderr)
        r = self.installed("-m", "mapfbench", "--help")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("mapfbench: a research harness for Multi-Agent Path Finding", r.stdout)
        self.assertIn("Usage: python3 -m mapfbench", r.stdout)
        r = self.installed("-m", "mapfbench", "solve", "--map", "nope.map", "--scen", "x",
                           "-N", "1", "-p", "pibt")
        self.assertEqual((r.returncode, r.stderr.strip()),
                         (2, "error: nope.map: cannot open map file"))
        r = self.installed("-m", "mapfbench", "--version")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(mapfbench.git_revision(), r.stdout)

    def test_python_m_mapfbench_analysis(self):
        self.assertEqual(self.install.returncode, 0, self.install.stderr)
        r = self.installed("-m", "mapfbench.analysis", "--help")
        self.assertEqual(r.returncode, 0, r.stderr)
        for command in ("figures", "tables", "compare"):
            self.assertIn(command, r.stdout)
        sample = os.path.join(REPO, "tests", "data", "analysis", "sample_results.jsonl")
        r = self.installed("-m", "mapfbench.analysis", "compare", sample, sample)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(r.stdout.rstrip().endswith("-> OK"), r.stdout)


if __name__ == "__main__":
    unittest.main()
