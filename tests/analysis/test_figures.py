"""mapfbench.analysis.figures: every expected figure is written as a real PNG and PDF, for the
paper's comparison and for any other sweep, and every legend states its n. Skipped where
matplotlib is missing (the module then raises ImportError; test_missing_dependencies.py
checks that path)."""

import contextlib
import io
import os
import shutil
import tempfile
import unittest
from unittest import mock

from tests.analysis import SAMPLE, SAMPLE_TORN, sample_lines

from mapfbench.analysis.results import load_results

try:
    from mapfbench.analysis import figures
except ImportError as e:
    if e.name != "matplotlib":  # any other import problem is a real error
        raise
    figures = None
    MISSING = str(e)

needs_matplotlib = unittest.skipIf(figures is None, "figures.py cannot run here: %s"
                                   % (MISSING if figures is None else ""))

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
MAPS = ("random-32-32-10", "warehouse-10-20-10-2-1")
KINDS = ("tnbe_ratio", "tnbe", "soc_ratio", "step_time")


def run_main(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = figures.main(argv)
    return code, out.getvalue(), err.getvalue()


def legend_texts(df, out, **kwargs):
    """stem -> legend entry texts of every figure make_figures draws."""
    seen = {}
    real_save = figures.save

    def save(fig, out_dir, stem, written):
        texts = []
        for ax in fig.axes:
            leg = ax.get_legend()
            if leg is not None:
                texts += [t.get_text() for t in leg.get_texts()]
        seen[stem] = texts
        real_save(fig, out_dir, stem, written)

    with mock.patch.object(figures, "save", save), contextlib.redirect_stderr(io.StringIO()):
        figures.make_figures(df, out, **kwargs)
    return seen


@needs_matplotlib
class SampleFigures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.mkdtemp(prefix="mapfbench-figs-")
        # The torn copy: the figures must come out of a sweep that was killed mid-write.
        cls.code, cls.stdout, cls.stderr = run_main([SAMPLE_TORN, "--out", cls.out])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, ignore_errors=True)

    def test_exit_zero_and_every_path_printed(self):
        self.assertEqual(self.code, 0, self.stderr)
        printed = [line for line in self.stdout.splitlines() if line.startswith(self.out)]
        self.assertEqual(sorted(printed), sorted(
            os.path.join(self.out, f) for f in os.listdir(self.out)))

    def test_paper_figures_exist_per_map_as_png_and_pdf(self):
        for map_name in MAPS:
            for kind in KINDS:
                png = os.path.join(self.out, "%s_%s.png" % (kind, map_name))
                pdf = os.path.join(self.out, "%s_%s.pdf" % (kind, map_name))
                with open(png, "rb") as f:
                    self.assertEqual(f.read(8), PNG_MAGIC, png)
                with open(pdf, "rb") as f:
                    self.assertEqual(f.read(5), b"%PDF-", pdf)
                self.assertGreater(os.path.getsize(png), 10000, png)
                self.assertGreater(os.path.getsize(pdf), 5000, pdf)

    def test_png_is_at_150_dpi(self):
        import matplotlib.image
        img = matplotlib.image.imread(os.path.join(self.out, "tnbe_ratio_%s.png" % MAPS[0]))
        height, width = img.shape[:2]
        # 4.6 x 3.1 in at 150 dpi, give or take the tight bounding box
        self.assertTrue(500 < width < 900 and 350 < height < 600, (width, height))

    def test_success_panel_only_where_a_run_failed(self):
        self.assertTrue(os.path.exists(os.path.join(self.out, "success_rate_%s.png" % MAPS[0])))
        self.assertFalse(os.path.exists(os.path.join(self.out, "success_rate_%s.png" % MAPS[1])))

    def test_exclusions_and_the_compared_planners_reported(self):
        self.assertIn("excluded 1 of 90 runs", self.stdout)
        self.assertIn("random-32-32-10 fhhf H=5: 1 failed", self.stdout)
        self.assertIn("torn", self.stderr)
        self.assertIn("figures: fhhf against lacam_star", self.stderr)


@needs_matplotlib
class Legends(unittest.TestCase):
    def test_every_legend_entry_states_its_n_one_per_instance(self):
        with tempfile.TemporaryDirectory() as d:
            seen = legend_texts(load_results(SAMPLE), d)
        stem = "tnbe_%s" % MAPS[0]
        self.assertIn(stem, seen)
        self.assertIn("success_rate_%s" % MAPS[0], seen)
        for name, texts in seen.items():
            self.assertTrue(texts, name)
            for t in texts:
                # instances per point; the success rates count runs
                pattern = (r"\(\d+(–\d+)? runs per N\)$" if name.startswith("success_rate")
                           else r"\(n=\d+(–\d+)?\)$")
                self.assertRegex(t, pattern, "%s: %s" % (name, t))
        # LaCAM*'s two matched copies of each of the 3 instances per N are 3 observations.
        self.assertIn("LaCAM* (n=3)", seen[stem])
        self.assertIn("H=5 (n=2–3)", seen[stem])  # one of its runs failed


