#!/usr/bin/python3
"""scripts/havran_table.py on a made-up sweep: every measure is a counter total over the cell's
ray count; N_TS is interior nodes for trees, cells for grids and both for the hybrid; a scheme
the sweep lacks keeps an empty column; the eye rays' table comes from the per-query counts; his
published values sit beside ours under his definition, with a note for what differs, a value of
another size or ray set goes to a line of its own, and a broken published file is a one-line
error naming the file."""

import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "havran_table.py")
COUNTERS = ["node", "leaf", "empty_leaf", "cell_step", "prim_triangle", "prim_sphere", "mailbox_skip"]
FIELDS = ["cell", "scene", "family", "size", "primitives", "strategy", "variant", "workload", "rays",
          "threads", "status", "bytes"] + COUNTERS
QUERY_FIELDS = ["cell", "scene", "size", "strategy", "variant", "workload", "threads", "query", "eye",
                "eye_hit", "shadow", "reflection", "refraction", "light_sample", "glossy", "diffuse",
                "shadow_segment", "bound_box", "bound_sphere", "prim_polygon", "prim_cone"] + COUNTERS
WORKLOAD = "spd-512x512"


def row(strategy, counts, rays=1000, threads=1, status="ok", bytes_=80000, variant="", family="balls"):
    return {"cell": f"{family}-s4/{strategy}/{WORKLOAD}/t{threads}", "scene": f"{family}-s4",
            "family": family, "size": 4, "primitives": 1000, "strategy": strategy, "variant": variant,
            "workload": WORKLOAD, "rays": rays, "threads": threads, "status": status,
            "bytes": bytes_, **{k: counts.get(k, 0) for k in COUNTERS}}


def made_up_rows():
    return [
        row("kdtree", {"node": 2000, "leaf": 700, "empty_leaf": 300, "prim_triangle": 3000,
                       "prim_sphere": 1000, "mailbox_skip": 500}),
        row("octree", {"node": 1500, "leaf": 900, "empty_leaf": 400, "prim_triangle": 6000}),
        row("grid", {"cell_step": 9000, "empty_leaf": 2000, "prim_triangle": 12000,
                     "mailbox_skip": 3000}, bytes_=20000),
        row("bvh", {"node": 3000, "leaf": 1000, "prim_triangle": 1500}),
        row("bvh", {"node": 99999, "prim_triangle": 99999}, threads=2),  # same cell, 2 threads
        row("brute", {"prim_triangle": 10 ** 6}),
        row("hybrid", {}, status="skipped"),
        row("hybrid", {"node": 1000, "cell_step": 5000, "prim_triangle": 2000}, family="gears"),
    ]


def query_row(strategy, query, counts):
    r = {k: 0 for k in QUERY_FIELDS}
    r.update({"cell": f"balls-s4/{strategy}/{WORKLOAD}/t1", "scene": "balls-s4", "size": 4,
              "strategy": strategy, "variant": "", "workload": WORKLOAD, "threads": 1,
              "query": query, **counts})
    return r


def made_up_queries():
    return [query_row("kdtree", "eye", {"eye": 400, "node": 1200, "leaf": 400, "prim_triangle": 800}),
            query_row("kdtree", "shadow", {"shadow": 600, "node": 800, "leaf": 300,
                                           "prim_triangle": 2200, "prim_sphere": 1000})]


def his(measure, value, **kw):
    v = {"scene": "balls", "size": 4, "strategy": "kdtree", "his_name": "KD", "measure": measure,
         "value": value, "where": "Table X, p. 1", "ray_set": "spd", "resolution": [512, 512],
         "mailbox": True, "n_ts": "interior"}
    v.update(kw)
    return v


