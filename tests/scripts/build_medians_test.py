#!/usr/bin/python3
"""scripts/build_medians.py on made-up build sweeps: builders named flat or nested
(builder=sbvh(min_leaf_size=4,max_duplication=2)) are paired with Embree at the matching quality,
packet variants count as more builds, and runs without any such pair are an error, not an
empty report."""

import csv
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "build_medians.py")
ROWS = [("bvh", "builder=sah-binned(min_leaf_size=4),packet=1,width=8", 3.0),
        ("bvh", "builder=sah-binned(min_leaf_size=4),packet=8,width=8", 5.0),
        ("bvh", "builder=sbvh(min_leaf_size=4,max_duplication=2),width=8", 8.0),
        ("embree", "", 2.0), ("embree", "packet=8", 2.0), ("embree", "quality=high", 4.0)]


def run(rows):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "build_time.csv")
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, ["scene", "strategy", "variant", "build_ms"])
            w.writeheader()
            for strategy, variant, ms in rows:
                w.writerow({"scene": "s", "strategy": strategy, "variant": variant, "build_ms": ms})
        return subprocess.run([sys.executable, SCRIPT, path], capture_output=True, text=True)


class BuildMediansTest(unittest.TestCase):
    def test_nested_builders_pair_with_their_embree_quality(self):
        done = run(ROWS)
        self.assertEqual(done.returncode, 0, done.stderr)
        # binned: builds 3 and 5 (packet dropped) -> median 4 over Embree medium's 2.
        self.assertIn("bvh:builder=sah-binned(min_leaf_size=4),width=8 over embree:: geometric "
                      "mean 2.00x over 1 scenes, 2 builds each", done.stdout)
        self.assertIn("bvh:builder=sbvh(min_leaf_size=4,max_duplication=2),width=8 over "
                      "embree:quality=high: geometric mean 2.00x", done.stdout)

    def test_no_pair_is_an_error(self):
        done = run([r for r in ROWS if r[0] == "bvh"])
        self.assertNotEqual(done.returncode, 0)
        self.assertIn("no bvh builder", done.stderr)


if __name__ == "__main__":
    unittest.main()
