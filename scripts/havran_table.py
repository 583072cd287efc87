#!/usr/bin/python3
"""Havran's measures of a sweep: per scene, for the kd-tree, octree, grid, hybrid and bvh, the
primitive tests (N_IT), traversal steps (N_TS), leaves (N_LT) and empty leaves (N_EL) per ray and
the memory per primitive, with Havran's published values beside ours where they are known.

    scripts/havran_table.py results/spd [-o README.md] [--published FILE]

One table per scene and ray set, the measures as rows and the schemes as columns. The ray sets
are each workload's rays, and, where the sweep wrote per-query counts (<name>.by_query.csv), its
eye rays alone. Every figure is a counter's total over the cell's rays divided by the cell's ray
count. Which counters make N_TS, N_LT and N_EL depends on the scheme's family (FAMILIES below);
N_IT counts the exact primitive tests made, so a mailbox's skips are not in it, and the row
"N_IT, no mailbox" adds them back: the tests the same walk makes without a mailbox.

Published values come from FILE (default scripts/havran_published.json): a JSON object whose
"values" list holds one object per value, with the keys
    scene, size      the SPD scene and its size parameter ("balls", 4)
    strategy         our column it belongs to ("kdtree", "octree:traversal=point")
    his_name         his name of the scheme ("KD")
    measure          N_IT, N_TS, N_LT, N_EL, bytes_per_primitive
    value            the number
    where            the table and page it was read from
    ray_set          "eye" (primary rays only) or a workload kind of ours ("spd")
    resolution       [width, height] of his image, or null
    mailbox          whether his N_IT counts with a mailbox: true, false or null (not stated)
    n_ts             what his N_TS counts: "interior" (interior nodes or cells), "with_leaves"
                     (leaves too) or null (not stated)
A value is shown beside ours where scene, size and ray set match, with our figure taken under
his definition where our counters allow it (his N_IT without a mailbox against ours plus the
skips; his N_TS with leaves against ours plus the leaves) and a footnote for each difference
they cannot remove. A value for another size or a ray set no table has is listed in a footnote.
"""

import argparse
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results_csv as rc  # noqa: E402
from text_out import write_text  # noqa: E402

PUBLISHED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "havran_published.json")

# The schemes of his comparison that cullbench has, as columns in this order; a sweep without
# one of them still shows its column, empty, so that a missing strategy is seen.
EXPECTED = ("kdtree", "octree", "grid", "hybrid", "bvh")

# Per family, the counters each measure sums. A tree's traversal step is an interior node
# visited, a grid's a cell entered; a hybrid's steps are the cells entered at every level (a
# cell holding a subgrid counts as `node`). A grid cell is its leaf. None: not counted.
FAMILIES = {
    "tree": {"N_TS": ("node",), "N_TS_with_leaves": ("node", "leaf"), "N_LT": ("leaf",),
             "N_EL": ("empty_leaf",)},
    "bvh": {"N_TS": ("node",), "N_TS_with_leaves": ("node", "leaf"), "N_LT": ("leaf",),
            "N_EL": ("empty_leaf",)},
    "grid": {"N_TS": ("cell_step",), "N_TS_with_leaves": ("cell_step",), "N_LT": ("cell_step",),
             "N_EL": ("empty_leaf",)},
    "hybrid": {"N_TS": ("node", "cell_step"), "N_TS_with_leaves": ("node", "cell_step"),
               "N_LT": ("cell_step",), "N_EL": ("empty_leaf",)},
}
FAMILY_NOTES = {
    "tree": "N_TS = `node` (interior nodes visited); N_LT = `leaf`; N_EL = `empty_leaf`",
    "bvh": "N_TS = `node` (interior nodes visited); N_LT = `leaf`; a BVH has no empty leaf, "
           "so N_EL reads 0; its box tests (`bound_box`) are not in N_TS",
    "grid": "N_TS = N_LT = `cell_step` (cells entered); N_EL = `empty_leaf` (empty cells "
            "entered)",
    "hybrid": "N_TS = `node` + `cell_step` (cells entered at every level, a subgrid's cell "
              "as `node`); N_LT = `cell_step`; N_EL = `empty_leaf` (empty cells entered)",
}
MEMBERS = {"tree": "kdtree, octree", "bvh": "bvh, bvh-*", "grid": "grid", "hybrid": "hybrid"}
PRIM_COUNTERS = rc.PRIM_COUNTERS
ROWS = (("N_IT", "N_IT (primitive tests)"), ("N_IT_no_mailbox", "N_IT, no mailbox"),
        ("N_TS", "N_TS (traversal steps)"), ("N_LT", "N_LT (leaves)"),
        ("N_EL", "N_EL (empty leaves)"), ("bytes_per_primitive", "memory, bytes per primitive"))
