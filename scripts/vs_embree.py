#!/usr/bin/python3
"""Configurations against Embree from a sweep's CSV: `scripts/vs_embree.py RESULTS [-o FILE]`.

For experiments whose baseline is `embree` (experiments/bvh.json, experiments/ahead.json):
* throughput relative to Embree in the same run, per workload and thread count: one row per
  configuration, one column per scene, and the geometric mean over the scenes Embree ran on;
* per builder (binary box BVHs): SAH cost of the built tree and build time, with the expected
  order sweep <= binned <= median checked scene by scene (exceptions are listed, not hidden);
* work per ray (eye rays, 1 thread): bound tests, node visits and primitive tests.
Every figure comes from the CSV; nothing is typed in by hand."""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results_csv as rc  # noqa: E402


def geomean(xs):
    xs = [x for x in xs if x]
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else None


def fmt(x, digits=2):
    return "" if x is None else f"{x:.{digits}f}"


def by_key(rows, *keys):
    return {tuple(r[k] for k in keys): r for r in rows}


def throughput_tables(rows, scenes):
    out = []
    for workload in rc.unique(r["workload"] for r in rows):
        for threads in sorted(rc.unique(r["threads"] for r in rows)):
            cells = [r for r in rows if r["workload"] == workload and r["threads"] == threads]
            embree = {r["scene"]: r for r in cells if rc.label(r) == "embree"}
            if not embree:
                continue
            configs = [c for c in rc.unique(rc.label(r) for r in cells) if c != "embree"]
            index = by_key(cells, "scene", "strategy", "variant")
            table = []
            for c in configs:
                strategy, _, variant = c.partition(":")
                ratios = [index.get((s, strategy, variant), {}).get("speedup_baseline") for s in scenes]
                mean = geomean([x for s, x in zip(scenes, ratios) if s in embree])
                table.append((mean or 0, c, ratios, mean))
            table.sort(key=lambda t: -t[0])
            out.append(f"### {workload}, {int(threads)} thread{'s' if threads > 1 else ''}: throughput / Embree\n")
            out.append("| configuration | " + " | ".join(scenes) + " | geomean |")
            out.append("|---|" + "---|" * (len(scenes) + 1))
            mrays = " | ".join(fmt(embree[s]["mrays_per_s"]) if s in embree else "" for s in scenes)
            out.append(f"| embree (Mrays/s) | {mrays} | |")
            for _, c, ratios, mean in table:
                out.append(f"| {c} | " + " | ".join(fmt(x) for x in ratios) + f" | **{fmt(mean)}** |")
            out.append("")
    return out


def builder_tables(rows, scenes):
    """Binary box BVHs (width 2 or default), one per builder: SAH cost and build ms."""
    out = []
    eye = [r for r in rows if r["strategy"] in ("bvh", "bvh-sphere") and r["threads"] == 1
           and r["workload"].startswith("eye")]
    builders = {}
    for r in eye:
        params = rc.parse_variant(r["variant"])
        if params.get("width", "2") != "2":
            continue
        builders.setdefault((r["strategy"], params.get("builder", "sah-binned")), {})[r["scene"]] = r
    if not builders:
        return out
    embree = {r["scene"]: r for r in rows if rc.label(r) == "embree" and r["threads"] == 1}
    out.append("### SAH cost of the built tree (traversal and intersection cost 1), binary nodes\n")
    out.append("| builder | " + " | ".join(scenes) + " |")
    out.append("|---|" + "---|" * len(scenes))
    for (strategy, builder), per_scene in sorted(builders.items()):
        cost = [per_scene.get(s, {}).get("sah_cost") for s in scenes]
        out.append(f"| {strategy} {builder} | " + " | ".join(fmt(x, 1) for x in cost) + " |")
    exceptions = []
    boxes = {b: v for (s, b), v in builders.items() if s == "bvh"}
    for worse, better in (("sah-binned", "sah-sweep"), ("median", "sah-binned")):
        for s in scenes:
            w = boxes.get(worse, {}).get(s, {}).get("sah_cost")
            b = boxes.get(better, {}).get(s, {}).get("sah_cost")
            if w is not None and b is not None and b > w:
                exceptions.append(f"{s}: {better} {b:.2f} > {worse} {w:.2f}")
    out.append("")
    out.append("Expected order sweep <= binned <= median; exceptions: " +
               ("; ".join(exceptions) if exceptions else "none") + ".\n")
    out.append("### Build time, ms (one thread's cell; Embree's in the same run)\n")
    out.append("| builder | " + " | ".join(scenes) + " |")
    out.append("|---|" + "---|" * len(scenes))
    out.append("| embree | " + " | ".join(fmt(embree.get(s, {}).get("build_ms"), 1) for s in scenes) + " |")
    for (strategy, builder), per_scene in sorted(builders.items()):
        out.append(f"| {strategy} {builder} | " +
                   " | ".join(fmt(per_scene.get(s, {}).get("build_ms"), 1) for s in scenes) + " |")
    out.append("")
    return out


def work_per_ray(rows, scenes):
    out = []
    for workload in rc.unique(r["workload"] for r in rows):
        cells = [r for r in rows if r["workload"] == workload and r["threads"] == 1 and r["prim_tests_per_ray"]]
        if not cells:
            continue
        out.append(f"### {workload}: bound tests / node visits / primitive tests per ray\n")
        out.append("| configuration | " + " | ".join(scenes) + " |")
        out.append("|---|" + "---|" * len(scenes))
        index = by_key(cells, "scene", "strategy", "variant")
        for c in rc.unique(rc.label(r) for r in cells):
            strategy, _, variant = c.partition(":")
            parts = []
            for s in scenes:
                r = index.get((s, strategy, variant))
                if r is None:
                    parts.append("")
                    continue
                nodes = r["node"] / r["rays"] if r.get("node") not in (None, "") else None
                parts.append(f"{r['bound_tests_per_ray']:.1f} / {nodes:.1f} / {r['prim_tests_per_ray']:.2f}"
                             if nodes is not None else "")
            out.append(f"| {c} | " + " | ".join(parts) + " |")
        out.append("")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", help="results/<experiment>/ or its CSV")
    ap.add_argument("-o", "--output", help="write here instead of stdout")
    a = ap.parse_args()
    path, rows = rc.load(a.results)
    for r in rows:
        r["node"] = rc.as_number(r.get("node", "")) if r.get("node") else None
    rows = rc.ok(rows)
    scenes = rc.unique(r["scene"] for r in rows)
    text = [f"# Against Embree: {os.path.basename(path)}\n",
            "Generated by `scripts/vs_embree.py` from the CSV. Ratios are throughput over Embree's "
            "in the same run (> 1: faster than Embree); medians of the experiment's repetitions.\n"]
    text += throughput_tables(rows, scenes) + builder_tables(rows, scenes) + work_per_ray(rows, scenes)
    doc = "\n".join(text) + "\n"
    if a.output:
        with open(a.output, "w") as f:
            f.write(doc)
        print(f"wrote {a.output}", file=sys.stderr)
    else:
        sys.stdout.write(doc)


if __name__ == "__main__":
    main()
