#!/usr/bin/python3
"""scripts/defaults_check.py on a made-up parameter sweep: the variant whose parameters all have
the registry's defaults is found and ranked by its geometric-mean slowdown per scene and
workload; a strategy whose default did not run says so."""

import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "defaults_check.py")
FIELDS = ["cell", "scene", "strategy", "variant", "workload", "rays", "threads", "status", "time_ms"]
ACCELS = [{"name": "grid", "params": [{"name": "lambda", "default": 4.0},
                                      {"name": "mailbox", "default": False}]},
          {"name": "octree", "params": [{"name": "leaf_size", "default": 8}]}]
# grid, time in ms for 1000 rays, per scene: lambda=8 is fastest on a, the default on b.
TIMES = {("grid", "lambda=4,mailbox=false"): {"a": 2.0, "b": 1.0},
         ("grid", "lambda=8,mailbox=false"): {"a": 1.0, "b": 1.5},
         ("grid", "lambda=8,mailbox=true"): {"a": 1.2, "b": 4.0},
         ("octree", "leaf_size=2"): {"a": 1.0, "b": 1.0},
         ("octree", "leaf_size=4"): {"a": 2.0, "b": 2.0}}


def write(folder):
    path = os.path.join(folder, "params.csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        for (strategy, variant), times in TIMES.items():
            for scene, t in times.items():
                w.writerow({"cell": f"{scene}/{strategy}:{variant}/eye/t1", "scene": scene,
                            "strategy": strategy, "variant": variant, "workload": "eye",
                            "rays": 1000, "threads": 1, "status": "ok", "time_ms": t})
    accels = os.path.join(folder, "accels.json")
    with open(accels, "w") as f:
        json.dump(ACCELS, f)
    return path, accels


class DefaultsCheckTest(unittest.TestCase):
    def test_the_default_is_found_and_ranked(self):
        with tempfile.TemporaryDirectory() as d:
            path, accels = write(d)
            done = subprocess.run([sys.executable, SCRIPT, path, "--accels", accels],
                                  capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        # Default: 2x on a, 1x on b -> sqrt(2) = 1.41x; lambda=8: 1x and 1.5x -> 1.22x, the best.
        self.assertIn("| grid | lambda=4,mailbox=false | 1.41x | 2 of 3 | lambda=8,mailbox=false | "
                      "1.22x | 2 | a / eye: 2.00x |", done.stdout)
        self.assertIn("| octree | not in the sweep | | | leaf_size=2 | 1.00x | 2 | |", done.stdout)
        self.assertIn("| lambda=4,mailbox=false (default) | 1.41x | 2 |", done.stdout)


if __name__ == "__main__":
    unittest.main()
