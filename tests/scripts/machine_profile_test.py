#!/usr/bin/python3
"""scripts/machine_profile.py on made-up micro_op_costs output: ns per operation is 1e9 over
items per second (the median repetition), a hit's cost is the hit rays' test less the miss
test, the binary's counter set is kept, and output without that counter set or with an
operation the binary does not count is a one-line error naming the file."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "machine_profile.py")
COUNTERS = "eye,bound_box,node,prim_sphere,hit_sphere,mailbox_skip"


def bench(name, ns, run_type="iteration", aggregate=None):
    b = {"name": name, "run_name": name, "run_type": run_type, "items_per_second": 1e9 / ns}
    if aggregate:
        b["aggregate_name"] = aggregate
    return b


def run(doc):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "op.json")
        with open(path, "w") as f:
            json.dump(doc, f)
        out = os.path.join(d, "profile.json")
        p = subprocess.run([sys.executable, SCRIPT, path, "-o", out], capture_output=True, text=True)
        profile = None
        if p.returncode == 0:
            with open(out) as f:
                profile = json.load(f)
        return p.returncode, profile, p.stderr


class MachineProfileTest(unittest.TestCase):
    def test_costs_per_operation(self):
        code, p, err = run({"context": {"counters": COUNTERS, "host_name": "h"}, "benchmarks": [
            bench("cost/bound_box", 2.0), bench("cost/bound_box", 3.0), bench("cost/bound_box", 9.0),
            bench("cost/prim_sphere", 4.0), bench("cost/hit_rays_sphere", 10.0),
            bench("cost/mailbox_skip", 1.0, "aggregate", "median"),
            bench("cost/mailbox_skip", 7.0, "aggregate", "mean"),
            bench("cost/bound_box_w8", 0.25)]})
        self.assertEqual(code, 0, err)
        costs = dict(zip(p["all"]["operations"], p["all"]["costs"]))
        self.assertAlmostEqual(costs["bound_box"], 3.0)   # the median of three
        self.assertAlmostEqual(costs["prim_sphere"], 4.0)
        self.assertAlmostEqual(costs["hit_sphere"], 6.0)  # 10 on hitting rays less the miss test
        self.assertAlmostEqual(costs["mailbox_skip"], 1.0)  # the median aggregate, not the mean
        self.assertEqual(costs["per_ray"], 0.0)
        self.assertNotIn("node", costs)  # not timed on its own: no entry
        self.assertEqual(p["lane_width_costs"], {"bound_box": {"8": 0.25}})
        self.assertEqual(p["counters"], COUNTERS.split(","))
        self.assertEqual(p["machine"]["host_name"], "h")

    def test_output_of_another_binary_is_refused(self):
        code, _, err = run({"context": {}, "benchmarks": []})
        self.assertNotEqual(code, 0)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertIn("op.json: not micro_op_costs output", err)
        code, _, err = run({"context": {"counters": COUNTERS},
                            "benchmarks": [bench("cost/cell_step", 5.0)]})
        self.assertNotEqual(code, 0)
        self.assertIn("not counters of this binary: ['cell_step']", err)


if __name__ == "__main__":
    unittest.main()
