#!/usr/bin/python3
"""scripts/before_after.py on made-up runs of two binaries: the change is read from each run's
ratio to the reference, so a run on a slower machine moment does not look like a regression,
the runs' medians are taken per side, and runs of different cells are refused."""

import csv
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "before_after.py")
COLUMNS = ["cell", "scene", "family", "size", "strategy", "variant", "workload", "threads",
           "status", "build_ms", "time_ms"]


def write_run(path, embree_ms, bvh_ms, scene="teapot-s2"):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS)
        w.writeheader()
        for strategy, variant, ms in [("embree", "", embree_ms), ("bvh", "width=8", bvh_ms)]:
            w.writerow({"cell": f"{scene}/{strategy}/eye-64x64/t1", "scene": scene, "family": "teapot",
                        "size": 2, "strategy": strategy, "variant": variant, "workload": "eye-64x64",
                        "threads": 1, "status": "ok", "build_ms": 1.0, "time_ms": ms})


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def mean_row(markdown):
    return next(line for line in markdown.splitlines() if line.startswith("| bvh:width=8 |"))


class BeforeAfterTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def path(self, name):
        return os.path.join(self.dir.name, name + ".csv")

    def test_change_is_the_ratio_of_ratios_to_the_reference(self):
        # Before: 2.0x Embree. After, on a machine moment twice as slow: bvh's own time rose
        # from 5 to 8 ms, but it is now 2.5x Embree: 1.25x faster.
        write_run(self.path("before"), 10.0, 5.0)
        write_run(self.path("after"), 20.0, 8.0)
        out = run(self.path("before"), "--after", self.path("after"))
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("| 1.250 |", mean_row(out.stdout))

    def test_median_over_each_sides_runs(self):
        # Before runs 2.0, 2.0, 1.0 (median 2.0); after 3.0, 2.0, 3.0 (median 3.0): 1.5x.
        for i, (e, b) in enumerate([(10.0, 5.0), (10.0, 5.0), (10.0, 10.0)]):
            write_run(self.path(f"b{i}"), e, b)
        for i, (e, b) in enumerate([(9.0, 3.0), (10.0, 5.0), (12.0, 4.0)]):
            write_run(self.path(f"a{i}"), e, b)
        out = run(*[self.path(f"b{i}") for i in range(3)], "--after", *[self.path(f"a{i}") for i in range(3)])
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("| 1.500 |", mean_row(out.stdout))

    def test_runs_of_other_cells_are_refused_naming_the_file(self):
        write_run(self.path("before"), 10.0, 5.0)
        write_run(self.path("after"), 10.0, 5.0, scene="tetra-s2")
        out = run(self.path("before"), "--after", self.path("after"))
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("after.csv", out.stderr)
        self.assertEqual(len(out.stderr.strip().splitlines()), 1, out.stderr)


if __name__ == "__main__":
    unittest.main()
