#!/usr/bin/python3
"""scripts/tables.py on a made-up render sweep: with <experiment>.by_query.csv beside the CSV it
adds the bound, node and primitive tests per ray of each query type and strategy (shadow
segments counted as shadow rays); without it, no such table; a bad row names its file and line;
shards merged from several CPU models are flagged."""

import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "tables.py")
COUNTERS = ["eye", "eye_hit", "shadow", "reflection", "refraction", "light_sample", "glossy",
            "diffuse", "shadow_segment", "bound_box", "bound_sphere", "node", "leaf", "empty_leaf",
            "cell_step", "prim_sphere", "prim_polygon", "prim_triangle", "prim_cone", "hit_sphere",
            "hit_polygon", "hit_triangle", "hit_cone", "mailbox_skip", "fragment", "fallback"]
KEYS = ["cell", "scene", "size", "strategy", "variant", "workload", "threads"]
# strategy, query, counters: bvh's eye rays cost 3 bound, 5 node and 2 prim tests each; its 40
# shadow rays and 10 segments (50 rays) 1, 2 and 0.5; brute's eye rays 0, 0 and 3000 (whole).
SPLIT = [("bvh", "eye", {"eye": 100, "eye_hit": 80, "bound_box": 250, "bound_sphere": 50,
                         "node": 500, "prim_sphere": 150, "prim_polygon": 50}),
         ("bvh", "shadow", {"shadow": 40, "shadow_segment": 10, "bound_box": 50, "node": 100,
                            "prim_triangle": 25}),
         ("brute", "eye", {"eye": 100, "eye_hit": 80, "prim_sphere": 300000})]
# A variant of bvh: left out of the table, as the strategies' tables leave it out.
VARIANT = ("bvh", "eye", {"eye": 100, "node": 7}, "width=8")


def write_sweep(folder, split_rows):
    os.makedirs(folder)
    with open(os.path.join(folder, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, KEYS + ["family", "status", "time_ms"])
        w.writeheader()
        for s in ("bvh", "brute"):
            w.writerow({"cell": f"balls-s1/{s}/whitted/t1", "scene": "balls-s1", "family": "balls",
                        "size": 1, "strategy": s, "variant": "", "workload": "whitted",
                        "threads": 1, "status": "ok", "time_ms": 10.0})
    if split_rows is None:
        return
    with open(os.path.join(folder, "sweep.by_query.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, KEYS + ["query"] + COUNTERS)
        w.writeheader()
        for s, q, counts, *variant in split_rows:
            w.writerow({"cell": f"balls-s1/{s}/whitted/t1", "scene": "balls-s1", "size": 1,
                        "strategy": s, "variant": "".join(variant), "workload": "whitted", "threads": 1,
                        "query": q, **{c: counts.get(c, 0) for c in COUNTERS}})


def tables(folder):
    return subprocess.run([sys.executable, SCRIPT, folder, "-o", "-"], capture_output=True, text=True)


def row(markdown, name):
    return next((line for line in markdown.splitlines() if line.startswith(f"| {name} |")), None)


class TablesByQueryTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.folder = os.path.join(self.dir.name, "sweep")

    def tearDown(self):
        self.dir.cleanup()

    def test_tests_per_ray_of_each_query_type_and_strategy(self):
        write_sweep(self.folder, SPLIT + [VARIANT])
        r = tables(self.folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("## whitted: tests per ray by query type", r.stdout)
        self.assertIn("| scene / query | bvh | brute |", r.stdout)
        self.assertEqual(row(r.stdout, "balls-s1 / eye"), "| balls-s1 / eye | 3 · 5 · 2 | 0 · 0 · 3000 |")
        self.assertEqual(row(r.stdout, "balls-s1 / shadow"), "| balls-s1 / shadow | 1 · 2 · 0.5 |  |")

    def test_shards_on_several_cpu_models_are_flagged(self):
        write_sweep(self.folder, None)
        json_file = os.path.join(self.folder, "sweep.json")
        with open(json_file, "w") as f:
            json.dump({"context": {"shard_cpu_models": ["AMD EPYC"]}, "benchmarks": []}, f)
        self.assertNotIn("Mixed hardware", tables(self.folder).stdout)
        with open(json_file, "w") as f:
            json.dump({"context": {"shard_cpu_models": ["AMD EPYC", "Intel Xeon"]}, "benchmarks": []}, f)
        r = tables(self.folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("**Mixed hardware:** the shards ran on 2 CPU models (AMD EPYC; Intel Xeon)", r.stdout)

    def test_no_split_no_table(self):
        write_sweep(self.folder, None)
        r = tables(self.folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("by query type", r.stdout)

    def test_bad_row_names_file_and_line(self):
        write_sweep(self.folder, SPLIT[:1] + [("bvh", "shadow", {"node": "many"})])
        r = tables(self.folder)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("sweep.by_query.csv:3:", r.stderr)
        self.assertNotIn("Traceback", r.stderr)


if __name__ == "__main__":
    unittest.main()