PUBLISHED_MEASURES = ("N_IT", "N_TS", "N_LT", "N_EL", "bytes_per_primitive")
VALUE_KEYS = ("scene", "size", "strategy", "his_name", "measure", "value", "where", "ray_set",
              "resolution", "mailbox", "n_ts")


def family_of(strategy):
    """The family whose counters define the strategy's measures, or None (not in his set)."""
    if strategy in ("kdtree", "octree"):
        return "tree"
    if strategy == "bvh" or strategy.startswith("bvh-"):
        return "bvh"
    return strategy if strategy in ("grid", "hybrid") else None


def count(row, name):
    v = row.get(name)
    return float(v) if v not in (None, "") else 0.0


def measures(counts, rays, family, bytes_=None, primitives=None):
    """Havran's measures of one cell from its counter totals COUNTS over RAYS rays."""
    if not rays:
        return {}
    spec = FAMILIES[family]
    per_ray = lambda names: sum(count(counts, k) for k in names) / rays  # noqa: E731
    prims = per_ray(PRIM_COUNTERS)
    out = {"N_IT": prims, "N_IT_no_mailbox": prims + per_ray(("mailbox_skip",)),
           "mailbox_skip": per_ray(("mailbox_skip",)),
           "N_TS": per_ray(spec["N_TS"]), "N_TS_with_leaves": per_ray(spec["N_TS_with_leaves"]),
           "N_LT": per_ray(spec["N_LT"]),
           "N_EL": per_ray(spec["N_EL"]) if spec["N_EL"] else None}
    if bytes_ and primitives:
        out["bytes_per_primitive"] = bytes_ / primitives
    return out


def ray_set_of(workload):
    """(kind, [width, height] or None) of a workload name such as spd-512x512 or eye-256x256."""
    kind = workload.split("-")[0]
    m = re.search(r"(\d+)x(\d+)", workload)
    return kind, ([int(m.group(1)), int(m.group(2))] if m else None)


class Cell:
    """One scheme on one scene and ray set: its row in the sweep, its rays and its measures."""

    def __init__(self, row, label, rays, values):
        self.row, self.label, self.rays, self.values = row, label, rays, values
        self.strategy = row["strategy"]


def main_cells(rows):
    """(cells of the workloads' rays keyed (workload, scene, label), the strategies left out)."""
    cells, left_out = {}, set()
    for r in rc.ok(rows):
        family = family_of(r["strategy"])
        if family is None:
            left_out.add(r["strategy"])
            continue
        key = (r["workload"], r["scene"], rc.label(r))
        if key in cells or not r["rays"]:
            continue  # another thread count of the same cell: the counts do not change
        cells[key] = Cell(r, key[2], r["rays"], measures(r, r["rays"], family, r["bytes"], r["primitives"]))
    return cells, sorted(left_out)


def eye_cells(csv_file, main):
    """Cells of the eye rays alone, from the per-query counts beside CSV_FILE ({} without)."""
    by_cell = {c.row["cell"]: c for c in main.values()}
    cells = {}
    for q in rc.load_by_query(csv_file):
        base = by_cell.get(q["cell"])
        if q["query"] != "eye" or base is None or not q["rays"]:
            continue
        r = base.row
        if ray_set_of(r["workload"])[0] == "eye":
            continue  # the workload's own table is this one
        values = measures(q, q["rays"], family_of(r["strategy"]), r["bytes"], r["primitives"])
        cells[("eye:" + r["workload"], r["scene"], base.label)] = Cell(r, base.label, q["rays"], values)
    return cells


def load_published(path):
    """The published values of PATH, each checked for the keys the pairing needs."""
    try:
        with open(path) as f:
            data = json.load(f)
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")
    except ValueError as e:
        sys.exit(f"{path}: not JSON ({e})")
    values = data.get("values") if isinstance(data, dict) else None
    if not isinstance(values, list):
        sys.exit(f"{path}: expected an object with a list \"values\"")
    for n, v in enumerate(values):
        missing = [k for k in VALUE_KEYS if not isinstance(v, dict) or k not in v]
        if missing:
            sys.exit(f"{path}: values[{n}] lacks {', '.join(missing)}")
        if v["measure"] not in PUBLISHED_MEASURES:
            sys.exit(f"{path}: values[{n}]: measure '{v['measure']}' is not one of "
                     f"{', '.join(PUBLISHED_MEASURES)}")
        if not isinstance(v["value"], (int, float)) or not isinstance(v["size"], int):
            sys.exit(f"{path}: values[{n}]: value or size is not a number")
        if not (v["mailbox"] is None or isinstance(v["mailbox"], bool)):
            sys.exit(f"{path}: values[{n}]: mailbox is not true, false or null")
        res = v["resolution"]
        if res is not None and not (isinstance(res, list) and len(res) == 2):
            sys.exit(f"{path}: values[{n}]: resolution is not [width, height] or null")
        if v["n_ts"] not in (None, "interior", "with_leaves"):
            sys.exit(f"{path}: values[{n}]: n_ts '{v['n_ts']}' is not interior, with_leaves or null")
    return data, values


