#!/usr/bin/python3
"""The table of micro_embree_reference: from its Google Benchmark JSON (--benchmark_out, with
--benchmark_repetitions), per workload and scene the median Mrays/s of the bare Embree loop, the
`embree` strategy and the default `bvh` through the harness, their ratios to bare, the rays that
hit in each, and the harness's own cost per ray (the `null` strategy) as a share of the fastest
strategy's time per ray; then the packets, like for like: Embree's rtcIntersect8/16 on the
bare scene against the `embree` strategy's packets of 8 and the default `bvh`'s packets of 8
and 16; and the geometric mean of every ratio per workload.

    scripts/embree_reference.py OUT.json > table.md
"""

import json
import math
import statistics
import sys

CONFIGS = ("bare", "embree", "bvh", "null")
PACKETS = ("bare-p8", "embree-p8", "bvh-p8", "bare-p16", "bvh-p16")
# The packet table's ratios: (numerator, denominator), like for like.
PACKET_RATIOS = (("embree-p8", "bare-p8"), ("bvh-p8", "bare-p8"), ("bvh-p16", "bare-p16"))
WORKLOADS = ("eye", "shadow", "diffuse")


def medians(report):
    """{(workload, scene, config): (median Mrays/s, hits)} from the per-repetition rows."""
    runs = {}
    for b in report["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        workload, scene, config = b["run_name"].split("/")
        runs.setdefault((workload, scene, config), []).append((b["Mrays/s"], b["hits"]))
    return {k: (statistics.median(r for r, _ in v), v[0][1]) for k, v in runs.items()}


def ordered(keys):
    return sorted(keys, key=lambda k: (WORKLOADS.index(k[0]) if k[0] in WORKLOADS else 9, k[1]))


def geomean(values):
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else None


def mean_rows(ratios, columns):
    """Per workload, the geometric mean of each ratio column over its scenes."""
    rows = []
    for w in WORKLOADS:
        per = [r for (wl, _), r in ratios.items() if wl == w]
        if per:
            means = [geomean([r[c] for r in per]) for c in range(columns)]
            rows.append(f"| {w} | geometric mean of {len(per)} | " +
                        " | ".join(f"{m:.3f}" for m in means) + " |")
    return rows


def table(report):
    m = medians(report)
    rows = ["| workload | scene | bare Mrays/s | embree Mrays/s | bvh Mrays/s | embree/bare | "
            "bvh/bare | hits bare / embree / bvh | null ns/ray | null share of fastest |",
            "|---|---|---:|---:|---:|---:|---:|---|---:|---:|"]
    ratios = {}
    for w, s in ordered({(w, s) for w, s, _ in m}):
        if any((w, s, c) not in m for c in CONFIGS):
            continue
        rate = {c: m[(w, s, c)][0] for c in CONFIGS}
        hits = " / ".join(str(int(m[(w, s, c)][1])) for c in ("bare", "embree", "bvh"))
        null_ns = 1e3 / rate["null"]
        fastest_ns = 1e3 / max(rate["embree"], rate["bvh"])
        ratios[(w, s)] = [rate["embree"] / rate["bare"], rate["bvh"] / rate["bare"]]
        rows.append(f"| {w} | {s.removesuffix('.nff')} | {rate['bare']:.2f} | {rate['embree']:.2f} | "
                    f"{rate['bvh']:.2f} | {rate['embree'] / rate['bare']:.3f} | "
                    f"{rate['bvh'] / rate['bare']:.3f} | {hits} | {null_ns:.2f} | "
                    f"{100 * null_ns / fastest_ns:.1f} % |")
    rows += ["", "| workload | scene | embree/bare | bvh/bare |", "|---|---|---:|---:|"]
    rows += mean_rows(ratios, 2)
    packets = {(w, s) for w, s, c in m if c in PACKETS}
    packets = [k for k in ordered(packets) if all((*k, c) in m for c in PACKETS)]
    if packets:
        rows += ["", "Packets, like for like (Mrays/s; ratios over bare Embree's packets of the "
                 "same width):", "",
                 "| workload | scene | " + " | ".join(f"{c} Mrays/s" for c in PACKETS) + " | " +
                 " | ".join(f"{a}/{b}" for a, b in PACKET_RATIOS) + " | hits bare-p8 / bvh-p16 |",
                 "|---|---|" + "---:|" * (len(PACKETS) + len(PACKET_RATIOS)) + "---|"]
        pratios = {}
        for w, s in packets:
            rate = {c: m[(w, s, c)][0] for c in PACKETS}
            pratios[(w, s)] = [rate[a] / rate[b] for a, b in PACKET_RATIOS]
            rows.append(f"| {w} | {s.removesuffix('.nff')} | " +
                        " | ".join(f"{rate[c]:.2f}" for c in PACKETS) + " | " +
                        " | ".join(f"{x:.3f}" for x in pratios[(w, s)]) + " | " +
                        f"{int(m[(w, s, 'bare-p8')][1])} / {int(m[(w, s, 'bvh-p16')][1])} |")
        rows += ["", "| workload | scene | " + " | ".join(f"{a}/{b}" for a, b in PACKET_RATIOS) +
                 " |", "|---|---|" + "---:|" * len(PACKET_RATIOS)]
        rows += mean_rows(pratios, len(PACKET_RATIOS))
    return "\n".join(rows) + "\n"


def main(argv):
    if len(argv) != 2:
        sys.exit("usage: embree_reference.py OUT.json")
    with open(argv[1]) as f:
        sys.stdout.write(table(json.load(f)))


if __name__ == "__main__":
    main(sys.argv)
