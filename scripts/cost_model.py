#!/usr/bin/python3
"""How far a sweep's counts explain its times: fits a cost per counted operation by least squares
and reports how well the model reproduces the measured time per ray.

    scripts/cost_model.py results/density [results/params ...] [-o report.md] [--profile costs.json]
    scripts/cost_model.py results/density [...] --predict costs.json [-o report.md]
    ... [--cells DIR]   also DIR/<sweep>.modelled.csv: every cell's measured and modelled time

The model of one cell is  time per ray = c0 + sum_k c_k * (counter k per ray)  with every c >= 0
(non-negative least squares), fitted once over all cells (one cost per operation, whatever the
strategy: a machine profile) and once per strategy (the node of an octree and of a bvh cost what
their own code costs). The fit minimises the relative error, so that a brute-force cell of a
million primitives does not outweigh a bvh cell of 50 ns. Cells without counts (embree, whose
operations cullbench cannot see) and cells of more than one thread are left out; the report
names them. With several sweeps the report starts with a line per sweep; each sweep is also
predicted by the costs fitted on the other sweeps alone (held out), which is how well a profile
of this machine predicts work it has not seen. The profile holds the machine (CPU model, flags,
from the sweeps' run context), the binary's counter set, one fit per sweep and one over all of
them; --predict applies a profile's fit over all sweeps to the given sweeps instead of fitting,
and refuses a profile whose counter set is not the sweeps' (another binary's counts mean other
things)."""

import argparse
import json
import math
import os
import sys

import numpy as np
from scipy.optimize import nnls
from scipy.stats import spearmanr

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results_csv as rc  # noqa: E402
from text_out import write_text  # noqa: E402

# The counted operations a cell's time is made of, in the order the report lists them.
OPERATIONS = ("bound_box", "bound_sphere", "node", "leaf", "empty_leaf", "cell_step",
              "mailbox_skip", "prim_sphere", "prim_polygon", "prim_triangle", "prim_cone",
              "hit_sphere", "hit_polygon", "hit_triangle", "hit_cone", "fragment", "fallback")


def node_width(row):
    """The SIMD width of the strategy's box tests: the bvh's `width` (8 by default) and the
    z-buffer's secondary bvh (8); 1 (scalar) for everything else."""
    if row["strategy"] == "bvh":
        return int(rc.parse_variant(row.get("variant") or "").get("width", "8"))
    return 8 if row["strategy"] == "zbuffer" else 1


class Cell:
    def __init__(self, row, operations):
        self.name = row["cell"]
        self.strategy = row["strategy"]
        self.width = node_width(row)
        self.group = (row["scene"], row["workload"], row["threads"])
        self.primitives = row["primitives"]
        self.time = rc.time_per_ray_ns(row)
        self.counts = np.array([float(row.get(k) or 0) / row["rays"] for k in operations])


def usable_rows(rows, threads):
    """The timed cells at `threads` threads."""
    return [r for r in rc.ok(rows) if r["threads"] == threads and rc.time_per_ray_ns(r)]


def operations_seen(usable):
    """The operations some usable cell counted, in OPERATIONS' order."""
    return [k for k in OPERATIONS if any(float(r.get(k) or 0) > 0 for r in usable)]


def cells_of(rows, threads, operations=None):
    """(modelled cells, operations seen, names of the strategies left out for lack of counts).
    `operations`: count these (a profile's, or the union over sweeps) instead of those seen."""
    usable = usable_rows(rows, threads)
    seen = operations_seen(usable)
    counted = [r for r in usable if any(float(r.get(k) or 0) > 0 for k in seen)]
    uncounted = sorted({r["strategy"] for r in usable} - {r["strategy"] for r in counted})
    operations = seen if operations is None else operations
    return [Cell(r, operations) for r in counted], operations, uncounted


def counter_set(path):
    """The counter columns of a sweep's CSV: those after steps_per_ray, which the binary writes
    in its own order (all known operations present when the CSV has no steps_per_ray)."""
    import csv
    with open(path, newline="") as f:
        header = next(csv.reader(f), [])
    if "steps_per_ray" in header:
        return header[header.index("steps_per_ray") + 1:]
    return [k for k in header if k in OPERATIONS]


