#!/usr/bin/python3
"""Throughput ratios against a reference strategy: `scripts/ratios.py RESULTS [RESULTS...]
[--against embree|STRATEGY:VARIANT] [--subset balls,rings,tree] [-o FILE]`.

For every variant of every other strategy, its throughput over each variant of the reference
strategy (reference time / time, medians of the repetitions, same scene, workload and threads:
>1 = faster than the reference), as geometric means per workload and thread count over every
scene and over the scenes whose family is in --subset, then per scene; and the build time over
the reference's (build_ms, wall clock, one build per strategy variant and scene). Given several
runs of one experiment, each cell's ratio is the median of its per-run ratios: a ratio is taken
within a run, where both sides ran minutes apart at most, never across runs. With --paired, a
run's ratio is instead the median over the sweep's rounds of the reference's time in round k over
the strategy's time in round k (read from the JSON beside each CSV): an interleaved sweep runs
round k of every strategy back to back, so each quotient shares one load window and a slow
spell moves both of its sides. Writes markdown."""

import argparse
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results_csv as rc  # noqa: E402


def geomean(values):
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else None


def fmt(x):
    return "" if x is None else f"{x:.2f}×"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="+", help="results/<experiment>/ or its CSV; several: runs of one experiment")
    ap.add_argument("--against", default="embree",
                    help="reference strategy (default embree), or one variant of a strategy by its "
                         "label (e.g. bvh:optimize=none), to compare variants of one strategy")
    ap.add_argument("--subset", default="", help="comma-separated scene families for a separate mean")
    ap.add_argument("--paired", action="store_true",
                    help="per run, the median over rounds of the per-round ratio (needs the JSON)")
    ap.add_argument("-o", "--output", default="-", help="write here (default stdout)")
    args = ap.parse_args()
    def is_ref(r):
        return r["strategy"] == args.against or rc.label(r) == args.against

    runs, rounds = [], []
    for results in args.results:
        path, rows = rc.load(results)
        rows = [r for r in rc.ok(rows) if r["time_ms"]]
        if not any(is_ref(r) for r in rows):
            sys.exit(f"{path}: no timed cells of '{args.against}'")
        runs.append(rows)
        rounds.append(rc.repetition_times(path) if args.paired else None)
    rows = runs[0]  # the first run names the variants, scenes and builds
    refs = [r for r in rows if is_ref(r)]
    ref_labels = rc.unique(rc.label(r) for r in refs)
    others = [r for r in rows if not is_ref(r)]
    labels = rc.unique(rc.label(r) for r in others)
    workloads = rc.unique(r["workload"] for r in rows)
    threads = rc.unique(r["threads"] for r in rows)
    subset = set(filter(None, args.subset.split(",")))

    # ratio[(label, ref label, scene, workload, threads)] = ref time / time, median over runs
    def run_ratio(ref_row, row, times):
        if times is None:
            return ref_row["time_ms"] / row["time_ms"]
        ref_k, k_times = times.get(ref_row["cell"], {}), times.get(row["cell"], {})
        shared = sorted(set(ref_k) & set(k_times))
        if not shared:
            sys.exit(f"no shared rounds for {row['cell']} and {ref_row['cell']} in the JSON")
        return statistics.median(ref_k[k] / k_times[k] for k in shared)

    per_run = {}
    for run, times in zip(runs, rounds):
        ref_row = {(rc.label(r), r["scene"], r["workload"], r["threads"]): r
                   for r in run if is_ref(r)}
        for r in run:
            if is_ref(r):
                continue
            for ref in ref_labels:
                ref_r = ref_row.get((ref, r["scene"], r["workload"], r["threads"]))
                if ref_r:
                    key = (rc.label(r), ref, r["scene"], r["workload"], r["threads"])
                    per_run.setdefault(key, []).append(run_ratio(ref_r, r, times))
    ratio = {k: statistics.median(v) for k, v in per_run.items()}
    family = {r["scene"]: r["family"] for r in rows}
    scenes = rc.unique(r["scene"] for r in sorted(rows, key=lambda r: (r["family"], r["size"] or 0)))

    def mean(label, ref, wl, th, keep):
        return geomean([ratio[k] for s in scenes if keep(s)
                        for k in [(label, ref, s, wl, th)] if k in ratio])

    cols = [(wl, th) for th in threads for wl in workloads]
    head = "| strategy | against | " + " | ".join(f"{wl} t{int(th)}" for wl, th in cols) + " |"
    rule = "|---|---|" + "---|" * len(cols)
    names = ", ".join(os.path.basename(os.path.normpath(p)) for p in args.results)
    md = [f"# Throughput over {args.against} ({names})", "",
          (f"Cells: the median over rounds of {args.against} variant's time / strategy's time in "
           "the same round, on the same rays (>1 = faster)" if args.paired else
           f"Cells: {args.against} variant's time / strategy's time on the same rays (medians of the "
           "repetitions; >1 = faster)") +
          (f", the median of {len(runs)} runs' ratios" if len(runs) > 1 else "") +
          ". Geometric means over scenes.", ""]
    groups = [("every scene", lambda s: True)]
    if subset:
        groups.append((", ".join(sorted(subset)) + " only",
                       lambda s: family.get(s) in subset))
    for title, keep in groups:
        n = sum(1 for s in scenes if keep(s))
        md += [f"## Geometric mean, {title} ({n} scenes)", "", head, rule]
        for label in labels:
            for ref in ref_labels:
                md.append(f"| {label} | {ref} | " +
                          " | ".join(fmt(mean(label, ref, wl, th, keep)) for wl, th in cols) + " |")
        md.append("")
    # (label, scene) -> build ms, the median over runs (every cell of a variant on a scene
    # shares one build per run)
    builds = {}
    for run in runs:
        seen = {}
        for r in run:
            if r["build_ms"]:
                seen.setdefault((rc.label(r), r["scene"]), r["build_ms"])
        for k, v in seen.items():
            builds.setdefault(k, []).append(v)
    build = {k: statistics.median(v) for k, v in builds.items()}
    md += [f"## Build time over {args.against}'s (wall clock; <1 = faster)", "",
           "| strategy | against | geometric mean | " + " | ".join(scenes) + " |",
           "|---|---|---|" + "---|" * len(scenes)]
    for label in labels:
        for ref in ref_labels:
            per = [build[(label, s)] / build[(ref, s)] if (label, s) in build and (ref, s) in build
                   else None for s in scenes]
            md.append(f"| {label} | {ref} | {fmt(geomean([x for x in per if x]))} | " +
                      " | ".join(fmt(x) for x in per) + " |")
    md.append("")
    for ref in ref_labels:
        md += [f"## Per scene, against {ref}", "",
               "| scene | strategy | " + " | ".join(f"{wl} t{int(th)}" for wl, th in cols) + " |",
               "|---|---|" + "---|" * len(cols)]
        for s in scenes:
            for label in labels:
                md.append(f"| {s} | {label} | " +
                          " | ".join(fmt(ratio.get((label, ref, s, wl, th))) for wl, th in cols) + " |")
        md.append("")
    text = "\n".join(md)
    if args.output == "-":
        print(text)
    else:
        with open(args.output, "w") as f:
            f.write(text)
        print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