@needs_matplotlib
class AnySweep(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="mapfbench-figs-")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def write(self, lines):
        path = os.path.join(self.dir, "results.jsonl")
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + ("\n" if lines else ""))
        return path

    def test_empty_results(self):
        self.write([])
        code, _, err = run_main([self.dir, "--out", os.path.join(self.dir, "f")])
        self.assertEqual(code, 2)
        self.assertIn("no results", err)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "f")))

    def test_a_named_baseline_that_is_absent_names_what_is_present(self):
        self.write([line for line in sample_lines() if '"planner": "lacam_star"' not in line])
        code, _, err = run_main([self.dir, "--out", os.path.join(self.dir, "f"),
                                 "--baseline", "lacam_star"])
        self.assertEqual(code, 2)
        self.assertIn("no runs of baseline planner 'lacam_star'", err)
        self.assertIn("fhhf, pibt", err)

    def test_without_lacam_star_the_results_choose_the_baseline(self):
        # nightly.yaml has no LaCAM*: compare against what is there.
        self.write([line for line in sample_lines() if '"planner": "lacam_star"' not in line])
        out = os.path.join(self.dir, "f")
        code, stdout, err = run_main([self.dir, "--out", out])
        self.assertEqual(code, 0, err)
        self.assertIn("figures: fhhf against pibt", err)
        self.assertIn(os.path.join(out, "tnbe_ratio_%s.png" % MAPS[1]), stdout)

    def test_without_an_online_planner_the_absolute_figures(self):
        self.write([line for line in sample_lines() if '"planner": "fhhf"' not in line])
        out = os.path.join(self.dir, "f")
        code, stdout, err = run_main([self.dir, "--out", out])
        self.assertEqual(code, 0, err)
        self.assertIn("absolute figures", err)
        for map_name in MAPS:
            for kind in ("tnbe", "soc_ratio"):
                self.assertTrue(os.path.isfile(os.path.join(out, "%s_%s.png" % (kind, map_name))))
            self.assertFalse(os.path.exists(os.path.join(out, "tnbe_ratio_%s.png" % map_name)))
            self.assertFalse(os.path.exists(os.path.join(out, "step_time_%s.png" % map_name)))

    def test_only_an_online_planner_draws_its_step_times_too(self):
        self.write([line for line in sample_lines() if '"planner": "fhhf"' in line])
        out = os.path.join(self.dir, "f")
        code, _, err = run_main([self.dir, "--out", out])
        self.assertEqual(code, 0, err)
        for kind in ("tnbe", "soc_ratio", "step_time"):
            self.assertTrue(os.path.isfile(os.path.join(out, "%s_%s.png" % (kind, MAPS[0]))))

    def test_other_baseline_by_name(self):
        # pibt as the baseline: no matched_run_id, so pairing falls back to the same instance.
        self.write(sample_lines())
        with contextlib.redirect_stderr(io.StringIO()):
            written = figures.make_figures(load_results(self.dir), os.path.join(self.dir, "f"),
                                           "fhhf", "pibt")
        self.assertIn(os.path.join(self.dir, "f", "tnbe_ratio_%s.png" % MAPS[1]), written)

    def test_default_output_folder_is_inside_the_results_dir(self):
        self.write([line for line in sample_lines()
                    if '"map_name": "warehouse-10-20-10-2-1"' in line])
        code, out, err = run_main([self.dir])
        self.assertEqual(code, 0, err)
        self.assertTrue(os.path.isfile(os.path.join(
            self.dir, "figures", "soc_ratio_warehouse-10-20-10-2-1.png")), out)

    def test_the_wrapper_script_and_the_package_command_agree(self):
        import subprocess
        import sys
        from tests.analysis import ANALYSIS, PYTHON, REPO
        self.write([line for line in sample_lines()
                    if '"map_name": "warehouse-10-20-10-2-1"' in line])
        env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=PYTHON)
        for cmd in ([sys.executable, os.path.join(ANALYSIS, "figures.py")],
                    [sys.executable, "-m", "mapfbench.analysis", "figures"]):
            out = os.path.join(self.dir, cmd[-1].replace("/", "_"))
            r = subprocess.run(cmd + [self.dir, "--out", out], cwd=REPO, env=env,
                               capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(len(os.listdir(out)), 8, r.stdout)  # 4 figures x PNG + PDF


if __name__ == "__main__":
    unittest.main()
