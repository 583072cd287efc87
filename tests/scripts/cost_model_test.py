#!/usr/bin/python3
"""scripts/cost_model.py on made-up sweeps: cells timed exactly as a known cost per operation
gives are fitted back to those costs with R^2 = 1 and reproduce a cell's time; a strategy without
counts is left out and named; too few cells to fit is a one-line error."""

import csv
import json
import os
import random
import re
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "cost_model.py")
FIELDS = ["cell", "scene", "family", "size", "primitives", "strategy", "variant", "workload", "rays",
          "threads", "status", "time_ms", "node", "cell_step", "prim_triangle", "prim_sphere"]
# ns per ray, per node visit, per cell step, per triangle test and per sphere test.
COSTS = {"per_ray": 5.0, "node": 12.0, "cell_step": 20.0, "prim_triangle": 9.0, "prim_sphere": 4.0}


def cell(n, strategy, counts, rays=1000, threads=1, time_ms=None):
    if time_ms is None:
        per_ray = COSTS["per_ray"] + sum(COSTS[k] * v / rays for k, v in counts.items())
        time_ms = per_ray * rays / 1e6
    return {"cell": f"s{n}/{strategy}/eye/t{threads}", "scene": f"s{n}", "family": "s", "size": n,
            "primitives": 10 ** (1 + n % 5), "strategy": strategy, "variant": "", "workload": "eye",
            "rays": rays, "threads": threads, "status": "ok", "time_ms": time_ms,
            **{k: counts.get(k, 0) for k in ("node", "cell_step", "prim_triangle", "prim_sphere")}}


def made_up_rows(seed=7):
    rng = random.Random(seed)
    rows = []
    for n in range(12):
        rows.append(cell(n, "bvh", {"node": rng.randint(1000, 90000),
                                    "prim_triangle": rng.randint(500, 40000),
                                    "prim_sphere": rng.randint(0, 20000)}))
        rows.append(cell(n, "grid", {"cell_step": rng.randint(1000, 60000),
                                     "prim_triangle": rng.randint(500, 40000),
                                     "prim_sphere": rng.randint(0, 20000)}))
        rows.append(cell(n, "brute", {"prim_triangle": rng.randint(10 ** 4, 10 ** 6),
                                      "prim_sphere": rng.randint(0, 10 ** 5)}))
        rows.append(cell(n, "embree", {}, time_ms=0.05))             # no counts: left out
        rows.append(cell(n, "bvh", {"node": 5}, threads=2, time_ms=9))  # another thread count
    return rows


