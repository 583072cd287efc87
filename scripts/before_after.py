#!/usr/bin/python3
"""What a change did to throughput: `scripts/before_after.py BEFORE [BEFORE...] --after AFTER
[AFTER...] [--against embree] [-o FILE]`.

BEFORE and AFTER are runs of one experiment (results folders or CSVs) made by the binaries
before and after a change, best alternated (before, after, before, ...) so that both sides
share the machine's slow spells. Within each run, every cell's throughput over the reference
strategy's (--against, default embree, which the change must not touch: reference time /
time, medians of the repetitions, same scene, workload and threads); then per cell the median
over the AFTER runs' ratios over the median over the BEFORE runs': >1 = the change made it
faster. A ratio to a reference taken within a run cancels the machine's speed of the moment,
which a plain before/after time quotient across runs would not. Geometric means per strategy
variant, workload and thread count, then per scene. Writes markdown."""

import argparse
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results_csv as rc  # noqa: E402


def ratios_to_reference(results, against):
    """(label, scene, workload, threads) -> reference time / time, for one run."""
    path, rows = rc.load(results)
    rows = [r for r in rc.ok(rows) if r["time_ms"]]
    is_ref = [r["strategy"] == against or rc.label(r) == against for r in rows]
    refs = {(r["scene"], r["workload"], r["threads"]): r["time_ms"] for r, ref in zip(rows, is_ref)
            if ref and (r["variant"] == "" or rc.label(r) == against)}
    if not refs:
        sys.exit(f"{path}: no timed cells of '{against}' (its default variant)")
    out = {}
    for r, ref in zip(rows, is_ref):
        key = (r["scene"], r["workload"], r["threads"])
        if not ref and key in refs:
            out[(rc.label(r),) + key] = refs[key] / r["time_ms"]
    return path, out


def median_over_runs(runs):
    cells = runs[0][1].keys()
    for path, run in runs[1:]:
        if run.keys() != cells:
            sys.exit(f"{path}: not the same cells as {runs[0][0]} (runs of one experiment?)")
    return {c: statistics.median(run[c] for _, run in runs) for c in cells}


def geomean(values):
    return math.exp(sum(math.log(v) for v in values) / len(values))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("before", nargs="+", help="runs of the binary before the change")
    ap.add_argument("--after", nargs="+", required=True, help="runs of the binary after it")
    ap.add_argument("--against", default="embree", help="reference strategy (default embree) or STRATEGY:VARIANT")
    ap.add_argument("-o", "--output", default="-", help="write here (default stdout)")
    args = ap.parse_args()
    before_runs = [ratios_to_reference(r, args.against) for r in args.before]
    after_runs = [ratios_to_reference(r, args.against) for r in args.after]
    before, after = median_over_runs(before_runs), median_over_runs(after_runs)
    if set(before) != set(after):
        sys.exit(f"{args.after[0]}: not the same cells as {args.before[0]}")
    change = {c: after[c] / before[c] for c in before}

    # In the experiment's order: the first run's cells, as its CSV lists them.
    order = list(before_runs[0][1])
    labels = list(dict.fromkeys(c[0] for c in order))
    columns = sorted(dict.fromkeys((c[2], c[3]) for c in order), key=lambda wt: wt[1])  # stable
    scenes = list(dict.fromkeys(c[1] for c in order))
    head = " | ".join(f"{w} t{int(t)}" for w, t in columns)
    lines = [f"# After over before ({len(args.before)} + {len(args.after)} runs, ratios to {args.against})", "",
             "Each cell: its throughput over the reference's within a run, the median over the after",
             "runs over the median over the before runs (>1 = faster after). Geometric means over scenes.", "",
             "| strategy | " + head + " |", "|---|" + "---|" * len(columns)]
    for lab in labels:
        cells = []
        for w, t in columns:
            vals = [change[c] for c in change if c[0] == lab and c[2] == w and c[3] == t]
            cells.append(f"{geomean(vals):.3f}" if vals else "")
        lines.append(f"| {lab} | " + " | ".join(cells) + " |")
    lines += ["", "| scene | strategy | " + head + " |", "|---|---|" + "---|" * len(columns)]
    for s in scenes:
        for lab in labels:
            cells = [f"{change[(lab, s, w, t)]:.3f}" if (lab, s, w, t) in change else "" for w, t in columns]
            lines.append(f"| {s} | {lab} | " + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n"
    if args.output == "-":
        sys.stdout.write(text)
    else:
        with open(args.output, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
