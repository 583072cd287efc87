#!/usr/bin/python3
"""scripts/build_scaling.py on a made-up micro_bvh_build output: medians only, the ratio to
Embree where the benchmark gives one, the growth over the last decade; a file without such
benchmarks is a one-line error."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "build_scaling.py")


def bench(strategy, builder, n, aggregate, ms, x=None):
    b = {"name": f"build/{strategy}/{builder}/{n}/min_time:0.200/manual_time_{aggregate}",
         "aggregate_name": aggregate, "real_time": ms}
    if x is not None:
        b["x_embree"] = x
    return b


def run(benchmarks):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "build_time.json")
        with open(path, "w") as f:
            json.dump({"benchmarks": benchmarks}, f)
        return subprocess.run([sys.executable, SCRIPT, path], capture_output=True, text=True)


class BuildScalingTest(unittest.TestCase):
    def test_medians_ratios_and_growth(self):
        done = run([bench("bvh", "median", 1000, "median", 0.5, 0.25),
                    bench("bvh", "median", 1000, "mean", 9.0, 9.0),  # not a median: ignored
                    bench("bvh", "median", 10000, "median", 7.0, 0.5),
                    bench("embree", "medium", 1000, "median", 2.0),
                    bench("embree", "medium", 10000, "median", 25000.0)])
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("| bvh median | 0.5 ms (0.25x Embree) | 7 ms (0.50x Embree) | 14.0x |", done.stdout)
        self.assertIn("| embree medium | 2 ms | 25 s | 12500.0x |", done.stdout)

    def test_no_build_benchmark_is_a_one_line_error(self):
        done = run([{"name": "eye/tetra", "aggregate_name": "median", "real_time": 1.0}])
        self.assertNotEqual(done.returncode, 0)
        self.assertEqual(len(done.stderr.strip().splitlines()), 1, done.stderr)


if __name__ == "__main__":
    unittest.main()
