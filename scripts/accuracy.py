#!/usr/bin/python3
# Accuracy against time: renders each setting of the sweeps below with the cullbench CLI
# (median render time of repetitions, error against a cached high-spp reference, computed by
# the CLI through OpenImageIO), then writes results/accuracy/{results.json, README.md, *.png}.
# Run with Debian's python3 (matplotlib): /usr/bin/python3 scripts/accuracy.py [--res N]
import argparse
import hashlib
import json
import math
import os
import statistics
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "build/release/cullbench")
SCENES = os.path.join(ROOT, "experiments/scenes")
SPD = os.path.join(ROOT, "../shared/scenes/spd")
CACHE = os.path.join(ROOT, "out/accuracy/cache")
TMP = os.path.join(ROOT, "out/accuracy/tmp")
RESULTS = os.path.join(ROOT, "results/accuracy")


def scene_path(name):
    return name if os.path.isabs(name) else os.path.join(SCENES, name + ".json")


def render(scene, args, reference=None, reps=1, res=64):
    """Renders `reps` times; returns the median render time and the last run's stats."""
    os.makedirs(TMP, exist_ok=True)
    stats_path = os.path.join(TMP, "stats.json")
    cmd = [BIN, "render", scene_path(scene), "--accel", "bvh", "--res", str(res), str(res),
           "--no-count", "--stats", stats_path] + args
    if reference:
        cmd += ["--reference", reference]
    times = []
    for _ in range(reps):
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(stats_path) as f:
            stats = json.load(f)
        times.append(stats["time"]["render_ms"] if "time" in stats else stats["render_ms"])
    stats["median_ms"] = statistics.median(times)
    return stats


def binary_digest():
    """The cullbench binary's hash: a reference made by other code is not reused."""
    if not hasattr(binary_digest, "value"):
        with open(BIN, "rb") as f:
            binary_digest.value = hashlib.sha256(f.read()).hexdigest()
    return binary_digest.value


def reference(scene, args, res):
    """A high-spp reference, rendered once and cached under a hash of scene, settings and the
    binary that renders it."""
    with open(scene_path(scene), "rb") as f:
        key = hashlib.sha256(f.read() + json.dumps([args, res, binary_digest()]).encode()
                             ).hexdigest()[:16]
    path = os.path.join(CACHE, key + ".exr")
    if not os.path.exists(path):
        os.makedirs(CACHE, exist_ok=True)
        print(f"  reference {os.path.basename(scene)} {' '.join(args)}", file=sys.stderr)
        render(scene, args + ["-o", path], res=res)
    return path


def radiosity_point(label, scene, solve_args, ref, reps, res):
    """A radiosity solve (median of `reps` of mesh + form factors + solver time) and a render of
    the camera's view from it (median render_ms), with the render's error."""
    os.makedirs(TMP, exist_ok=True)
    solution = os.path.join(TMP, "solution.json")
    stats_path = os.path.join(TMP, "radiosity.json")
    cmd = [BIN, "radiosity", scene_path(scene), "--accel", "bvh", "--no-count", "-o", solution,
           "--stats", stats_path] + solve_args
    solves = []
    for _ in range(reps):
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(stats_path) as f:
            solved = json.load(f)
        t = solved["time"]
        solves.append(t["mesh_ms"] + t["form_factor_ms"] + t["solve_ms"])
    s = render(scene, ["--radiosity", solution], ref, reps, res)
    e = s["error"]
    solve_ms = statistics.median(solves)
    row = {"series": label, "scene": os.path.basename(scene), "args": " ".join(solve_args),
           "ms": solve_ms + s["median_ms"], "solve_ms": solve_ms, "render_ms": s["median_ms"],
           "patches": solved["patches"], "iterations": solved["solver"]["iterations"],
           "residual": solved["solver"]["residual"],
           "rmse": e["rmse"], "rel_mse": e["rel_mse"], "psnr": e["psnr"], "worst": e["worst"],
           "rays": solved["counters"]["rays"]["formfactor"] + sum(s["rays"].values())}
    print(f"  {label:28s} {row['args']:45s} {row['ms']:9.1f} ms  rmse {row['rmse']:.5f}",
          file=sys.stderr)
    return row


