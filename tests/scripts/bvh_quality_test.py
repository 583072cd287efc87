#!/usr/bin/python3
"""scripts/bvh_quality.py on a made-up sweep: a time that is exactly the SAH cost correlates 1
with it, a time that is SAH + 2 EPO is found by the weight fit (in sample and held out), groups
are per scene, workload and tree kind (width), groups of fewer than four builders and cells at
two threads are left out, and a sweep without quality metrics is a one-line error."""

import csv
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "bvh_quality.py")
FIELDS = ["cell", "scene", "family", "size", "primitives", "strategy", "variant", "workload", "rays",
          "threads", "status", "time_ms", "sah_cost", "epo", "leaves", "mean_leaf_size"]
BUILDERS = ["median", "sah-binned", "sah-sweep", "lbvh", "sbvh"]


def rows(time_of, scenes=("a", "b", "c"), epo=True):
    out = []
    for s_i, scene in enumerate(scenes):
        for width in ("2", "8"):
            for b_i, b in enumerate(BUILDERS):
                sah = 10.0 + 3.0 * b_i + s_i
                e = [0.5, 4.0, 1.0, 3.0, 0.1][b_i] + 0.2 * s_i
                for threads in (1, 2):
                    t = time_of(sah, e) * (7.0 if threads == 2 else 1.0)
                    out.append({"cell": f"{scene}/bvh:{b}/eye/t{threads}", "scene": scene,
                                "family": scene, "size": 1, "primitives": 100, "strategy": "bvh",
                                "variant": f"builder={b},width={width}", "workload": "eye",
                                "rays": 1000, "threads": threads, "status": "ok",
                                "time_ms": t * 1000 / 1e6, "sah_cost": sah,
                                "epo": e if epo else "", "leaves": 10 + b_i,
                                "mean_leaf_size": 2.0})
    # Two sphere-bounded builders only: too few to correlate.
    for b in ("sah-binned", "sah-sweep"):
        out.append({"cell": f"a/bvh-sphere:{b}/eye/t1", "scene": "a", "family": "a", "size": 1,
                    "primitives": 100, "strategy": "bvh-sphere", "variant": f"builder={b}",
                    "workload": "eye", "rays": 1000, "threads": 1, "status": "ok", "time_ms": 1.0,
                    "sah_cost": 5.0, "epo": 1.0, "leaves": 3, "mean_leaf_size": 1.0})
    return out


def run(table):
    with tempfile.TemporaryDirectory() as d:
        folder = os.path.join(d, "bvh")
        os.mkdir(folder)
        with open(os.path.join(folder, "bvh.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=FIELDS)
            w.writeheader()
            w.writerows(table)
        p = subprocess.run([sys.executable, SCRIPT, folder], capture_output=True, text=True)
        return p.returncode, p.stdout, p.stderr


class BvhQualityTest(unittest.TestCase):
    def test_time_equal_to_sah_correlates_one(self):
        code, out, _ = run(rows(lambda sah, e: sah))
        self.assertEqual(code, 0)
        lines = [l for l in out.splitlines() if l.startswith("| a | eye | bvh width 2 |")]
        self.assertEqual(len(lines), 1)
        cells = [c.strip() for c in lines[0].split("|")[1:-1]]
        self.assertEqual(cells[3], "5")  # builders
        self.assertEqual(cells[4], "1.00 / 1.00")  # sah_cost
        self.assertIn("w = 0 ", out)
        self.assertNotIn("bvh-sphere", out)
        self.assertEqual(sum(1 for l in out.splitlines() if l.startswith("| ")), 1 + 6)

    def test_weight_found_when_time_is_sah_plus_two_epo(self):
        code, out, _ = run(rows(lambda sah, e: sah + 2.0 * e))
        self.assertEqual(code, 0)
        weight = float(out.split("w = ")[1].split(" ")[0])
        self.assertAlmostEqual(weight, 2.0, delta=0.4)  # the grid's nearest step
        line = next(l for l in out.splitlines() if l.startswith("| b | eye | bvh width 8 |"))
        combined = line.split("|")[-3].strip()
        self.assertTrue(combined.startswith("1.00 /"), line)
        self.assertIn("better than SAH alone in 6 of 6 groups", out)

    def test_sweep_without_quality_is_an_error(self):
        code, out, err = run(rows(lambda sah, e: sah, epo=False))
        self.assertNotEqual(code, 0)
        self.assertIn("quality", err)
        self.assertEqual(len(err.strip().splitlines()), 1)


if __name__ == "__main__":
    unittest.main()