class Notes:
    """Numbered footnotes, one number per distinct text."""

    def __init__(self):
        self.texts = []

    def mark(self, text):
        if text not in self.texts:
            self.texts.append(text)
        return f"[{self.texts.index(text) + 1}]"

    def lines(self):
        return [f"{n}. {t}" for n, t in enumerate(self.texts, start=1)]


def ours_under_his(cell, his, notes):
    """Our figure for HIS value's measure under his definition, and the marks of what differs."""
    v, measure, marks = cell.values, his["measure"], []
    if measure == "N_IT":
        if his["mailbox"] is False:
            return v["N_IT_no_mailbox"], marks
        if his["mailbox"] is None:
            marks.append(notes.mark("His text does not state whether his N_IT counts with a "
                                    "mailbox; ours is the mailboxed count."))
        elif v["mailbox_skip"] == 0 and family_of(cell.strategy) != "bvh":
            marks.append(notes.mark("His N_IT counts with a mailbox; our cell skipped no test by "
                                    "mailbox (it ran without one, or never met a primitive twice)."))
        return v["N_IT"], marks
    if measure == "N_TS":
        if his["n_ts"] is None:
            marks.append(notes.mark("His text does not state whether his N_TS counts the leaves; "
                                    "ours counts interior nodes (cells for a grid)."))
        elif his["n_ts"] == "with_leaves":
            return v["N_TS_with_leaves"], marks
    return v.get(measure), marks


def pair(cell, resolution, his_values, notes):
    """The text of each measure's published value beside CELL's: {measure: ' (H v[n])'}."""
    out = {}
    for his in his_values:
        ours, marks = ours_under_his(cell, his, notes)
        if his["resolution"] and resolution and list(his["resolution"]) != resolution:
            marks.append(notes.mark(f"His image is {his['resolution'][0]}x{his['resolution'][1]}, "
                                    f"ours {resolution[0]}x{resolution[1]}: per-ray averages over "
                                    "another sampling of the same view."))
        mine = fmt(ours) if ours != cell.values.get(his["measure"]) else None
        text = f"H {his['his_name']} {fmt(his['value'])}" + "".join(marks)
        if mine:
            text += f", ours under his definition {mine}"
        out.setdefault(his["measure"], []).append(text)
    return {m: " (" + "; ".join(t) + ")" for m, t in out.items()}


def fmt(v):
    if v is None:
        return "n/c"
    if v >= 100:
        return f"{v:.0f}"
    return f"{v:.1f}" if v >= 10 else f"{v:.2f}"


def scene_table(cells, columns, his_by_column, resolution, notes):
    head = ["| measure | " + " | ".join(columns) + " |", "|---" * (len(columns) + 1) + "|"]
    paired = {c: pair(cells[c], resolution, his_by_column.get(c, []), notes)
              for c in columns if c in cells}
    lines = []
    for key, name in ROWS:
        row = []
        for c in columns:
            if c not in cells:
                row.append("—")
                continue
            row.append(fmt(cells[c].values.get(key)) + paired[c].get(key, ""))
        lines.append(f"| {name} | " + " | ".join(row) + " |")
    return head + lines


def published_for(values, family, size, ray_kind):
    """HIS values for a scene: (those of this size and ray set by column, those of other sizes)."""
    by_column, other_sizes = {}, []
    for v in values:
        if v["scene"] != family:
            continue
        if v["ray_set"] != ray_kind:
            continue
        if v["size"] != size:
            other_sizes.append(v)
        else:
            by_column.setdefault(v["strategy"], []).append(v)
    return by_column, other_sizes


def ray_set_title(title):
    """(heading, ray-set kind, resolution) of a section: a workload, or "eye:" and a workload."""
    eye_only = title.startswith("eye:")
    workload = title[len("eye:"):] if eye_only else title
    kind, resolution = ray_set_of(workload)
    if eye_only:
        return f"eye rays of {workload}", "eye", resolution
    return f"{workload}, every ray", kind, resolution