def machine_of(path):
    """The CPU and build of a sweep, from its JSON beside the CSV ({} when there is none)."""
    try:
        with open(os.path.splitext(path)[0] + ".json") as f:
            context = json.load(f).get("context", {})
    except (OSError, ValueError):
        return {}
    return {k: context[k] for k in ("cpu_model", "num_cpus", "mhz_per_cpu", "flags", "compiler",
                                    "host_name", "git_revision") if k in context}


def fit(cells):
    """Costs (intercept first) minimising the squared relative error, every cost >= 0."""
    a = np.array([np.concatenate(([1.0], c.counts)) for c in cells])
    t = np.array([c.time for c in cells])
    weighted = a / t[:, None]
    scale = weighted.max(axis=0)
    scale[scale == 0] = 1.0
    costs, _ = nnls(weighted / scale, np.ones(len(cells)))
    return costs / scale


def modelled(costs, cell, lane_costs=None):
    """The cell's time per ray; `lane_costs` ({width: costs}) prices its box tests at its
    strategy's node width where the profile has that width."""
    if lane_costs and cell.width in lane_costs:
        costs = lane_costs[cell.width]
    return costs[0] + float(costs[1:] @ cell.counts)


def r_squared(measured, model):
    spread = ((measured - measured.mean()) ** 2).sum()
    return 1 - ((measured - model) ** 2).sum() / spread if spread > 0 else float("nan")


def quality(costs, cells, lane_costs=None):
    """(R^2 of modelled against measured time, R^2 of their logarithms, median |relative error|,
    the worst cells). Times span four decades, so the plain R^2 weighs the slowest cells most."""
    t = np.array([c.time for c in cells])
    m = np.array([modelled(costs, c, lane_costs) for c in cells])
    rel = (m - t) / t
    worst = sorted(zip(rel, cells), key=lambda x: -abs(x[0]))[:5]
    r2_log = r_squared(np.log(t), np.log(m)) if (m > 0).all() else float("nan")
    return r_squared(t, m), r2_log, float(np.median(np.abs(rel))), worst


def error_by_size(costs, cells):
    """Median signed relative error per decade of scene primitives: where the model runs low."""
    decades = {}
    for c in cells:
        d = int(math.floor(math.log10(max(c.primitives or 1, 1))))
        decades.setdefault(d, []).append((modelled(costs, c) - c.time) / c.time)
    return [(d, len(e), float(np.median(e))) for d, e in sorted(decades.items())]


def fmt_r2(x):
    return f"{x:.3f}" if math.isfinite(x) else "-"


def summary_of(costs, cells, lane_costs=None):
    """(R^2 of log time, median |error|, Spearman rhos, groups whose fastest is named)."""
    _, r2_log, med, _ = quality(costs, cells, lane_costs)
    rhos, right = ranking(costs, cells, lane_costs)
    return r2_log, med, rhos, right


def fmt_summary(r2_log, med, rhos, right):
    return (f"{fmt_r2(r2_log)} | {100 * med:.1f} % | " +
            (f"{np.median(rhos):.2f} | {right} of {len(rhos)}" if rhos else "- | -"))


def ranking(costs, cells, lane_costs=None):
    """Per scene, workload and thread count: Spearman's rho of modelled against measured time
    across strategies (each strategy's fastest variant), and whether the model names the fastest."""
    groups = {}
    for c in cells:
        best = groups.setdefault(c.group, {})
        if c.strategy not in best or c.time < best[c.strategy].time:
            best[c.strategy] = c
    rhos, right = [], 0
    for best in groups.values():
        if len(best) < 3:
            continue
        chosen = list(best.values())
        measured = [c.time for c in chosen]
        model = [modelled(costs, c, lane_costs) for c in chosen]
        rhos.append(spearmanr(measured, model).statistic)
        right += measured.index(min(measured)) == model.index(min(model))
    return rhos, right


