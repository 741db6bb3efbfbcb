"""analysis/figures.py: every expected figure is written as a real PNG and PDF. Skipped where
matplotlib is missing (figures.py then raises ImportError; test_figures_without_matplotlib.py
checks that path)."""

import contextlib
import io
import os
import shutil
import tempfile
import unittest

from tests.analysis import SAMPLE, SAMPLE_TORN, sample_lines

import mapfbench_results as mr

try:
    import figures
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

    def test_exclusions_reported(self):
        self.assertIn("excluded 1 of 90 runs", self.stdout)
        self.assertIn("random-32-32-10 fhhf H=5: 1 failed", self.stdout)
        self.assertIn("torn", self.stderr)


@needs_matplotlib
class BadInput(unittest.TestCase):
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

    def test_missing_baseline_names_what_is_present(self):
        self.write([line for line in sample_lines() if '"planner": "lacam_star"' not in line])
        code, _, err = run_main([self.dir, "--out", os.path.join(self.dir, "f")])
        self.assertEqual(code, 2)
        self.assertIn("no runs of baseline planner 'lacam_star'", err)
        self.assertIn("fhhf, pibt", err)

    def test_other_baseline_by_name(self):
        # pibt as the baseline: no matched_run_id, so pairing falls back to the same instance.
        self.write(sample_lines())
        records = mr.load(self.dir)
        written = figures.make_figures(records, os.path.join(self.dir, "f"), "fhhf", "pibt")
        self.assertIn(os.path.join(self.dir, "f", "tnbe_ratio_%s.png" % MAPS[1]), written)

    def test_default_output_folder_is_inside_the_results_dir(self):
        self.write([line for line in sample_lines()
                    if '"map_name": "warehouse-10-20-10-2-1"' in line])
        code, out, err = run_main([self.dir])
        self.assertEqual(code, 0, err)
        self.assertTrue(os.path.isfile(os.path.join(
            self.dir, "figures", "soc_ratio_warehouse-10-20-10-2-1.png")), out)


if __name__ == "__main__":
    unittest.main()
