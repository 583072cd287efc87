#!/usr/bin/python3
"""scripts/cone_accuracy.py's table: one row per scene and renderer, times and errors as given,
and the error x time figure relative to one ray per pixel of the same scene."""

import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import cone_accuracy  # noqa: E402


class TableTest(unittest.TestCase):
    def test_rows_and_the_figure_of_merit(self):
        rows = []
        for i, scene in enumerate(cone_accuracy.SCENES):
            rows.append({"scene": scene, "series": "cone", "ms": 40.0, "rmse": 0.01, "worst": 0.1})
            for spp in cone_accuracy.RAY_SPPS:
                rows.append({"scene": scene, "series": f"rays x{spp}", "ms": 2.0 * spp,
                             "rmse": 0.04 / spp ** 0.5, "worst": 0.2 + i})
        text = cone_accuracy.table(rows, 64, 256)
        lines = [l for l in text.splitlines() if l.startswith("| ") and "renderer" not in l]
        self.assertEqual(len(lines), len(cone_accuracy.SCENES) * (1 + len(cone_accuracy.RAY_SPPS)))
        cone = next(l for l in lines if l.startswith(f"| {cone_accuracy.SCENES[0]} | cone |"))
        # (0.01 * 40) / (0.04 * 2) = 5
        self.assertTrue(cone.endswith("| 40.0 | 0.0100 | 0.100 | 5.00 |"), cone)
        one = next(l for l in lines if l.startswith(f"| {cone_accuracy.SCENES[1]} | rays x1 |"))
        self.assertTrue(one.endswith("| 1.00 |"), one)
        self.assertIn("against the same ray tracer at 256 rays per pixel", text)


if __name__ == "__main__":
    unittest.main()