def fmt_ns(x):
    return f"{x:.3g}" if x else "0"


def report(path, cells, operations, uncounted, threads):
    pooled = fit(cells)
    r2, r2_log, med, worst = quality(pooled, cells)
    name = os.path.splitext(os.path.basename(path))[0]
    out = [f"## {name}", "",
           f"{len(cells)} cells at {threads:g} thread(s); time per ray = c0 + sum of cost x count "
           "per ray, costs >= 0, fitted by least squares on the relative error "
           "(scripts/cost_model.py)." +
           (f" Left out for lack of counts: {', '.join(uncounted)}." if uncounted else ""), "",
           "### One cost per operation, every strategy", "",
           f"R^2 {fmt_r2(r2)} (of log time {fmt_r2(r2_log)}), median |error| {100 * med:.1f} %.", "",
           "| operation | ns |", "|---|---|", f"| per ray (c0) | {fmt_ns(pooled[0])} |"]
    out += [f"| {k} | {fmt_ns(c)} |" for k, c in zip(operations, pooled[1:])]
    out += ["", "Worst cells:", ""]
    out += [f"* {c.name}: measured {c.time:.4g} ns, modelled {modelled(pooled, c):.4g} ns "
            f"({100 * e:+.0f} %)" for e, c in worst]
    out += ["", "Median error by scene size:", "", "| primitives | cells | median error |", "|---|---|---|"]
    out += [f"| 10^{d} | {n} | {100 * e:+.0f} % |" for d, n, e in error_by_size(pooled, cells)]
    rhos, right = ranking(pooled, cells)
    summary = (f"| {name} | {len(cells)} | {fmt_r2(r2)} | {fmt_r2(r2_log)} | {100 * med:.1f} % | " +
               (f"{np.median(rhos):.2f} | {right} of {len(rhos)} |" if rhos else "- | - |"))
    if rhos:
        out += ["", f"Ranking strategies by modelled time, per scene and workload ({len(rhos)} "
                f"groups of 3 or more strategies): median Spearman rho {np.median(rhos):.2f}, "
                f"lowest {min(rhos):.2f}; the model names the fastest strategy in {right} of them."]
    out += ["", "### Costs per strategy", "",
            "| strategy | cells | R^2 | R^2 of log time | median error | worst cell | costs (ns) |",
            "|---|---|---|---|---|---|---|"]
    profile = {"threads": threads, "operations": ["per_ray"] + operations,
               "pooled": {"costs": pooled.tolist(), "r2": r2, "r2_log": r2_log}, "strategies": {}}
    for strategy in rc.unique(c.strategy for c in cells):
        mine = [c for c in cells if c.strategy == strategy]
        costs = fit(mine)
        r2s, r2s_log, meds, worsts = quality(costs, mine)
        e, c = worsts[0]
        terms = ", ".join(f"{k} {fmt_ns(v)}" for k, v in zip(["c0"] + operations, costs) if v > 0)
        out.append(f"| {strategy} | {len(mine)} | {fmt_r2(r2s)} | {fmt_r2(r2s_log)} | {100 * meds:.1f} % | "
                   f"{c.name} ({100 * e:+.0f} %) | {terms} |")
        profile["strategies"][strategy] = {"costs": costs.tolist(), "r2": r2s, "r2_log": r2s_log}
    return "\n".join(out) + "\n", profile, summary


SUMMARY_NOTE = ("Per sweep, one cost per counted operation fitted over all its cells at one thread "
                "(scripts/cost_model.py): how well that model reproduces each cell's time per ray, and "
                "how well it ranks the strategies of each scene and workload against their measured "
                "times (Spearman's rho; in how many groups it names the fastest).")


