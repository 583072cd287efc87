#!/usr/bin/python3
"""Reading a sweep's flat CSV (results/<experiment>/<experiment>.csv) for tables.py and
plots.py: typed rows, the path of the CSV given a folder or file, and the grouping helpers."""

import csv
import json
import math
import os
import sys

NUMERIC = {"size", "primitives", "rays", "threads", "build_ms", "bytes", "time_ms", "time_ms_min",
           "time_ms_max", "time_ms_stddev", "repetitions", "mrays_per_s", "speedup_brute",
           "speedup_baseline", "count_ms", "count_overhead", "mismatches", "t_mismatches", "prim_tests_per_ray",
           "bound_tests_per_ray", "steps_per_ray", "nodes", "depth", "sah_cost", "epo", "leaves",
           "mean_leaf_size"}


def csv_path(results):
    """RESULTS may be the folder results/<name>/ or the CSV itself."""
    if os.path.isdir(results):
        name = os.path.basename(os.path.normpath(results))
        path = os.path.join(results, name + ".csv")
        if not os.path.exists(path):
            found = [f for f in os.listdir(results)
                     if f.endswith(".csv") and not f.endswith(".by_query.csv")]
            if len(found) != 1:
                sys.exit(f"{results}: expected one results CSV, found {found}")
            path = os.path.join(results, found[0])
        return path
    return results


def load(results):
    path = csv_path(results)
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")
    for r in rows:
        for k in NUMERIC:
            v = r.get(k, "")
            r[k] = float(v) if v not in ("", None) else None
    return path, rows


RAY_COUNTERS = ("eye", "shadow", "reflection", "refraction", "light_sample", "glossy", "diffuse",
                "shadow_segment")
BOUND_COUNTERS = ("bound_box", "bound_sphere")
PRIM_COUNTERS = ("prim_sphere", "prim_polygon", "prim_triangle", "prim_cone")


def load_by_query(csv_file):
    """The counters per query type beside CSV_FILE (<experiment>.by_query.csv), one row per cell
    and query type, with the sums `rays`, `bound` and `prim`; [] when the sweep wrote none."""
    path = os.path.splitext(csv_file)[0] + ".by_query.csv"
    if not os.path.exists(path):
        return []
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")
    for n, r in enumerate(rows, start=2):
        try:
            total = lambda names: sum(int(r[k]) for k in names)  # noqa: E731
            r["rays"], r["bound"], r["prim"] = total(RAY_COUNTERS), total(BOUND_COUNTERS), total(PRIM_COUNTERS)
            r["node"] = int(r["node"])
        except (KeyError, TypeError, ValueError) as e:
            sys.exit(f"{path}:{n}: not a by_query row ({e!r})")
    return rows


def repetition_times(csv_file):
    """The sweep's JSON beside CSV_FILE (same name, .json): cell -> {repetition index: time}.
    An interleaved sweep runs repetition k of every cell of a scene, workload and thread count
    in one round, so equal indices ran side by side."""
    path = os.path.splitext(csv_file)[0] + ".json"
    try:
        with open(path) as f:
            runs = json.load(f)["benchmarks"]
    except OSError as e:
        sys.exit(f"{path}: {e.strerror} (--paired needs the sweep's JSON beside its CSV)")
    except (ValueError, KeyError) as e:
        sys.exit(f"{path}: not a sweep's JSON ({e})")
    times = {}
    for run in runs:
        if run.get("run_type") != "iteration" or "repetition_index" not in run:
            continue
        cell = run["run_name"].split("/min_time:")[0]
        times.setdefault(cell, {})[int(run["repetition_index"])] = float(run["real_time"])
    return times


def ok(rows):
    return [r for r in rows if r["status"] == "ok"]


def time_per_ray_ns(r):
    if r["time_ms"] is None or not r["rays"]:
        return None
    return r["time_ms"] * 1e6 / r["rays"]


def label(r):
    return r["strategy"] + (":" + r["variant"] if r["variant"] else "")


def parse_variant(text):
    """"builder=median,leaf_size=2" -> {"builder": "median", "leaf_size": "2"}."""
    out = {}
    for part in filter(None, text.split(",")):
        k, _, v = part.partition("=")
        out[k] = v
    return out


def as_number(v):
    try:
        x = float(v)
        return x if math.isfinite(x) else None
    except ValueError:
        return None


def unique(seq):
    seen, out = set(), []
    for x in seq:
        if x not in seen:
            seen.add(x)
            out.append(x)
    return out