def point(label, scene, args, ref, reps, res):
    s = render(scene, args, ref, reps, res)
    e = s["error"]
    row = {"series": label, "scene": os.path.basename(scene), "args": " ".join(args),
           "ms": s["median_ms"], "rmse": e["rmse"], "rel_mse": e["rel_mse"], "psnr": e["psnr"],
           "worst": e["worst"], "rays": sum(s["rays"].values()) if "rays" in s else None}
    print(f"  {label:28s} {row['args']:45s} {row['ms']:9.1f} ms  rmse {row['rmse']:.5f}",
          file=sys.stderr)
    return row


def sweeps(res, max_spp, ref_spp):
    rows = []
    spps = [s for s in [1, 4, 16, 64, 256, 1024] if s <= max_spp]
    reps = lambda spp: 3 if spp <= 64 else 1  # noqa: E731

    # spp sweeps: antialiasing + soft shadows, glossy (importance vs uniform), depth of field.
    for scene, effect, base in [("room_soft", "soft shadows", ["--integrator", "distributed"]),
                                ("glossy", "glossy (importance)", ["--integrator", "distributed"]),
                                ("dof_row", "depth of field", ["--integrator", "distributed"])]:
        ref = reference(scene, base + ["--spp", str(ref_spp)], res)
        for spp in spps:
            rows.append(point(effect, scene, base + ["--spp", str(spp)], ref, reps(spp), res))
        if scene == "glossy":
            for spp in spps:
                rows.append(point("glossy (uniform)", scene, base + ["--spp", str(spp), "--uniform"],
                                  ref, reps(spp), res))
        # Ablation: each effect the plan enables switched off in turn, at 64 spp.
        for off in {"room_soft": ["area_light"], "glossy": ["glossy"],
                    "dof_row": ["depth_of_field"]}[scene]:
            rows.append(point("ablation: full", scene, base + ["--spp", "64"], ref, 3, res))
            rows.append(point(f"ablation: no {off}", scene,
                              base + ["--spp", "64", "--disable", off], ref, 3, res))

    # Reflection map vs traced reflection.
    base = ["--integrator", "distributed"]
    ref = reference("mirror_env", base + ["--spp", str(ref_spp), "--disable", "reflection_map"], res)
    for spp in [1, 16]:
        rows.append(point("reflection traced", "mirror_env",
                          base + ["--spp", str(spp), "--disable", "reflection_map"], ref, 3, res))
        for width in [32, 128, 512]:
            rows.append(point(f"reflection map {width}", "mirror_env",
                              base + ["--spp", str(spp), "--reflection-map-width", str(width)],
                              ref, 3, res))

    # Whitted vs distributed vs path on the box (path reference: the full rendering equation).
    ref = reference("cornell", ["--integrator", "path", "--spp", str(ref_spp), "--max-depth", "10"], res)
    rows.append(point("whitted", "cornell", ["--integrator", "whitted"], ref, 3, res))
    for spp in spps[:-1]:
        rows.append(point("distributed", "cornell", ["--integrator", "distributed", "--spp", str(spp)],
                          ref, reps(spp), res))
        rows.append(point("path", "cornell",
                          ["--integrator", "path", "--spp", str(spp), "--max-depth", "10"], ref,
                          reps(spp), res))
    # Radiosity on the box: the view-independent solve (mesh, form factors, solver) and the
    # Whitted second pass from it, against the same path-traced reference. The path tracer's
    # own points above are its error-time curve.
    for patches in [100, 300, 1000, 3000]:
        rows.append(radiosity_point("radiosity: patches", "cornell",
                                    ["--patches", str(patches), "--rays", "16"], ref, 3, res))
    for rays in [1, 4, 16, 64]:
        rows.append(radiosity_point("radiosity: rays per factor", "cornell",
                                    ["--patches", "1000", "--rays", str(rays)], ref, 3, res))
    for resolution in [8, 16, 32, 64, 128]:
        rows.append(radiosity_point("radiosity: hemicube", "cornell",
                                    ["--patches", "1000", "--hemicube", str(resolution)], ref, 3, res))
    for tolerance in ["0.3", "0.1", "0.03", "0.01", "0.001"]:
        rows.append(radiosity_point("radiosity: progressive tolerance", "cornell",
                                    ["--patches", "1000", "--rays", "16", "--solver", "progressive",
                                     "--tolerance", tolerance], ref, 3, res))
    rows.append(point("ablation: full", "cornell",
                      ["--integrator", "path", "--spp", "64", "--max-depth", "10"], ref, 3, res))
    rows.append(point("ablation: no diffuse", "cornell",
                      ["--integrator", "path", "--spp", "64", "--max-depth", "10", "--disable",
                       "diffuse"], ref, 3, res))

    # Adaptive depth control on the SPD's reflective / refractive scenes (Whitted, exact:
    # reference = depth 10, no cutoff).
    for spd in ["balls-s1", "rings-s1", "gears-s1", "mount-s1"]:
        scene = os.path.join(SPD, spd + ".nff")
        if not os.path.exists(scene):
            print(f"  {spd}: ../shared absent, skipped", file=sys.stderr)
            continue
        ref = reference(scene, ["--max-depth", "10"], res)
        for cutoff in ["0", "0.001", "0.01", "0.1", "0.3"]:
            rows.append(point("cutoff", scene, ["--max-depth", "10", "--cutoff", cutoff], ref, 3, res))
        for depth in range(1, 11):
            rows.append(point("max depth", scene, ["--max-depth", str(depth)], ref, 3, res))
    return rows