def write_cells(folder, name, cells, fitted, held_out_costs=None):
    """<name>.modelled.csv: per cell its measured time per ray and the model's, by this sweep's
    fit over all strategies, by its strategy's own fit and, where there is one, by the other
    sweeps' fit (held out), with each one's relative error."""
    import csv
    pooled = np.array(fitted["pooled"]["costs"])
    own = {k: np.array(v["costs"]) for k, v in fitted["strategies"].items()}
    path = os.path.join(folder, name + ".modelled.csv")
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["cell", "strategy", "measured_ns", "pooled_ns", "pooled_error", "strategy_ns",
                    "strategy_error", "held_out_ns", "held_out_error"])
        for c, u in cells:
            row = [c.name, c.strategy, f"{c.time:.6g}"]
            models = [modelled(pooled, c), modelled(own[c.strategy], c),
                      modelled(held_out_costs, u) if held_out_costs is not None else None]
            for m in models:
                row += ["", ""] if m is None else [f"{m:.6g}", f"{(m - c.time) / c.time:+.4f}"]
            w.writerow(row)


def predict(args):
    """The report of --predict: the profile's costs over all its sweeps against each sweep."""
    try:
        with open(args.predict) as f:
            profile = json.load(f)
        fit_all, counters = profile["all"], profile["counters"]
        operations = fit_all["operations"][1:]
        costs = np.array(fit_all["costs"], dtype=float)
        # {width: costs with that width's box test}, where the profile has per-width box costs.
        lane_costs = {}
        for w, c in profile.get("lane_width_costs", {}).get("bound_box", {}).items():
            if "bound_box" in operations:
                lane_costs[int(w)] = costs.copy()
                lane_costs[int(w)][1 + operations.index("bound_box")] = c
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as e:
        sys.exit(f"{args.predict}: not a cost profile of scripts/cost_model.py ({e})")
    made_on = profile.get("machine", {})
    source = profile.get("source") or f"fitted over {', '.join(profile.get('sweeps', {}))}"
    lines = ["# Time predicted from a cost profile", "",
             f"Costs from {os.path.basename(args.predict)} ({source}, on "
             f"{made_on.get('cpu_model', 'an unnamed CPU')}, host {made_on.get('host_name', '?')}"
             + (f", revision {made_on['git_revision'][:12]}" if "git_revision" in made_on else "")
             + "), applied to each sweep's counts without fitting (scripts/cost_model.py "
             "--predict).", "",
             "| sweep | CPU | cells | R^2 of log time | median error | median Spearman rho | fastest named |",
             "|---|---|---|---|---|---|---|"]
    unpriced = set()
    for results in args.results:
        path, rows = rc.load(results)
        mine = counter_set(path)
        if mine != counters:
            added = sorted(set(mine) - set(counters))
            missing = sorted(set(counters) - set(mine))
            sys.exit(f"{args.predict}: made by a binary with another counter set than {path} "
                     f"(the sweep has {added or 'none'} more, {missing or 'none'} fewer"
                     f"{'' if added or missing else ', in another order'}); fit a profile from "
                     "this binary's sweeps")
        cells, _, _ = cells_of(rows, args.threads, operations)
        if not cells:
            sys.exit(f"{path}: no counted cells at {args.threads:g} thread(s)")
        unpriced.update(k for k in operations_seen(usable_rows(rows, args.threads))
                        if k not in operations)
        cpu = machine_of(path).get("cpu_model", "?")
        lines.append(f"| {os.path.splitext(os.path.basename(path))[0]} | {cpu} | {len(cells)} | "
                     f"{fmt_summary(*summary_of(costs, cells))} |")
        if lane_costs:
            lines.append(f"| {os.path.splitext(os.path.basename(path))[0]}, box tests at the "
                         f"node's SIMD width | {cpu} | {len(cells)} | "
                         f"{fmt_summary(*summary_of(costs, cells, lane_costs))} |")
    if unpriced:
        lines += ["", "Counted in these sweeps but without a cost in the profile, so not modelled: "
                  + ", ".join(k for k in OPERATIONS if k in unpriced) + "."]
    write_text("\n".join(lines) + "\n", args.out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", nargs="+", help="sweeps' folders or CSVs")
    ap.add_argument("-o", "--out", help="write the report here (default: standard output)")
    ap.add_argument("--profile", help="write the fitted costs as JSON here")
    ap.add_argument("--predict", help="apply this profile's costs instead of fitting")
    ap.add_argument("--cells", help="write each sweep's per-cell modelled times into this folder")
    ap.add_argument("--threads", type=float, default=1, help="the thread count to model (default 1)")
    args = ap.parse_args()
    if args.predict:
        return predict(args)
    sections, summaries, loaded = [], [], []
    for results in args.results:
        path, rows = rc.load(results)
        cells, operations, uncounted = cells_of(rows, args.threads)
        if len(cells) <= len(operations):
            sys.exit(f"{path}: {len(cells)} counted cells at {args.threads:g} thread(s), too few to "
                     f"fit {len(operations) + 1} costs")
        section, fitted, summary = report(path, cells, operations, uncounted, args.threads)
        sections.append(section)
        summaries.append(summary)
        loaded.append((path, rows, counter_set(path), fitted, cells))
    # The profile is of one binary: the counter set most of the sweeps share (the first such
    # sweep's on a tie); sweeps of another binary are fitted above but left out of it.
    sets = [tuple(c) for _, _, c, _, _ in loaded]
    counters = max(sets, key=lambda c: (sets.count(c), -sets.index(c)))
    apart = [path for path, _, c, _, _ in loaded if tuple(c) != counters]
    in_profile = [x for x in loaded if tuple(x[2]) == counters]
    profile = {"machine": machine_of(in_profile[0][0]), "counters": list(counters),
               "threads": args.threads,
               "sweeps": {os.path.basename(path): fitted for path, _, _, fitted, _ in in_profile}}
    # One fit over every sweep (the profile's), and each sweep predicted by the others' alone.
    union = [k for k in OPERATIONS if any(k in f["operations"] for f in profile["sweeps"].values())]
    per_sweep = [cells_of(rows, args.threads, union)[0] for _, rows, _, _, _ in in_profile]
    everything = [c for cells in per_sweep for c in cells]
    pooled = fit(everything)
    r2, r2_log, med, _ = quality(pooled, everything)
    profile["all"] = {"operations": ["per_ray"] + union, "costs": pooled.tolist(), "r2": r2,
                      "r2_log": r2_log}
    held_out, held_out_costs = [], {}
    if len(in_profile) > 1:
        for k, (path, _, _, _, _) in enumerate(in_profile):
            others = [c for j, cells in enumerate(per_sweep) if j != k for c in cells]
            held_out_costs[path] = (fit(others), per_sweep[k])
            name = os.path.splitext(os.path.basename(path))[0]
            held_out.append(f"| {name} | {len(per_sweep[k])} | "
                            f"{fmt_summary(*summary_of(held_out_costs[path][0], per_sweep[k]))} |")
    if args.cells:
        os.makedirs(args.cells, exist_ok=True)
        for path, _, _, fitted, cells in loaded:
            name = os.path.splitext(os.path.basename(path))[0]
            costs, union_cells = held_out_costs.get(path, (None, [None] * len(cells)))
            write_cells(args.cells, name, list(zip(cells, union_cells)), fitted, costs)
    text = ["# Counts against time", "", SUMMARY_NOTE, "",
            "| sweep | cells | R^2 | R^2 of log time | median error | median Spearman rho "
            "| fastest named |", "|---|---|---|---|---|---|---|", *summaries, ""]
    if apart:
        text += [f"Made by a binary with another counter set than the rest, so fitted alone and left "
                 f"out of the profile's fit over all sweeps and of the held-out table: "
                 f"{', '.join(apart)}.", ""]
    if held_out:
        text += ["Each sweep predicted by the costs fitted on the other sweeps only (one cost per "
                 "operation, every strategy): the profile of this machine on work it was not "
                 "fitted to.", "",
                 "| sweep held out | cells | R^2 of log time | median error | median Spearman rho "
                 "| fastest named |", "|---|---|---|---|---|---|", *held_out, ""]
    write_text("\n".join(text + sections), args.out)
    if args.profile:
        with open(args.profile, "w") as f:
            json.dump(profile, f, indent=1)


if __name__ == "__main__":
    main()
