#!/usr/bin/env python3
"""bench/plot_accuracy.py: its Pareto front, its aggregation over scenes, and
the PNG it draws (size, no text chunks, the same bytes twice).

    python3 tests/bench_scripts/plot_accuracy_test.py SOURCE_DIR
"""
import importlib.util
import math
import os
import struct
import subprocess
import sys
import tempfile
import unittest

SOURCE_DIR = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
SCRIPT = os.path.join(SOURCE_DIR, "bench", "plot_accuracy.py")
RESULTS = os.path.join(SOURCE_DIR, "bench", "results")

spec = importlib.util.spec_from_file_location("plot_accuracy", SCRIPT)
plot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot)


def front_of(coordinates):
    """The indices into `coordinates` ((x, y) pairs) of the front, in its order."""
    pts = [plot.Point("fp32", "auto", x, y, str(i)) for i, (x, y) in enumerate(coordinates)]
    return [int(p.label) for p in plot.pareto_front(pts)]


def chunks(png):
    """(type, width, height) of a PNG's chunks, width and height from IHDR."""
    assert png[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    types, at, size = [], 8, None
    while at < len(png):
        length, kind = struct.unpack(">I4s", png[at:at + 8])
        if kind == b"IHDR":
            size = struct.unpack(">II", png[at + 8:at + 16])
        types.append(kind.decode())
        at += 12 + length
    return types, size


class ParetoFront(unittest.TestCase):
    def test_empty_and_single_point(self):
        self.assertEqual(front_of([]), [])
        self.assertEqual(front_of([(3, 4)]), [0])

    def test_drops_dominated_points_and_orders_by_x(self):
        # (3, 4) is dominated by (2, 3); (5, 5) by everything before it.
        self.assertEqual(front_of([(4, 1), (3, 4), (1, 5), (5, 5), (2, 3)]), [2, 4, 0])

    def test_ties(self):
        # Equal points do not dominate each other: both copies stay, in order.
        self.assertEqual(front_of([(1, 1), (1, 1)]), [0, 1])
        # Same x: the lower y dominates. Same y: the lower x dominates.
        self.assertEqual(front_of([(1, 2), (1, 1)]), [1])
        self.assertEqual(front_of([(2, 1), (1, 1)]), [1])
        # A point tied in x with one optimal point and in y with another is dominated.
        self.assertEqual(front_of([(1, 3), (2, 1), (2, 3), (1, 3)]), [0, 3, 1])

    def test_skips_non_finite_and_compares_values_as_given(self):
        self.assertEqual(front_of([(math.nan, 0), (1, -math.inf), (math.inf, 0), (2, 2), (3, math.nan)]), [3])
        # Zero and negative values count as such, whatever the scale of the axes.
        self.assertEqual(front_of([(0, 5), (1, 1), (2, -1)]), [0, 1, 2])


HEADER = ("scene,tier,variant,power,max_rel,p999_rel,median_rel,max_ulp,max_lsb8,off_by_one_code,non_finite,"
          "spread_samples,tolerance_failures,worst_ratio,best_pass_median_ms,min_ms,max_ms,ms_per_1M,samples_per_s,"
          "pass_medians_ms,status\n")


def row(scene, tier, variant, max_rel, ms_per_1m, status="ok"):
    # 2^20 samples a dispatch: the dispatch's milliseconds are ms_per_1M * 1.048576.
    return (f"{scene},{tier},{variant},chain,{max_rel},0,0,0,0,0,0,100,0,0.1,{ms_per_1m * 1.048576},0,0,"
            f"{ms_per_1m},0,1 2 3,{status}\n")


class Script(unittest.TestCase):
    def run_script(self, csv_path, png_path):
        done = subprocess.run([sys.executable, SCRIPT, csv_path, png_path], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(png_path, "rb") as f:
            return done.stdout, f.read()

    def test_the_committed_csv_gives_a_png_of_the_size_without_text_chunks(self):
        committed = os.path.join(RESULTS, "accuracy-lavapipe.csv")
        with tempfile.TemporaryDirectory(prefix="phongc_plot_accuracy_") as tmp:
            _, png = self.run_script(committed, os.path.join(tmp, "a.png"))
            _, again = self.run_script(committed, os.path.join(tmp, "b.png"))
        self.assertEqual(png, again, "deterministic")
        types, size = chunks(png)
        self.assertEqual(size, (plot.WIDTH_IN * plot.DPI, plot.HEIGHT_IN * plot.DPI))
        self.assertEqual(types[0], "IHDR")
        self.assertEqual(types[-1], "IEND")
        for kind in ("tEXt", "iTXt", "zTXt", "tIME"):
            self.assertNotIn(kind, types, "no version, no date")

    def test_the_front_is_the_one_bench_accuracy_printed(self):
        # accuracy-three-scenes.csv is a bench_accuracy run (3 scenes x 15
        # rows); these lines ended its report, when the benchmark computed the
        # front itself (in C++) before the script took that over.
        expected = [
            "Pareto front (Cost vs accuracy per tier x variant, 3 scenes: x median, y max over scenes; lower time and "
            "lower max rel error are better): fp32 plain-normalize (7.4 ms, 1.36e-05); fp32 compensated (9.6 ms, "
            "1.13e-05); fp32 stable (11.3 ms, 3.09e-06); fp64 plain-normalize (15.7 ms, 1.91e-14); fp64 auto (18.7 ms, "
            "1.72e-14); fp64 stable (50.9 ms, 4.31e-15)",
            "Pareto front of studio: fp32 plain-normalize (7.2 ms, 1.36e-05); fp32 compensated (8.7 ms, 1.13e-05); "
            "fp32 stable (10.4 ms, 3.09e-06); fp64 plain-normalize (14.3 ms, 1.91e-14); fp64 compensated (17.6 ms, "
            "1.72e-14); fp64 stable (48.5 ms, 4.31e-15)",
            "Pareto front of lantern_row: fp32 plain-normalize (10.2 ms, 5.50e-06); fp32 auto (11.7 ms, 5.19e-06); "
            "fp32 stable (13.9 ms, 1.88e-06); fp64 plain-normalize (65.9 ms, 9.21e-15); fp64 pow (67.3 ms, 8.50e-15); "
            "fp64 stable (88.6 ms, 3.71e-15)",
            "Pareto front of textured: fp32 plain-normalize (7.4 ms, 3.70e-06); fp32 stable (11.3 ms, 1.09e-06); "
            "fp64 plain-normalize (15.7 ms, 1.07e-14); fp64 auto (18.7 ms, 8.07e-15); fp64 stable (50.9 ms, 1.33e-15)",
        ]
        with tempfile.TemporaryDirectory(prefix="phongc_plot_accuracy_") as tmp:
            text, _ = self.run_script(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                   "accuracy-three-scenes.csv"), os.path.join(tmp, "front.png"))
        self.assertEqual(text.splitlines(), expected)

    def test_rows_are_aggregated_over_scenes_and_failures_left_out(self):
        csv_text = HEADER + "".join([
            row("a", "fp32", "auto", 1e-6, 10),
            row("b", "fp32", "auto", 4e-6, 30),
            row("c", "fp32", "auto", 2e-6, 20),
            row("a", "fp64", "auto", 0, 40),           # Exact: drawn under the lowest error.
            row("a", "fp16", "pow", 1e-2, 5, "tolerance exceeded"),
            "b,fp16,stable,stable,,,,,,,,,,,,,,,,," + '"failed: analyse: no, really"\n',
        ])
        with tempfile.TemporaryDirectory(prefix="phongc_plot_accuracy_") as tmp:
            path = os.path.join(tmp, "rows.csv")
            with open(path, "w") as f:
                f.write(csv_text)
            rows = plot.read_rows(path)
            text, png = self.run_script(path, os.path.join(tmp, "rows.png"))
        self.assertEqual([r["status"] for r in rows], ["ok"] * 4 + ["tolerance exceeded"])
        self.assertEqual(plot.scenes_of(rows), ["a", "b", "c"])
        self.assertEqual(plot.timed_samples(rows), 1 << 20)
        pts = {p.label: (p.x, p.y) for p in plot.points(rows, plot.scenes_of(rows))}
        # Median time, worst error; a tier x variant measured on fewer scenes says so.
        self.assertEqual(pts, {"fp32 auto": (20, 4e-6), "fp64 auto (1/3 scenes)": (40, 0),
                               "fp16 pow (1/3 scenes)": (5, 1e-2)})
        lines = text.splitlines()
        self.assertEqual(lines[0], "Pareto front (Cost vs accuracy per tier x variant, 3 scenes: x median, y max over "
                                   "scenes; lower time and lower max rel error are better): fp16 pow (1/3 scenes) "
                                   "(5.0 ms, 1.00e-02); fp32 auto (20.0 ms, 4.00e-06); fp64 auto (1/3 scenes) "
                                   "(40.0 ms, 0.00e+00)")
        self.assertEqual(lines[1:], ["Pareto front of a: fp16 pow (5.0 ms, 1.00e-02); fp32 auto (10.0 ms, 1.00e-06); "
                                     "fp64 auto (40.0 ms, 0.00e+00)",
                                     "Pareto front of b: fp32 auto (30.0 ms, 4.00e-06)",
                                     "Pareto front of c: fp32 auto (20.0 ms, 2.00e-06)"])
        self.assertEqual(chunks(png)[1], (1100, 700))

    def test_the_summary_puts_build_compile_and_run_side_by_side(self):
        header = "scene,tier,variant,max_rel,max_lsb8,ms_per_1M,best_pass_median_ms,build_ms,compile_ms,compile_cold,repeat_compile_ms,status\n"
        csv_text = header + "".join([
            "a,fp32,auto,1e-6,0.5,10,10.48576,8,20,true,3,ok\n",
            "b,fp32,auto,4e-6,0.25,30,31.45728,12,60,false,5,ok\n",   # Not cold: left out of the compile median.
            "a,fp64,stable,1e-15,0.01,40,41.94304,9,50,true,2,ok\n",
            "b,fp64,stable,2e-15,0.02,44,46.137344,11,70,true,4,ok\n",
        ])
        with tempfile.TemporaryDirectory(prefix="phongc_plot_accuracy_") as tmp:
            path, summary = os.path.join(tmp, "rows.csv"), os.path.join(tmp, "summary.md")
            with open(path, "w") as f:
                f.write(csv_text)
            done = subprocess.run([sys.executable, SCRIPT, path, os.path.join(tmp, "p.png"), "--summary", summary],
                                  capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)
            with open(summary, encoding="utf-8") as f:
                lines = f.read().splitlines()
        self.assertEqual(lines[2:], ["| fp32 | auto | 10.0 | 20.0 (1 of 2) | 4.0 | 20.0 | 4e-06 | 0.5 | ✓ |",
                                     "| fp64 | stable | 10.0 | 60.0 | 3.0 | 42.0 | 2e-15 | 0.02 | ✓ |"])

    def test_a_csv_without_measured_rows_is_an_error(self):
        with tempfile.TemporaryDirectory(prefix="phongc_plot_accuracy_") as tmp:
            path = os.path.join(tmp, "empty.csv")
            with open(path, "w") as f:
                f.write(HEADER)
            done = subprocess.run([sys.executable, SCRIPT, path, os.path.join(tmp, "x.png")], capture_output=True,
                                  text=True)
            self.assertEqual(done.returncode, 1)
            self.assertIn("no measured rows", done.stderr)
            self.assertFalse(os.path.exists(os.path.join(tmp, "x.png")))


if __name__ == "__main__":
    unittest.main(verbosity=2)
