#!/usr/bin/python3
"""A machine profile from micro-benchmarks: `scripts/machine_profile.py OP_COSTS.json [-o FILE]`.

OP_COSTS.json is experiments/micro/op_costs.cpp's Google Benchmark output (--benchmark_out, with
or without repetitions: the median is taken where there are several). Writes the profile that
scripts/cost_model.py --predict applies to a sweep's counts: ns per counted operation
(1e9 / items per second; a hit's cost is the test on rays that hit less the test on rays that
miss; a box test also per SIMD node width, cost/bound_box_wW, for the strategies whose nodes
are W wide), the machine (CPU model and SIMD flags from /proc/cpuinfo, the benchmark's host and
clock) and the binary's counter set. Operations the benchmark cannot time on their own (node,
leaf and empty-leaf visits) and the per-ray cost have no entry: a prediction leaves them out
and says so."""

import argparse
import json
import statistics
import sys

SIMD_FLAGS = ("sse4_1", "sse4_2", "avx", "avx2", "fma", "avx512f", "avx512vl", "avx512bw")


def cpu_info(path="/proc/cpuinfo"):
    model, flags = None, []
    try:
        with open(path) as f:
            for line in f:
                key, _, value = line.partition(":")
                key = key.strip()
                if key == "model name" and model is None:
                    model = value.strip()
                elif key == "flags" and not flags:
                    present = set(value.split())
                    flags = [x for x in SIMD_FLAGS if x in present]
    except OSError:
        pass
    return model, flags


def ns_per_item(benchmarks):
    """{name: ns per item}, the median over repetitions (aggregates if present)."""
    runs = {}
    for b in benchmarks:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        if "items_per_second" not in b:
            continue
        runs.setdefault(name, {}).setdefault(b.get("run_type", "iteration"), []).append(
            1e9 / b["items_per_second"])
    return {n: statistics.median(r.get("aggregate") or r["iteration"]) for n, r in runs.items()}


def profile_of(doc):
    try:
        context, benchmarks = doc["context"], doc["benchmarks"]
        counters = context["counters"].split(",")
    except (KeyError, TypeError, AttributeError) as e:
        raise ValueError(f"not micro_op_costs output ({e})")
    ns = ns_per_item(benchmarks)
    costs, widths = {}, {}
    for name, v in ns.items():
        if not name.startswith("cost/"):
            continue
        op = name[len("cost/"):]
        base, _, width = op.rpartition("_w")
        if base and width.isdigit():
            widths.setdefault(base, {})[width] = v
        elif op.startswith("hit_rays_"):
            kind = op[len("hit_rays_"):]
            if "cost/prim_" + kind in ns:
                costs["hit_" + kind] = max(0.0, v - ns["cost/prim_" + kind])
        else:
            costs[op] = v
    unknown = sorted((set(costs) | set(widths)) - set(counters))
    if unknown:
        raise ValueError(f"operations that are not counters of this binary: {unknown}")
    operations = [c for c in counters if c in costs]
    model, flags = cpu_info()
    return {
        "source": "micro-benchmarks (experiments/micro/op_costs.cpp)",
        "machine": {"cpu_model": model or "?", "cpu_flags": flags,
                    "host_name": context.get("host_name", "?"),
                    "mhz_per_cpu": context.get("mhz_per_cpu"),
                    "library_build_type": context.get("library_build_type")},
        "counters": counters,
        "threads": 1,
        "sweeps": {},
        "all": {"operations": ["per_ray"] + operations,
                "costs": [0.0] + [costs[o] for o in operations]},
        "lane_width_costs": widths,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("op_costs")
    ap.add_argument("-o", "--out")
    a = ap.parse_args()
    try:
        with open(a.op_costs) as f:
            doc = json.load(f)
        profile = profile_of(doc)
    except (OSError, ValueError) as e:
        sys.exit(f"{a.op_costs}: {e}")
    text = json.dumps(profile, indent=1) + "\n"
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
