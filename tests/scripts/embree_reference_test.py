#!/usr/bin/python3
"""scripts/embree_reference.py on a made-up benchmark report: medians over the repetitions (a slow
repetition does not move them), the ratios to the bare loop and the null strategy's share."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "embree_reference.py")

RATES = {"bare": [20.0, 5.0, 20.0], "embree": [19.0, 19.0, 1.0], "bvh": [10.0, 10.0, 10.0],
         "null": [400.0, 400.0, 400.0], "bare-p8": [40.0] * 3, "embree-p8": [36.0] * 3,
         "bvh-p8": [20.0] * 3, "bare-p16": [50.0] * 3, "bvh-p16": [60.0] * 3}


def report():
    rows = []
    for config, rates in RATES.items():
        for r in rates:
            rows.append({"run_name": f"eye/tetra-s6.nff/{config}", "run_type": "iteration",
                         "Mrays/s": r, "hits": 0 if config == "null" else 49802})
        rows.append({"run_name": f"eye/tetra-s6.nff/{config}", "run_type": "aggregate",
                     "aggregate_name": "mean", "Mrays/s": 1.0, "hits": 0})
    return {"benchmarks": rows}


class EmbreeReferenceTest(unittest.TestCase):
    def test_medians_ratios_and_null_share(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "out.json")
            with open(path, "w") as f:
                json.dump(report(), f)
            out = subprocess.run([sys.executable, SCRIPT, path], capture_output=True, text=True,
                                 check=True).stdout
        row = [l for l in out.splitlines() if l.startswith("| eye | tetra-s6 |")]
        self.assertEqual(len(row), 2, out)  # single rays, then packets
        cells = [c.strip() for c in row[0].strip("|").split("|")]
        self.assertEqual(cells[2:7], ["20.00", "19.00", "10.00", "0.950", "0.500"])
        self.assertEqual(cells[7], "49802 / 49802 / 49802")
        # null: 2.5 ns a ray; the fastest strategy (embree, 19 Mrays/s): 52.6 ns.
        self.assertEqual(cells[8:10], ["2.50", "4.8 %"])
        # Packets against bare Embree's packets of the same width.
        prow = [l for l in out.splitlines() if l.startswith("| eye | tetra-s6 |")][1]
        cells = [c.strip() for c in prow.strip("|").split("|")]
        self.assertEqual(cells[2:7], ["40.00", "36.00", "20.00", "50.00", "60.00"])
        self.assertEqual(cells[7:10], ["0.900", "0.500", "1.200"])
        self.assertIn("| eye | geometric mean of 1 | 0.900 | 0.500 | 1.200 |", out)
        self.assertIn("| eye | geometric mean of 1 | 0.950 | 0.500 |", out)


if __name__ == "__main__":
    unittest.main()
