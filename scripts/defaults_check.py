#!/usr/bin/python3
"""Are the defaults the best configuration measured? Reads a parameter sweep (results/params) and
the registry's defaults (`cullbench accels --json`) and ranks, per strategy, every variant the
sweep ran by its geometric-mean slowdown over the fastest variant of the same strategy on each
scene and workload.

    scripts/defaults_check.py results/params [--accels accels.json] [-o report.md]

A variant is the default when each parameter it names has the registry's default value (a
nested builder object counts as the default only when written without parameters). A variant
is ranked only over the rows where it ran; the report says how many."""

import argparse
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results_csv as rc  # noqa: E402
from text_out import write_text  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def load_defaults(path):
    """strategy -> {parameter: default}, from a file or from the built binary."""
    if path:
        with open(path) as f:
            entries = json.load(f)
    else:
        binary = os.path.join(ROOT, "build/release/cullbench")
        done = subprocess.run([binary, "accels", "--json"], capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"{binary} accels --json: {done.stderr.strip() or 'failed'}")
        entries = json.loads(done.stdout)
    return {e["name"]: {p["name"]: p.get("default") for p in e["params"]} for e in entries}


def same_value(text, default):
    if isinstance(default, bool):
        return text == ("true" if default else "false")
    if isinstance(default, (int, float)):
        x = rc.as_number(text)
        return x is not None and x == float(default)
    return text == str(default)


def is_default(variant, defaults):
    given = rc.parse_variant(variant)
    return all(k in defaults and same_value(v, defaults[k]) for k, v in given.items())


def geomean(values):
    return math.exp(sum(math.log(v) for v in values) / len(values))


def rank(rows):
    """variant -> (geometric-mean slowdown over the fastest per row, rows ran, worst row)."""
    by_row = {}
    for r in rows:
        by_row.setdefault((r["scene"], r["workload"]), {})[r["variant"]] = rc.time_per_ray_ns(r)
    slow = {}
    for row, times in by_row.items():
        fastest = min(times.values())
        for variant, t in times.items():
            slow.setdefault(variant, []).append((t / fastest, row))
    return {v: (geomean([s for s, _ in xs]), len(xs), max(xs)) for v, xs in slow.items()}


def report(path, rows, defaults, threads):
    out = ["# Are the defaults the fastest configuration measured?", "",
           f"From {os.path.basename(path)} at {threads:g} thread(s): each variant's slowdown over "
           "the fastest variant of its strategy on the same scene and workload, as a geometric "
           "mean over the rows where it ran (1.00x: fastest everywhere). scripts/defaults_check.py.",
           "", "| strategy | default | its slowdown | rank | best measured | its slowdown | rows | "
           "default's worst row |", "|---|---|---|---|---|---|---|---|"]
    details = []
    for strategy in rc.unique(r["strategy"] for r in rows):
        mine = [r for r in rows if r["strategy"] == strategy]
        variants = rc.unique(r["variant"] for r in mine)
        if len(variants) < 2:
            continue
        ranked = sorted(rank(mine).items(), key=lambda kv: kv[1][0])
        names = [v for v, _ in ranked]
        default = next((v for v in names if is_default(v, defaults.get(strategy, {}))), None)
        best, (best_slow, best_rows, _) = ranked[0]
        if default is None:
            out.append(f"| {strategy} | not in the sweep | | | {best or '(defaults)'} | "
                       f"{best_slow:.2f}x | {best_rows} | |")
        else:
            slow, n, (worst, row) = dict(ranked)[default]
            out.append(f"| {strategy} | {default or '(defaults)'} | {slow:.2f}x | "
                       f"{names.index(default) + 1} of {len(names)} | {best or '(defaults)'} | "
                       f"{best_slow:.2f}x | {n} | {row[0]} / {row[1]}: {worst:.2f}x |")
        details += ["", f"## {strategy}", "", "| variant | slowdown | rows |", "|---|---|---|"]
        details += [f"| {v or '(defaults)'}{' (default)' if v == default else ''} | {s:.2f}x | {n} |"
                    for v, (s, n, _) in ranked]
    return "\n".join(out + details) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="a parameter sweep's folder or CSV")
    ap.add_argument("--accels", help="`cullbench accels --json` saved to a file (default: run it)")
    ap.add_argument("-o", "--out", help="write the report here (default: standard output)")
    ap.add_argument("--threads", type=float, default=1, help="the thread count to rank (default 1)")
    args = ap.parse_args()
    path, rows = rc.load(args.results)
    rows = [r for r in rc.ok(rows) if r["threads"] == args.threads and rc.time_per_ray_ns(r)]
    if not rows:
        sys.exit(f"{path}: no timed cells at {args.threads:g} thread(s)")
    text = report(path, rows, load_defaults(args.accels), args.threads)
    write_text(text, args.out)


if __name__ == "__main__":
    main()