def pareto(points):
    best, front = math.inf, []
    for t, e in sorted(points):
        if e < best:
            front.append((t, e))
            best = e
    return front


def halving_cost(rows):
    """Time factor per halving of RMSE from a log-log fit of rmse against time."""
    pts = [(math.log(r["ms"]), math.log(r["rmse"])) for r in rows if r["rmse"] > 0]
    if len(pts) < 2:
        return None, None
    n = len(pts)
    mx, my = sum(p[0] for p in pts) / n, sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    slope = sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else 0.0
    # A slope near 0 or positive: the error does not fall with time (a bias floor, or outliers
    # that more samples keep adding): no finite cost per halving.
    return slope, (2.0 ** (-1.0 / slope) if slope < -0.1 else None)


def plot(rows, scene, out):
    fig, ax = plt.subplots(figsize=(5.5, 4))
    series = sorted({r["series"] for r in rows if r["scene"] == scene and not r["series"].startswith("ablation")})
    allpts = []
    for s in series:
        pts = sorted((r["ms"], r["rmse"]) for r in rows if r["scene"] == scene and r["series"] == s and r["rmse"] > 0)
        if not pts:
            continue
        allpts += pts
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=s, ms=4)
    if not allpts:
        plt.close(fig)
        return None
    front = pareto(allpts)
    ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=2, alpha=0.4, label="Pareto front")
    t0, e0 = min(allpts)
    ts = [t0, max(p[0] for p in allpts)]
    ax.plot(ts, [e0 * (t / t0) ** -0.5 for t in ts], ":", color="grey", label="slope −1/2")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("render time [ms] (median)")
    ax.set_ylabel("RMSE vs reference")
    ax.set_title(scene)
    ax.legend(fontsize=7)
    fig.tight_layout()
    name = f"error_vs_time_{scene.replace('.', '_')}.png"
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)
    return name


def tables(rows, plots, args):
    lines = ["# Accuracy against time", "",
             f"Generated by `/usr/bin/python3 scripts/accuracy.py --res {args.res} --max-spp {args.max_spp}"
             f" --ref-spp {args.ref_spp}` (git {git_rev()}, {os.cpu_count()} cores, `--accel bvh"
             " --no-count`). Times are medians of 3 runs (1 run above 64 spp) of `render_ms`;"
             " errors are against a reference of the same scene rendered at the reference spp"
             " (cached in out/accuracy/cache under a hash of scene, settings and the cullbench binary).", ""]
    lines += ["## Time per halving of the error", "",
              "Slope of log RMSE against log time (Monte Carlo: −0.5) and the time factor that one"
              " halving of the RMSE costs (4× at slope −0.5).", "",
              "| scene | series | points | slope | time × per halving |", "|---|---|---|---|---|"]
    groups = {}
    for r in rows:
        if r["series"].startswith("ablation") or r["series"] in ("cutoff", "max depth", "whitted"):
            continue
        if r["series"].startswith("reflection") or r["series"].startswith("radiosity"):
            continue
        groups.setdefault((r["scene"], r["series"]), []).append(r)
    for (scene, series), rs in groups.items():
        slope, factor = halving_cost(rs)
        if slope is None:
            continue
        lines.append(f"| {scene} | {series} | {len(rs)} | {slope:.2f} | "
                     f"{'%.1f' % factor if factor else '— (error does not fall)'} |")
    lines += ["", "## All points", "",
              "| scene | series | settings | time ms | RMSE | rel MSE | PSNR dB | worst |",
              "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        psnr = "∞" if r["psnr"] is None else f"{r['psnr']:.1f}"
        lines.append(f"| {r['scene']} | {r['series']} | `{r['args']}` | {r['ms']:.1f} | {r['rmse']:.5f}"
                     f" | {r['rel_mse']:.5f} | {psnr} | {r['worst']:.4f} |")
    lines += ["", "## Ablation (64 spp): time saved and error added by switching one effect off", "",
              "| scene | effect off | time ms (full → off) | saved | RMSE (full → off) |", "|---|---|---|---|---|"]
    for scene in sorted({r["scene"] for r in rows}):
        full = [r for r in rows if r["scene"] == scene and r["series"] == "ablation: full"]
        for r in rows:
            if r["scene"] == scene and r["series"].startswith("ablation: no") and full:
                f = full[0]
                lines.append(f"| {scene} | {r['series'][len('ablation: no '):]} | {f['ms']:.1f} → {r['ms']:.1f}"
                             f" | {100 * (1 - r['ms'] / f['ms']):.0f}% | {f['rmse']:.5f} → {r['rmse']:.5f} |")
    lines += radiosity_table(rows)
    lines += ["", "## Plots", ""] + [f"![{p}]({p})" for p in plots if p]
    return "\n".join(lines) + "\n"


def path_time_for(rows, scene, rmse):
    """The path tracer's time to reach `rmse` on `scene`, interpolated log-log between its
    points (None outside them)."""
    pts = sorted((r["rmse"], r["ms"]) for r in rows if r["scene"] == scene and r["series"] == "path")
    for (e0, t0), (e1, t1) in zip(pts, pts[1:]):
        if e0 <= rmse <= e1 and e0 > 0 and e1 > e0:
            f = (math.log(rmse) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0)))
    return None


