#!/usr/bin/python3
"""PNG plots from a sweep's results: `scripts/plots.py RESULTS [-o DIR]` (default RESULTS/plots/).

* time_per_ray_<family>.png  time per ray vs primitive count, log-log, one line per strategy
* tests_per_ray_<family>.png primitive tests per ray vs primitive count (density)
* params_<strategy>.png      parameter curves: time per ray and tests per ray vs each numeric parameter
* build_time.png             build time vs primitive count, per strategy
* counting_overhead.png      counting pass time / timing pass time, per strategy
Only strategies' default variants appear in the per-family plots; the variants go to params_*."""

import argparse
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import results_csv as rc  # noqa: E402


def save(fig, out_dir, name, written):
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)


def per_family(rows, out_dir, written, metric, ylabel, prefix):
    defaults = [r for r in rc.ok(rows) if r["variant"] == "" and r["threads"] == 1]
    for fam in rc.unique(r["family"] for r in defaults):
        sub = [r for r in defaults if r["family"] == fam]
        if len({r["primitives"] for r in sub}) < 2:
            continue  # one density: nothing to plot against
        workloads = rc.unique(r["workload"] for r in sub)
        fig, axes = plt.subplots(1, len(workloads), figsize=(5 * len(workloads), 4), squeeze=False)
        drawn = False
        for ax, wl in zip(axes[0], workloads):
            for s in rc.unique(r["strategy"] for r in sub):
                pts = sorted((r["primitives"], metric(r)) for r in sub
                             if r["workload"] == wl and r["strategy"] == s and metric(r) is not None and metric(r) > 0)
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=s)
                    drawn = True
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("primitives")
            ax.set_ylabel(ylabel)
            ax.set_title(f"{fam}: {wl}")
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=8)
        if drawn:
            save(fig, out_dir, f"{prefix}_{fam}.png", written)
        else:
            plt.close(fig)


def param_curves(rows, out_dir, written):
    for s in rc.unique(r["strategy"] for r in rows):
        sub = [r for r in rc.ok(rows) if r["strategy"] == s and r["threads"] == 1]
        params = {}
        for r in sub:
            for k, v in rc.parse_variant(r["variant"]).items():
                if rc.as_number(v) is not None:
                    params.setdefault(k, set()).add(rc.as_number(v))
        params = {k: v for k, v in params.items() if len(v) > 1}
        if not params:
            continue
        fig, axes = plt.subplots(2, len(params), figsize=(5 * len(params), 7), squeeze=False)
        for col, (k, _) in enumerate(sorted(params.items())):
            # One curve per scene/workload and setting of the other parameters.
            curves = {}
            for r in sub:
                v = rc.parse_variant(r["variant"])
                if k not in v:
                    continue
                rest = ",".join(f"{a}={b}" for a, b in sorted(v.items()) if a != k)
                curves.setdefault((r["scene"], r["workload"], rest), []).append((rc.as_number(v[k]), r))
            for (scene, wl, rest), pts in sorted(curves.items()):
                pts.sort(key=lambda p: p[0])
                name = f"{scene}/{wl}" + (f" [{rest}]" if rest else "")
                t = [(x, rc.time_per_ray_ns(r)) for x, r in pts if rc.time_per_ray_ns(r)]
                if t:
                    axes[0][col].plot([p[0] for p in t], [p[1] for p in t], marker="o", label=name)
                axes[1][col].plot([x for x, _ in pts], [r["prim_tests_per_ray"] for _, r in pts], marker="o", label=name)
            for row, yl in ((0, "time per ray [ns]"), (1, "primitive tests per ray")):
                ax = axes[row][col]
                ax.set_xlabel(k)
                ax.set_ylabel(yl)
                ax.set_yscale("log")
                ax.grid(True, which="both", alpha=0.3)
                if max(params[k]) / max(min(params[k]), 1e-9) >= 8 and min(params[k]) > 0:
                    ax.set_xscale("log", base=2)
            axes[0][col].set_title(f"{s}: {k}")
            axes[0][col].legend(fontsize=6)
        save(fig, out_dir, f"params_{s}.png", written)


def build_time(rows, out_dir, written):
    defaults = [r for r in rc.ok(rows) if r["variant"] == "" and r["build_ms"] is not None]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    drawn = False
    for s in rc.unique(r["strategy"] for r in defaults):
        pts = sorted({(r["primitives"], r["build_ms"]) for r in defaults if r["strategy"] == s and r["build_ms"] > 0})
        # Workloads and thread counts share a build: keep one point per scene.
        by_n = {}
        for n, ms in pts:
            by_n.setdefault(n, []).append(ms)
        if by_n:
            xs = sorted(by_n)
            ax.plot(xs, [statistics.median(by_n[x]) for x in xs], marker="o", linestyle="none" if len(xs) > 30 else "-", label=s)
            drawn = True
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("primitives")
    ax.set_ylabel("build time [ms]")
    ax.set_title("build time vs N")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    if drawn:
        save(fig, out_dir, "build_time.png", written)
    else:
        plt.close(fig)


def counting_overhead(rows, out_dir, written):
    data = {}
    for r in rc.ok(rows):
        if r["count_overhead"] is not None:
            data.setdefault(r["strategy"], []).append(r["count_overhead"])
    if not data:
        return
    names = list(data)
    fig, ax = plt.subplots(figsize=(max(5, 1.2 * len(names)), 4))
    ax.boxplot([data[n] for n in names], labels=names)
    ax.axhline(1.0, color="grey", linewidth=0.8)
    ax.set_ylabel("counting pass / timing pass")
    ax.set_title("counting overhead per strategy (all cells)")
    save(fig, out_dir, "counting_overhead.png", written)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", help="results/<experiment>/ or its CSV")
    ap.add_argument("-o", "--output", help="folder for the PNGs (default RESULTS/plots)")
    args = ap.parse_args()
    path, rows = rc.load(args.results)
    out_dir = args.output or os.path.join(os.path.dirname(path), "plots")
    os.makedirs(out_dir, exist_ok=True)
    written = []
    per_family(rows, out_dir, written, rc.time_per_ray_ns, "time per ray [ns]", "time_per_ray")
    per_family(rows, out_dir, written, lambda r: r["prim_tests_per_ray"], "primitive tests per ray", "tests_per_ray")
    param_curves(rows, out_dir, written)
    build_time(rows, out_dir, written)
    counting_overhead(rows, out_dir, written)
    for w in written:
        print(f"wrote {w}")


if __name__ == "__main__":
    main()
