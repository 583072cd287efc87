#!/usr/bin/python3
"""scripts/ratios.py on a made-up two-strategy sweep: the ratio of medians, the paired per-round
ratio (which a slow spell shared by both sides of a round does not move), and the error when
--paired has no JSON to read."""

import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "ratios.py")

# Per round: Embree's times and the bvh's. Round 1 is a slow spell for both; in round 2 only the
# bvh is slowed. Medians: 10 / 6 = 1.67x. Per round: 2, 2, 1.67, 2, 2 -> median 2.00x.
EMBREE = [10.0, 30.0, 10.0, 12.0, 10.0]
BVH = [5.0, 15.0, 6.0, 6.0, 5.0]
COLUMNS = ["cell", "scene", "family", "size", "strategy", "variant", "workload", "threads",
           "status", "build_ms", "time_ms"]


def cell(strategy):
    return f"teapot-s2/{strategy}/eye-64x64/t1"


def write_sweep(folder, name, with_json=True):
    rows = [{"cell": cell("embree"), "strategy": "embree", "variant": "", "time_ms": sorted(EMBREE)[2],
             "build_ms": 4.0},
            {"cell": cell("bvh:width=8"), "strategy": "bvh", "variant": "width=8",
             "time_ms": sorted(BVH)[2], "build_ms": 6.0}]
    with open(os.path.join(folder, name + ".csv"), "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({"scene": "teapot-s2", "family": "teapot", "size": 2, "workload": "eye-64x64",
                        "threads": 1, "status": "ok", **r})
    if not with_json:
        return
    runs = [{"name": c + "/min_time:0.050/repeats:1", "run_name": c + "/min_time:0.050/repeats:1",
             "run_type": "iteration", "repetition_index": k, "real_time": t}
            for c, times in [(cell("embree"), EMBREE), (cell("bvh:width=8"), BVH)]
            for k, t in enumerate(times)]
    with open(os.path.join(folder, name + ".json"), "w") as f:
        json.dump({"benchmarks": runs}, f)


def ratios(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def mean_row(markdown):
    return next(line for line in markdown.splitlines() if line.startswith("| bvh:width=8 | embree |"))


class RatiosTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.folder = os.path.join(self.dir.name, "sweep")
        os.mkdir(self.folder)
        write_sweep(self.folder, "sweep")

    def tearDown(self):
        self.dir.cleanup()

    def test_ratio_of_medians(self):
        out = ratios(self.folder)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("| 1.67× |", mean_row(out.stdout))

    def test_paired_ratio_is_the_median_of_the_rounds(self):
        out = ratios("--paired", self.folder)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("| 2.00× |", mean_row(out.stdout))

    def test_paired_without_json_names_the_missing_file(self):
        write_sweep(self.folder, "run2", with_json=False)
        out = ratios("--paired", self.folder, os.path.join(self.folder, "run2.csv"))
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("run2.json", out.stderr)
        self.assertEqual(len(out.stderr.strip().splitlines()), 1, out.stderr)

    def test_against_a_variant_of_the_same_strategy(self):
        # Two variants of one strategy: relabel the embree row as bvh:width=4; the reference is
        # then picked by its label, and the other variant is compared with it.
        path = os.path.join(self.folder, "sweep.csv")
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        rows[0].update(strategy="bvh", variant="width=4", cell=cell("bvh:width=4"))
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, COLUMNS)
            w.writeheader()
            w.writerows(rows)
        out = ratios("--against", "bvh:width=4", path)
        self.assertEqual(out.returncode, 0, out.stderr)
        row = next(line for line in out.stdout.splitlines()
                   if line.startswith("| bvh:width=8 | bvh:width=4 |"))
        self.assertIn("| 1.67× |", row)
        self.assertNotIn("| bvh:width=4 | bvh:width=4 |", out.stdout)


if __name__ == "__main__":
    unittest.main()
