#!/usr/bin/python3
"""Cone tracing against ray tracing: `scripts/cone_accuracy.py --out DIR [--res N]`.

Renders SPD scenes at small sizes and the room with an area light with one cone per pixel
(`--integrator cone`) and with ray tracing (Whitted; distributed for the area light) at 1, 4,
16 and 64 rays per pixel, each against the same ray tracer at --ref-spp rays per pixel (cached,
as scripts/accuracy.py caches its references), through the
cullbench CLI (`render --reference`: RMS error and worst pixel; median render_ms of 3 runs,
--no-count). Writes DIR/accuracy.md, DIR/accuracy.json and, for the scene where the
coverage-fraction rule shows most, the cone render beside its reference as PNG.
Run with Debian's python3: /usr/bin/python3 scripts/cone_accuracy.py --out results/cone
"""

import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import accuracy as acc  # noqa: E402

# SPD scenes (point lights: Whitted is their ray tracer) and the room with an area light (soft
# shadows: distributed ray tracing, 16 light samples per hit, is its ray tracer).
SCENES = ["balls-s2", "gears-s1", "mount-s3", "rings-s2", "teapot-s6", "tetra-s4", "room_soft"]
RAY_SPPS = [1, 4, 16, 64]
SHOWN = "teapot-s6"  # a triangle mesh: the rule's leak along edges


def scene_file(scene):
    return acc.scene_path(scene) if scene == "room_soft" else os.path.join(acc.SPD, scene + ".nff")


def rays_args(scene):
    return ["--integrator", "distributed"] if scene == "room_soft" else []


def rows_for(scene, res, ref_spp):
    path = scene_file(scene)
    ref = acc.reference(path, rays_args(scene) + ["--spp", str(ref_spp)], res)
    rows = [acc.point("cone", path, ["--integrator", "cone"], ref, 3, res)]
    for spp in RAY_SPPS:
        rows.append(acc.point(f"rays x{spp}", path, rays_args(scene) + ["--spp", str(spp)], ref, 3, res))
    for r in rows:
        r["scene"] = scene
    return rows, ref


def table(rows, res, ref_spp):
    lines = [
        "# Cone tracing against ray tracing",
        "",
        f"`scripts/cone_accuracy.py`: each SPD scene at {res}x{res}, one cone per pixel "
        f"(`--integrator cone`) and Whitted ray tracing at {', '.join(map(str, RAY_SPPS))} rays "
        f"per pixel, against the same ray tracer at {ref_spp} rays per pixel: Whitted on the SPD "
        "scenes (point lights: antialiasing only), distributed ray tracing on room_soft (an area "
        "light: soft shadows, 16 light samples per hit, against the cone integrator's one shadow "
        "cone). Error: RMS over pixels and channels, and the worst pixel's mean |difference|; "
        "time: median render_ms of 3 runs, --no-count, default bvh, all threads.",
        "",
        "| scene | renderer | ms | RMS error | worst pixel | error x time vs 1 ray |",
        "|---|---|---:|---:|---:|---:|",
    ]
    for scene in SCENES:
        mine = [r for r in rows if r["scene"] == scene]
        base = next(r for r in mine if r["series"] == "rays x1")
        for r in mine:
            merit = (r["rmse"] * r["ms"]) / (base["rmse"] * base["ms"])
            lines.append(f"| {scene} | {r['series']} | {r['ms']:.1f} | {r['rmse']:.4f} | "
                         f"{r['worst']:.3f} | {merit:.2f} |")
    lines.append("")
    return "\n".join(lines)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True)
    p.add_argument("--res", type=int, default=128)
    p.add_argument("--ref-spp", type=int, default=256)
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for scene in SCENES:
        mine, ref = rows_for(scene, a.res, a.ref_spp)
        rows += mine
        if scene == SHOWN:
            path = scene_file(scene)
            for name, args in [("cone", ["--integrator", "cone"]), ("reference", ["--spp", str(a.ref_spp)])]:
                subprocess.run([acc.BIN, "render", path, "--res", str(a.res), str(a.res), "--no-count",
                                "-o", os.path.join(a.out, f"{scene}-{name}.png")] + args,
                               check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(a.out, "accuracy.json"), "w") as f:
        json.dump(rows, f, indent=1)
        f.write("\n")
    with open(os.path.join(a.out, "accuracy.md"), "w") as f:
        f.write(table(rows, a.res, a.ref_spp))


if __name__ == "__main__":
    main()