def write_csv(path, fields, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fields)
        w.writeheader()
        w.writerows(rows)


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def tables(text):
    """{section heading: {measure: {column: cell text}}} of the report's first scene's tables,
    {"<heading> / <scene>": ...} of the others'."""
    out, heading, scene, columns = {}, None, None, None
    for line in text.splitlines():
        if line.startswith("## "):
            section, heading = line[3:], line[3:]
        elif line.startswith("### "):
            scene = line[4:].split(" (")[0]
            heading = section if scene == "balls-s4" else f"{section} / {scene}"
        elif line.startswith("| measure |"):
            columns = [c.strip() for c in line.strip("|").split("|")][1:]
            out[heading] = {}
        elif line.startswith("| ") and columns and not line.startswith("|---"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            out[heading][cells[0]] = dict(zip(columns, cells[1:]))
    return out


class HavranTableTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.folder = os.path.join(self.tmp.name, "sweep")
        os.mkdir(self.folder)
        write_csv(os.path.join(self.folder, "sweep.csv"), FIELDS, made_up_rows())
        self.published = os.path.join(self.tmp.name, "published.json")
        self.publish([])

    def tearDown(self):
        self.tmp.cleanup()

    def publish(self, values):
        with open(self.published, "w") as f:
            json.dump({"source": {"cite": "made-up thesis"}, "values": values}, f)

    def report(self):
        done = run(self.folder, "--published", self.published)
        self.assertEqual(done.returncode, 0, done.stderr)
        return done.stdout

    def every_ray(self):
        return tables(self.report())[f"{WORKLOAD}, every ray"]

    def test_measures_are_counter_totals_per_ray(self):
        t = self.every_ray()
        self.assertEqual(t["N_IT (primitive tests)"]["kdtree"], "4.00")    # (3000 + 1000) / 1000
        self.assertEqual(t["N_IT, no mailbox"]["kdtree"], "4.50")          # plus 500 skips
        self.assertEqual(t["N_IT, no mailbox"]["grid"], "15.0")
        self.assertEqual(t["N_LT (leaves)"]["kdtree"], "0.70")
        self.assertEqual(t["N_EL (empty leaves)"]["octree"], "0.40")
        self.assertEqual(t["memory, bytes per primitive"]["grid"], "20.0")  # 20000 B / 1000

    def test_traversal_steps_follow_the_family(self):
        t = self.every_ray()["N_TS (traversal steps)"]
        self.assertEqual(t["kdtree"], "2.00")  # interior nodes only, not the 0.7 leaves
        self.assertEqual(t["bvh"], "3.00")     # the 2-thread row of the same cell is not added
        self.assertEqual(t["grid"], "9.00")    # cells entered
        grid = self.every_ray()
        self.assertEqual(grid["N_LT (leaves)"]["grid"], "9.00")
        self.assertEqual(grid["N_EL (empty leaves)"]["grid"], "2.00")  # empty cells entered
        hybrid = tables(self.report())[f"{WORKLOAD}, every ray / gears-s4"]
        self.assertEqual(hybrid["N_TS (traversal steps)"]["hybrid"], "6.00")  # cells of both levels
        self.assertEqual(hybrid["N_LT (leaves)"]["hybrid"], "5.00")
        self.assertEqual(hybrid["N_IT (primitive tests)"]["kdtree"], "—")

    def test_missing_and_foreign_strategies(self):
        text = self.report()
        t = tables(text)[f"{WORKLOAD}, every ray"]
        self.assertEqual(t["N_IT (primitive tests)"]["hybrid"], "—")  # its only cell was skipped
        self.assertIn("No cell of hybrid ran on this scene.", text)
        self.assertNotIn("brute", t["N_IT (primitive tests)"])
        self.assertIn("Not in his set, left out: brute.", text)
        self.assertIn("None is transcribed yet", text)

    def test_eye_rays_alone_from_the_per_query_counts(self):
        self.assertNotIn(f"eye rays of {WORKLOAD}", tables(self.report()))
        write_csv(os.path.join(self.folder, "sweep.by_query.csv"), QUERY_FIELDS, made_up_queries())
        eye = tables(self.report())[f"eye rays of {WORKLOAD}"]
        self.assertEqual(eye["N_IT (primitive tests)"]["kdtree"], "2.00")  # 800 tests / 400 rays
        self.assertEqual(eye["N_TS (traversal steps)"]["kdtree"], "3.00")
        self.assertEqual(eye["memory, bytes per primitive"]["kdtree"], "80.0")

    def test_published_values_beside_ours_under_his_definition(self):
        self.publish([his("N_IT", 3.9, mailbox=False), his("N_TS", 2.5, n_ts="with_leaves"),
                      his("N_LT", 0.8)])
        text = self.report()
        t = tables(text)[f"{WORKLOAD}, every ray"]
        self.assertEqual(t["N_IT (primitive tests)"]["kdtree"],
                         "4.00 (H KD 3.90, ours under his definition 4.50)")
        self.assertEqual(t["N_TS (traversal steps)"]["kdtree"],
                         "2.00 (H KD 2.50, ours under his definition 2.70)")
        self.assertEqual(t["N_LT (leaves)"]["kdtree"], "0.70 (H KD 0.80)")
        self.assertEqual(t["N_LT (leaves)"]["octree"], "0.90")
        self.assertNotIn("## Notes", text)
        self.assertIn("* KD N_LT balls 4: 0.80, Table X, p. 1", text)

    def test_differences_get_a_note_and_mismatched_values_their_own_line(self):
        self.publish([his("N_IT", 3.9, mailbox=None, resolution=[256, 256]),
                      his("N_EL", 0.2, strategy="octree", his_name="O93", size=3),
                      his("N_LT", 1.1, ray_set="random")])
        text = self.report()
        t = tables(text)[f"{WORKLOAD}, every ray"]
        self.assertEqual(t["N_IT (primitive tests)"]["kdtree"], "4.00 (H KD 3.90[1][2])")
        self.assertEqual(t["N_EL (empty leaves)"]["octree"], "0.40")
        self.assertIn("1. His text does not state whether his N_IT counts with a mailbox", text)
        self.assertIn("2. His image is 256x256, ours 512x512", text)
        self.assertIn("His O93 N_EL on balls at size 3 (ours is size 4): 0.20 (Table X, p. 1).", text)
        self.assertIn("is for the ray set 'random', which no table here has: 1.10", text)

    def test_values_without_a_figure_or_a_cell_of_ours_are_still_shown(self):
        self.publish([his("N_EL", 0.3, strategy="grid", his_name="UG"),
                      his("N_IT", 2.2, scene="gears", his_name="KD")])
        text = self.report()
        t = tables(text)[f"{WORKLOAD}, every ray"]
        self.assertEqual(t["N_EL (empty leaves)"]["grid"], "2.00 (H UG 0.30)")
        self.assertIn("His KD N_IT: 2.20 (Table X, p. 1), with no cell of kdtree here", text)

    def test_a_value_for_eye_rays_sits_in_the_eye_rays_table_only(self):
        write_csv(os.path.join(self.folder, "sweep.by_query.csv"), QUERY_FIELDS, made_up_queries())
        self.publish([his("N_LT", 0.9, ray_set="eye")])
        t = tables(self.report())
        self.assertEqual(t[f"eye rays of {WORKLOAD}"]["N_LT (leaves)"]["kdtree"], "1.00 (H KD 0.90)")
        self.assertEqual(t[f"{WORKLOAD}, every ray"]["N_LT (leaves)"]["kdtree"], "0.70")

    def test_a_mailboxed_value_against_a_cell_without_skips_is_noted(self):
        self.publish([his("N_IT", 5.5, strategy="octree", his_name="O93")])
        t = tables(self.report())[f"{WORKLOAD}, every ray"]
        self.assertEqual(t["N_IT (primitive tests)"]["octree"], "6.00 (H O93 5.50[1])")

    def test_a_broken_published_file_is_a_one_line_error(self):
        bad = his("N_IT", 3.9)
        del bad["where"]
        self.publish([bad])
        done = run(self.folder, "--published", self.published)
        self.assertNotEqual(done.returncode, 0)
        self.assertEqual(done.stderr.strip(), f"{self.published}: values[0] lacks where")
        self.publish([his("N_XY", 1.0)])
        done = run(self.folder, "--published", self.published)
        self.assertIn("measure 'N_XY' is not one of", done.stderr)
        self.assertEqual(len(done.stderr.strip().splitlines()), 1)

    def test_the_shipped_published_file_loads(self):
        done = run(self.folder, "-o", os.path.join(self.tmp.name, "out.md"))
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(self.tmp.name, "out.md")) as f:
            self.assertIn("# Havran's measures", f.read())


if __name__ == "__main__":
    unittest.main()
