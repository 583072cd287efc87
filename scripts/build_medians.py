#!/usr/bin/env python3
"""Build time of bvh over Embree at the matching quality, from sweep CSVs (any number of runs).

    scripts/build_medians.py RUN1/build_time.csv RUN2/build_time.csv ...

Per scene, the median build_ms of each strategy over every row of every run (the seed and
packet parameters, which do not change a build, are dropped from the label, so their variants
count as more builds), then the ratio of medians and its geometric mean over the scenes: binned
SAH over Embree medium, sbvh (each of its variants) over Embree high."""
import collections
import csv
import math
import re
import statistics
import sys

NEUTRAL = ("seed=", "packet=")
# Each bvh builder against Embree at the matching quality: every variant of it (sbvh's guard
# settings, for one) is paired with the same Embree configuration.
REFERENCE = {"sah-binned": "embree:", "sbvh": "embree:quality=high"}


def top_level(variant):
    """A variant's top-level `key=value` parts: commas inside a nested builder's parentheses
    (builder=sbvh(min_leaf_size=4,max_duplication=2)) do not split."""
    parts, depth, start = [], 0, 0
    for i, c in enumerate(variant + ","):
        depth += (c == "(") - (c == ")")
        if c == "," and depth == 0:
            parts.append(variant[start:i])
            start = i + 1
    return [p for p in parts if p]


def label(row):
    kept = [x for x in top_level(row["variant"]) if not x.startswith(NEUTRAL)]
    return row["strategy"] + ":" + ",".join(kept)


def builder_of(label_text):
    """The bvh builder a label names (`builder=sbvh` or `builder=sbvh(...)`), or None."""
    m = re.match(r"bvh:(?:.*,)?builder=([a-z-]+)(?:\(|,|$)", label_text)
    return m.group(1) if m else None


def main(paths):
    builds = collections.defaultdict(list)
    for path in paths:
        for row in csv.DictReader(open(path)):
            if row["build_ms"]:
                builds[(row["scene"], label(row))].append(float(row["build_ms"]))
    median = {k: statistics.median(v) for k, v in builds.items()}
    scenes = sorted({scene for scene, _ in median})
    pairs = sorted({(ours, REFERENCE[builder_of(ours)]) for _, ours in median
                    if builder_of(ours) in REFERENCE})
    printed = 0
    for ours, ref in pairs:
        ratios, cells = [], []
        for s in scenes:
            if (s, ours) in median and (s, ref) in median:
                r = median[(s, ours)] / median[(s, ref)]
                ratios.append(r)
                cells.append(f"{s} {median[(s, ours)]:.1f}/{median[(s, ref)]:.1f} ms = {r:.2f}x")
        if ratios:
            g = math.exp(sum(map(math.log, ratios)) / len(ratios))
            print(f"{ours} over {ref}: geometric mean {g:.2f}x over {len(ratios)} scenes, "
                  f"{len(builds[(scenes[0], ours)])} builds each")
            print("    " + "; ".join(cells))
            printed += 1
    if not printed:
        sys.exit(f"{paths[0]}: no bvh builder of {sorted(REFERENCE)} beside its Embree reference")


if __name__ == "__main__":
    main(sys.argv[1:])