def radiosity_table(rows):
    rad = [r for r in rows if r["series"].startswith("radiosity")]
    if not rad:
        return []
    lines = ["", "## Radiosity against the path tracer (cornell)", "",
             "Solve = mesh + form factors + solver (view-independent, median of 3), render = the"
             " Whitted second pass of the camera's view from the solution. *Per view of ten* is"
             " solve / 10 + render: one solution serving ten views. *Path, same RMSE* is the path"
             " tracer's time for the same error, interpolated on its curve above (— where the"
             " error lies outside it). The images are small (the --res above): the path tracer's"
             " time grows with the pixels, the solve's does not, so larger images favour"
             " radiosity; its error has the floor of its mesh, which more rays per factor do not"
             " lower.", "",
             "| series | settings | patches | iterations | solve ms | render ms | total ms | per view of ten ms | RMSE | path, same RMSE, ms |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rad:
        path_ms = path_time_for(rows, r["scene"], r["rmse"])
        lines.append(f"| {r['series'][len('radiosity: '):]} | `{r['args']}` | {r['patches']} |"
                     f" {r['iterations']} | {r['solve_ms']:.1f} | {r['render_ms']:.1f} | {r['ms']:.1f} |"
                     f" {r['solve_ms'] / 10 + r['render_ms']:.1f} | {r['rmse']:.5f} |"
                     f" {'%.1f' % path_ms if path_ms else '—'} |")
    return lines


def git_rev():
    try:
        return subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--res", type=int, default=64)
    ap.add_argument("--max-spp", type=int, default=1024)
    ap.add_argument("--ref-spp", type=int, default=2048)
    ap.add_argument("--out", default=RESULTS)
    ap.add_argument("--tables-only", action="store_true",
                    help="redo tables and plots from OUT/results.json without rendering")
    args = ap.parse_args()
    if args.tables_only:
        with open(os.path.join(args.out, "results.json")) as f:
            rows = json.load(f)["rows"]
        plots = [plot(rows, s, args.out) for s in sorted({r["scene"] for r in rows})]
        with open(os.path.join(args.out, "README.md"), "w") as f:
            f.write(tables(rows, plots, args))
        return
    if not os.path.exists(BIN):
        sys.exit(f"{BIN} missing: build first (cmake --build --preset release)")
    os.makedirs(args.out, exist_ok=True)
    rows = sweeps(args.res, args.max_spp, args.ref_spp)
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump({"git": git_rev(), "res": args.res, "ref_spp": args.ref_spp, "rows": rows}, f, indent=1)
    plots = [plot(rows, s, args.out) for s in sorted({r["scene"] for r in rows})]
    with open(os.path.join(args.out, "README.md"), "w") as f:
        f.write(tables(rows, plots, args))


if __name__ == "__main__":
    main()
