#!/usr/bin/python3
"""Build time against scene size from micro_bvh_build's Google Benchmark JSON:
`scripts/build_scaling.py build_time.json [-o build-time.md]`.

Rows are the builders (build/<strategy>/<builder>/<N>/...), columns the sizes N; each cell is the
median build in ms and, for cullbench's builders, the ratio to Embree's build of the same
terrain taken in the same iteration (the benchmark's x_embree counter); the last column is the
growth from the second-largest to the largest N, which shows the complexity (10x per decade is
linear, 11-12x N log N)."""

import argparse
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from text_out import write_text  # noqa: E402

NAME = re.compile(r"^build/([^/]+)/([^/]+)/(\d+)/")


def medians(path):
    """{(strategy, builder): {N: (ms, x_embree or None)}} from the median aggregates."""
    try:
        with open(path) as f:
            runs = json.load(f)["benchmarks"]
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"{path}: not a Google Benchmark JSON file ({e})")
    out = {}
    for b in runs:
        m = NAME.match(b.get("name", ""))
        if not m or b.get("aggregate_name") != "median":
            continue
        out.setdefault((m.group(1), m.group(2)), {})[int(m.group(3))] = (b["real_time"], b.get("x_embree"))
    if not out:
        sys.exit(f"{path}: no median of a build/<strategy>/<builder>/<N> benchmark")
    return out


def fmt_ms(ms):
    if ms < 1e3:
        return f"{ms:.3g} ms"
    return f"{ms:.0f} ms" if ms < 1e4 else f"{ms / 1e3:.3g} s"


def table(cells):
    sizes = sorted({n for row in cells.values() for n in row})
    lines = ["| builder | " + " | ".join(f"N = {n:,}" for n in sizes) + " | growth, last decade |",
             "|---|" + "---|" * (len(sizes) + 1)]
    for (strategy, builder), row in sorted(cells.items()):
        parts = []
        for n in sizes:
            if n not in row:
                parts.append("")
                continue
            ms, x = row[n]
            parts.append(fmt_ms(ms) + (f" ({x:.2f}x Embree)" if x else ""))
        growth = ""
        if len(sizes) >= 2 and sizes[-1] in row and sizes[-2] in row:
            growth = f"{row[sizes[-1]][0] / row[sizes[-2]][0]:.1f}x"
        lines.append(f"| {strategy} {builder} | " + " | ".join(parts) + f" | {growth} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("json", help="micro_bvh_build's --benchmark_out file")
    ap.add_argument("-o", "--out", help="write the markdown here (default: standard output)")
    args = ap.parse_args()
    text = ("# Build time against N: micro_bvh_build\n\nMedian of the repetitions, wall clock; "
            "`x Embree`: over Embree's build of the same terrain in the same iteration (medium "
            "quality for the object-split builders, high for sbvh). scripts/build_scaling.py.\n\n"
            + table(medians(args.json)))
    write_text(text, args.out)


if __name__ == "__main__":
    main()