def section(title, cells, values, notes):
    """The tables of one ray set: one per scene, in the order of the SPD family and size."""
    heading, kind, resolution = ray_set_title(title)
    out = [f"## {heading}", ""]
    scenes = rc.unique((c.row["family"], c.row["size"] or 0, c.row["scene"]) for c in cells)
    for family, size, scene in sorted(scenes):
        mine = {c.label: c for c in cells if c.row["scene"] == scene}
        columns = list(EXPECTED) + sorted(set(mine) - set(EXPECTED))
        rays = sorted({c.rays for c in mine.values()})
        traced = f"{rays[0]:.0f} rays" if len(rays) == 1 else f"{rays[0]:.0f} to {rays[-1]:.0f} rays"
        primitives = next(iter(mine.values())).row["primitives"]
        his, other_sizes = published_for(values, family, int(size), kind)
        out += [f"### {scene} ({primitives:.0f} primitives, {traced})", ""]
        out += scene_table(mine, columns, his, resolution, notes)
        out.append("")
        missing = [c for c in EXPECTED if c not in mine]
        if missing:
            out += [f"No cell of {', '.join(missing)} ran on this scene.", ""]
        for v in other_sizes:
            out += [f"His {v['his_name']} {v['measure']} on {family} at size {v['size']} "
                    f"(ours is size {size:.0f}): {fmt(v['value'])} ({v['where']}).", ""]
        for column in sorted(set(his) - set(mine)):
            out += [f"His {v['his_name']} {v['measure']}: {fmt(v['value'])} ({v['where']}), with "
                    f"no cell of {column} here to set it beside." for v in his[column]] + [""]
    return out, kind


def report(path, rows, values, data):
    cells, left_out = main_cells(rows)
    cells.update(eye_cells(path, cells))
    notes = Notes()
    source = data.get("source", {})
    md = ["# Havran's measures", "",
          f"From {path} (scripts/havran_table.py). Per scene, the schemes as columns and the "
          "measures as rows, every figure per ray: N_IT exact primitive tests, N_TS traversal "
          "steps, N_LT leaves visited, N_EL empty leaves visited, and the memory of the "
          "structure per primitive. \"H\" marks his published value beside ours.", "",
          "What the counters mean per family:", ""]
    md += [f"* {f} ({MEMBERS[f]}): {FAMILY_NOTES[f]}" for f in FAMILIES]
    md += ["* N_IT counts the tests made; a mailbox's skips (`mailbox_skip`) are added in "
           "\"N_IT, no mailbox\", which is what the same walk tests without one.",
           "* The sweep's own `steps_per_ray` column is `node` + `leaf` + `cell_step`: it counts a "
           "tree's leaves as steps, N_TS here does not (N_LT has them).", ""]
    if left_out:
        md += [f"Not in his set, left out: {', '.join(left_out)}.", ""]
    md += [f"Published values: {len(values)} from {source.get('cite', 'the published file')}."
           + ("" if values else " None is transcribed yet, so no \"H\" value appears."), ""]
    kinds = set()
    for title in rc.unique(k[0] for k in cells):
        lines, kind = section(title, [c for k, c in cells.items() if k[0] == title], values, notes)
        md += lines
        kinds.add(kind)
    for v in values:
        if v["ray_set"] not in kinds:
            md += [f"His {v['his_name']} {v['measure']} on {v['scene']} {v['size']} is for the "
                   f"ray set '{v['ray_set']}', which no table here has: {fmt(v['value'])} "
                   f"({v['where']}).", ""]
    if notes.texts:
        md += ["## Notes", ""] + notes.lines() + [""]
    if values:
        md += ["## Where the published values come from", ""]
        md += [f"* {v['his_name']} {v['measure']} {v['scene']} {v['size']}: {fmt(v['value'])}, "
               f"{v['where']}" for v in values]
        md.append("")
    return "\n".join(md)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="a sweep's folder or CSV")
    ap.add_argument("-o", "--out", help="write the table here (default: standard output)")
    ap.add_argument("--published", default=PUBLISHED, help="his values (default %(default)s)")
    args = ap.parse_args()
    path, rows = rc.load(args.results)
    if not rc.ok(rows):
        sys.exit(f"{path}: no cell ran")
    data, values = load_published(args.published)
    write_text(report(path, rows, values, data), args.out)


if __name__ == "__main__":
    main()
