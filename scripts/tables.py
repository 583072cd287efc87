#!/usr/bin/python3
"""Markdown tables from a sweep's results: `scripts/tables.py RESULTS [-o FILE]`.

One table per workload and thread count: rows scene x size, columns strategy (defaults); a cell
is the time relative to the fastest strategy in the row, then primitive tests per ray. A second
table per parameter sweep (a strategy with several variants), and the counting overhead; with
<experiment>.by_query.csv beside the CSV, the tests per ray of each query type of each render."""

import argparse
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results_csv as rc  # noqa: E402


def fmt_per_ray(x):
    """Three significant digits, whole numbers from 1000 on (no exponent)."""
    return f"{x:.3g}" if x < 1000 else f"{x:.0f}"


def fmt_cell(r, fastest):
    if r is None:
        return ""
    if r["status"] != "ok":
        return "skipped"
    tests = r["prim_tests_per_ray"]
    t = "–" if tests is None else fmt_per_ray(tests)
    if tests == 0 and not r["bound_tests_per_ray"] and not r["steps_per_ray"]:
        t = "not counted"  # Embree: the time reference counts nothing
    if r["time_ms"] is not None and fastest:
        return f"{r['time_ms'] / fastest:.2f}× · {t}"
    return t


def table(rows, row_key, col_key, cols, row_names):
    by = {(row_key(r), col_key(r)): r for r in rows}
    out = ["| scene | " + " | ".join(cols) + " |", "|---|" + "---|" * len(cols)]
    for rk in row_names:
        cells = [by.get((rk, c)) for c in cols]
        times = [r["time_ms"] for r in cells if r and r["status"] == "ok" and r["time_ms"]]
        fastest = min(times) if times else None
        out.append(f"| {rk} | " + " | ".join(fmt_cell(r, fastest) for r in cells) + " |")
    return "\n".join(out)


def query_tables(csv_file):
    """Per workload: rows scene / query type, columns strategy (default parameters, as in the
    tables above, when the sweep has them); a cell is the bound, node and primitive tests per ray
    of that type, from <experiment>.by_query.csv when the sweep wrote it."""
    rows = rc.load_by_query(csv_file)
    if not rows:
        return []
    md = []
    for wl in rc.unique(r["workload"] for r in rows):
        sub = [r for r in rows if r["workload"] == wl]
        sub = [r for r in sub if r["variant"] == ""] or sub
        cols = rc.unique(rc.label(r) for r in sub)
        names = rc.unique(f"{r['scene']} / {r['query']}" for r in sub)
        by = {}
        for r in sub:  # counts do not depend on the thread count: the first row of a cell serves
            by.setdefault((f"{r['scene']} / {r['query']}", rc.label(r)), r)
        md += [f"## {wl}: tests per ray by query type", "",
               "Cells: bound · node · primitive tests per ray of that query type (its rays "
               "include the segments of shadow rays past transmissive blockers).", "",
               "| scene / query | " + " | ".join(cols) + " |", "|---|" + "---|" * len(cols)]
        for name in names:
            cells = [by.get((name, c)) for c in cols]
            md.append(f"| {name} | " + " | ".join(per_ray_cell(r) for r in cells) + " |")
        md.append("")
    return md


def per_ray_cell(r):
    if r is None or not r["rays"]:
        return ""
    return " · ".join(fmt_per_ray(r[k] / r["rays"]) for k in ("bound", "node", "prim"))


def scene_order(rows):
    keyed = rc.unique((r["family"], r["size"] or 0, r["scene"]) for r in rows)
    return [s for _, _, s in sorted(keyed, key=lambda k: (k[0], k[1]))]


def hardware_note(csv_file):
    """A warning when the shards merged into this sweep ran on more than one CPU model (the
    JSON beside the CSV lists them, docs/cluster.md): times are then comparable within a row,
    each row being one shard, and not across rows."""
    path = os.path.splitext(csv_file)[0] + ".json"
    try:
        with open(path) as f:
            models = json.load(f).get("context", {}).get("shard_cpu_models", [])
    except (OSError, ValueError):
        return []
    if len(models) < 2:
        return []
    return [f"**Mixed hardware:** the shards ran on {len(models)} CPU models ({'; '.join(models)}). "
            "Ratios within a row come from one shard and one node; absolute times across rows may "
            "come from different CPUs (the JSON's context lists each shard's host and CPU).", ""]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", help="results/<experiment>/ or its CSV")
    ap.add_argument("-o", "--output", help="write here (default RESULTS/tables.md; '-' = stdout)")
    args = ap.parse_args()
    path, rows = rc.load(args.results)
    if not rows:
        sys.exit(f"{path}: no cells")
    name = os.path.splitext(os.path.basename(path))[0]
    md = [f"# {name}: strategies side by side", "",
          "Cells: time relative to the fastest strategy in the row (1.00× = fastest), then "
          "primitive tests per ray. `skipped` cells are over the experiment's budget or need "
          "files that are absent (the CSV says why).", ""]
    md += hardware_note(path)
    for wl in rc.unique(r["workload"] for r in rows):
        for th in rc.unique(r["threads"] for r in rows):
            sub = [r for r in rows if r["workload"] == wl and r["threads"] == th]
            defaults = [r for r in sub if r["variant"] == ""]
            if not defaults:
                continue
            cols = rc.unique(r["strategy"] for r in defaults)
            md += [f"## {wl}, {int(th)} thread{'s' if th != 1 else ''} (default parameters)", "",
                   table(defaults, lambda r: r["scene"], lambda r: r["strategy"], cols, scene_order(defaults)), ""]
    strategies = rc.unique(r["strategy"] for r in rows)
    for s in strategies:
        sub = [r for r in rows if r["strategy"] == s]
        variants = rc.unique(r["variant"] for r in sub)
        if len(variants) < 2:
            continue
        cols = [v or "defaults" for v in variants]
        md += [f"## Parameter sweep: {s}", "",
               "Rows scene / workload; columns the variants named in the experiment.", "",
               table(sub, lambda r: f"{r['scene']} / {r['workload']}", lambda r: r["variant"] or "defaults", cols,
                     rc.unique(f"{r['scene']} / {r['workload']}" for r in sorted(sub, key=lambda r: (r["family"], r["size"] or 0)))),
               ""]
    over = {}
    for r in rc.ok(rows):
        if r["count_overhead"] is not None:
            over.setdefault(rc.label(r) if r["variant"] == "" else r["strategy"], []).append(r["count_overhead"])
    if over:
        md += ["## Counting overhead", "",
               "Time of the counting pass over the timing pass (median over cells; 1.0 = free).", "",
               "| strategy | median | min | max | cells |", "|---|---|---|---|---|"]
        for s, v in over.items():
            md.append(f"| {s} | {statistics.median(v):.2f} | {min(v):.2f} | {max(v):.2f} | {len(v)} |")
        md.append("")
    md += query_tables(path)
    bad = [r["cell"] for r in rows if (r["mismatches"] or 0) > 0]
    if bad:
        md += [f"**{len(bad)} cells returned hits that differ from the reference strategy:** " + ", ".join(bad[:20]), ""]
    text = "\n".join(md)
    out = args.output or os.path.join(os.path.dirname(path), "tables.md")
    if out == "-":
        print(text)
    else:
        with open(out, "w") as f:
            f.write(text)
        print(f"wrote {out}")


if __name__ == "__main__":
    main()
