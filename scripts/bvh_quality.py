#!/usr/bin/python3
"""BVH quality metrics against measured time: `scripts/bvh_quality.py RESULTS [-o FILE]`.

For a sweep run with "quality": true (experiments/bvh.json), per scene, workload and tree kind
(bvh at each width, bvh-sphere) over the builders of that kind at one thread: the Pearson and
Spearman correlation of time per ray with each metric of the built tree (SAH cost, end-point
overlap, leaves, mean leaf size) and with SAH + w EPO, Aila, Karras and Laine's combination
(HPG 2013), w fitted to the highest mean Pearson correlation over every group. The fit is in
sample; the last column fits w on the other scenes only (leave one scene out), which is the
honest test of the claim that SAH + EPO predicts time better than SAH alone."""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results_csv as rc  # noqa: E402
from text_out import write_text  # noqa: E402

METRICS = ("sah_cost", "epo", "leaves", "mean_leaf_size")
WEIGHTS = [0.0] + [round(0.05 * 1.25 ** k, 4) for k in range(40)]  # 0, 0.05 ... ~290
MIN_POINTS = 4


def pearson(x, y):
    n = len(x)
    mx, my = sum(x) / n, sum(y) / n
    sx = math.sqrt(sum((a - mx) ** 2 for a in x))
    sy = math.sqrt(sum((b - my) ** 2 for b in y))
    if sx == 0 or sy == 0:
        return None
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / (sx * sy)


def ranks(v):
    order = sorted(range(len(v)), key=lambda i: v[i])
    r = [0.0] * len(v)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and v[order[j + 1]] == v[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2.0
        i = j + 1
    return r


def spearman(x, y):
    return pearson(ranks(x), ranks(y))


def groups_of(rows):
    """{(scene, workload, kind): [row, ...]} over the builders, one thread, metrics present."""
    out = {}
    for r in rows:
        if r["strategy"] not in ("bvh", "bvh-sphere") or r["threads"] != 1 or r["status"] != "ok":
            continue
        if r.get("epo") is None or r["time_ms"] is None or not r["rays"]:
            continue
        p = rc.parse_variant(r["variant"])
        kind = r["strategy"] if r["strategy"] == "bvh-sphere" else "bvh width " + p.get("width", "8")
        out.setdefault((r["scene"], r["workload"], kind), []).append(r)
    return {k: v for k, v in out.items() if len(v) >= MIN_POINTS}


def time_per_ray(r):
    return r["time_ms"] * 1e6 / r["rays"]


def combined(r, w):
    return r["sah_cost"] + w * r["epo"]


def mean_pearson(groups, w):
    vals = [pearson([combined(r, w) for r in g], [time_per_ray(r) for r in g]) for g in groups]
    vals = [v for v in vals if v is not None]
    return sum(vals) / len(vals) if vals else -2.0


def best_weight(groups):
    return max(WEIGHTS, key=lambda w: mean_pearson(groups, w))


def fmt(v):
    return "" if v is None else f"{v:.2f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("-o", "--out")
    a = ap.parse_args()
    _, rows = rc.load(a.results)
    groups = groups_of(rows)
    if not groups:
        sys.exit(f"{a.results}: no bvh cells with quality metrics (run the sweep with \"quality\": true)")
    w = best_weight(list(groups.values()))
    scenes = sorted({k[0] for k in groups})
    held_out = {s: best_weight([g for k, g in groups.items() if k[0] != s]) for s in scenes}

    lines = ["# BVH quality metrics against time per ray", "",
             f"From {os.path.basename(rc.csv_path(a.results))} (scripts/bvh_quality.py): per scene, workload and tree "
             f"kind, the correlation over its builders (at least {MIN_POINTS}) of time per ray at one "
             "thread with each metric of the built binary tree. `SAH+wEPO` uses the one weight that "
             f"gives the highest mean Pearson correlation over all {len(groups)} groups, w = {w:g} "
             "(in sample); `held out` fits w on the other scenes and correlates on this one. "
             "Pearson r / Spearman rho; time grows with a metric where they are positive.", ""]
    summary = {m: [] for m in METRICS + ("combined", "held_out")}
    header = "| scene | workload | kind | builders | " + " | ".join(METRICS) + \
             " | SAH+wEPO | held out (w) |"
    lines += [header, "|" + "---|" * (header.count("|") - 1)]
    for key in sorted(groups):
        g = groups[key]
        t = [time_per_ray(r) for r in g]
        cells = []
        for m in METRICS:
            x = [r[m] for r in g]
            p, s = pearson(x, t), spearman(x, t)
            summary[m].append(p)
            cells.append(f"{fmt(p)} / {fmt(s)}")
        for name, weight in (("combined", w), ("held_out", held_out[key[0]])):
            x = [combined(r, weight) for r in g]
            p, s = pearson(x, t), spearman(x, t)
            summary[name].append(p)
            cells.append(f"{fmt(p)} / {fmt(s)}" + (f" ({weight:g})" if name == "held_out" else ""))
        lines.append(f"| {key[0]} | {key[1]} | {key[2]} | {len(g)} | " + " | ".join(cells) + " |")

    def stats(v):
        v = sorted(x for x in v if x is not None)
        if not v:
            return "n/a"
        med = v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])
        return f"mean {sum(v) / len(v):.3f}, median {med:.3f}, lowest {v[0]:.2f}"

    lines += ["", "## Over all groups (Pearson r)", ""]
    for m in METRICS + ("combined", "held_out"):
        label = {"combined": f"SAH + {w:g} EPO (in sample)",
                 "held_out": "SAH + w EPO, w fitted on the other scenes"}.get(m, m)
        lines.append(f"* {label}: {stats(summary[m])}")
    better = sum(1 for a_, b_ in zip(summary["held_out"], summary["sah_cost"])
                 if a_ is not None and b_ is not None and a_ > b_ + 1e-9)
    worse = sum(1 for a_, b_ in zip(summary["held_out"], summary["sah_cost"])
                if a_ is not None and b_ is not None and a_ < b_ - 1e-9)
    lines.append(f"* held-out SAH + w EPO correlates better than SAH alone in {better} of "
                 f"{len(groups)} groups, worse in {worse}")
    write_text("\n".join(lines) + "\n", a.out)


if __name__ == "__main__":
    main()