def write(folder, rows):
    path = os.path.join(folder, "made_up.csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        w.writerows(rows)
    return path


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


class CostModelTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def test_known_costs_are_fitted_back_and_reproduce_a_cells_time(self):
        rows = made_up_rows()
        path = write(self.dir.name, rows)
        profile = os.path.join(self.dir.name, "profile.json")
        done = run(path, "--profile", profile)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("Left out for lack of counts: embree.", done.stdout)
        self.assertIn("R^2 1.000 (of log time 1.000), median |error| 0.0 %", done.stdout)
        with open(profile) as f:
            fitted = json.load(f)
        self.assertEqual(fitted["counters"], ["node", "cell_step", "prim_triangle", "prim_sphere"])
        self.assertEqual(fitted["all"]["costs"], fitted["sweeps"]["made_up.csv"]["pooled"]["costs"])
        fitted = fitted["sweeps"]["made_up.csv"]
        costs = dict(zip(fitted["operations"], fitted["pooled"]["costs"]))
        for k, v in COSTS.items():
            self.assertAlmostEqual(costs[k], v, places=6, msg=k)
        self.assertAlmostEqual(costs["per_ray"], COSTS["per_ray"], places=6)
        # A cell the fit has not seen is timed by the fitted costs as by the true ones.
        unseen = cell(99, "grid", {"cell_step": 31337, "prim_triangle": 4242, "prim_sphere": 77})
        predicted = (costs["per_ray"] + sum(costs[k] * unseen[k] / unseen["rays"]
                                           for k in ("node", "cell_step", "prim_triangle", "prim_sphere")))
        self.assertAlmostEqual(predicted, unseen["time_ms"] * 1e6 / unseen["rays"], places=6)
        self.assertEqual(set(fitted["strategies"]), {"bvh", "grid", "brute"})

    def test_a_cost_the_counts_cannot_see_shows_as_error(self):
        rows = made_up_rows()
        for r in rows:  # every large scene's bvh cells take twice the model's time (cache misses)
            if r["strategy"] == "bvh" and r["threads"] == 1 and r["primitives"] >= 10 ** 5:
                r["time_ms"] *= 2
        done = run(write(self.dir.name, rows))
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertNotIn("R^2 1.000", done.stdout)
        self.assertRegex(done.stdout, r"\* s\d+/bvh/eye/t1: measured")  # the worst cells are bvh's

    def test_a_profile_predicts_another_sweep_and_refuses_another_counter_set(self):
        fitted_on = write(self.dir.name, made_up_rows(seed=7))
        profile = os.path.join(self.dir.name, "profile.json")
        self.assertEqual(run(fitted_on, "--profile", profile).returncode, 0)
        other = os.path.join(self.dir.name, "other")
        os.mkdir(other)
        done = run(write(other, made_up_rows(seed=11)), "--predict", profile)
        self.assertEqual(done.returncode, 0, done.stderr)
        # Exact costs: the other sweep's times are reproduced and its strategies ranked right.
        self.assertRegex(done.stdout, r"\| made_up \| \? \| 36 \| 1\.000 \| 0\.0 % \| 1\.00 \| 12 of 12 \|")
        # A binary with another counter (a column more) is refused in one line.
        rows = made_up_rows(seed=11)
        for r in rows:
            r["leaf"] = 0
        path = os.path.join(other, "made_up.csv")
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, FIELDS[:12] + ["steps_per_ray"] + FIELDS[12:] + ["leaf"],
                               extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)
        refused = run(path, "--predict", profile)
        self.assertNotEqual(refused.returncode, 0)
        self.assertEqual(len(refused.stderr.strip().splitlines()), 1, refused.stderr)
        self.assertIn("another counter set", refused.stderr)
        self.assertIn("['leaf'] more", refused.stderr)

    def test_a_profile_prices_box_tests_at_the_nodes_width(self):
        # bvh cells of width 8 cost 1 ns per box, everything else 4 ns: a profile with the
        # scalar cost only mispredicts them, one with the 8-wide cost predicts them exactly.
        rows = []
        for n in range(8):
            for width, box_ns in (("8", 1.0), ("2", 4.0)):
                boxes = 1000 * (n + 1)
                rows.append({"cell": f"s{n}/bvh:w{width}/eye/t1", "scene": f"s{n}", "family": "s",
                             "size": n, "primitives": 100, "strategy": "bvh",
                             "variant": f"width={width}", "workload": "eye", "rays": 1000,
                             "threads": 1, "status": "ok", "time_ms": box_ns * boxes / 1e6,
                             "node": 0, "cell_step": 0, "prim_triangle": 0, "prim_sphere": 0,
                             "bound_box": boxes})
        path = os.path.join(self.dir.name, "boxes.csv")
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, FIELDS + ["bound_box"])
            w.writeheader()
            w.writerows(rows)
        counters = ["node", "cell_step", "prim_triangle", "prim_sphere", "bound_box"]
        profile = os.path.join(self.dir.name, "p.json")
        with open(profile, "w") as f:
            json.dump({"counters": counters, "all": {"operations": ["per_ray", "bound_box"],
                                                     "costs": [0.0, 4.0]},
                       "lane_width_costs": {"bound_box": {"8": 1.0}}}, f)
        done = run(path, "--predict", profile)
        self.assertEqual(done.returncode, 0, done.stderr)
        scalar = next(l for l in done.stdout.splitlines() if l.startswith("| boxes |"))
        lanes = next(l for l in done.stdout.splitlines() if l.startswith("| boxes, box tests"))
        self.assertNotIn("| 0.0 % |", scalar)
        self.assertIn("| 1.000 | 0.0 % |", lanes)

    def test_held_out_sweeps_are_predicted_by_the_others(self):
        a, b = (os.path.join(self.dir.name, n) for n in ("a", "b"))
        os.mkdir(a), os.mkdir(b)
        done = run(write(a, made_up_rows(seed=7)), write(b, made_up_rows(seed=11)))
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("| sweep held out |", done.stdout)
        self.assertEqual(len(re.findall(r"^\| made_up \| 36 \| 1\.000 \| 0\.0 % \|", done.stdout,
                                        re.M)), 2, done.stdout)

    def test_cells_file_gives_every_cells_modelled_time(self):
        a, b = (os.path.join(self.dir.name, n) for n in ("a", "b"))
        os.mkdir(a), os.mkdir(b)
        out = os.path.join(self.dir.name, "cells")
        done = run(write(a, made_up_rows(seed=7)), write(b, made_up_rows(seed=11)), "--cells", out)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(out, "made_up.modelled.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 36)  # counted cells at one thread: not embree's, not t2
        for r in rows:
            measured = float(r["measured_ns"])
            for k in ("pooled", "strategy", "held_out"):  # exact costs: every model is exact
                self.assertAlmostEqual(float(r[k + "_ns"]), measured, delta=1e-4 * measured)
                self.assertAlmostEqual(float(r[k + "_error"]), 0.0, places=3)

    def test_too_few_cells_is_a_one_line_error(self):
        done = run(write(self.dir.name, made_up_rows()[:5]))
        self.assertNotEqual(done.returncode, 0)
        self.assertEqual(len(done.stderr.strip().splitlines()), 1, done.stderr)
        self.assertIn("too few to fit", done.stderr)


if __name__ == "__main__":
    unittest.main()
