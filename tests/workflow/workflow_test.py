#!/usr/bin/python3
"""The Snakemake workflow (scripts/workflow/Snakefile) end to end on an experiment:

    workflow_test.py CULLBENCH SOURCE_DIR [--experiment FILE] [--profile DIR] [--no-kill]

Starts the workflow, SIGKILLs it and its running shards (the whole process group) once some
shards are finished, restarts it, and checks that no finished shard ran again, that every
shard's folder is there, and that the merged CSV's counts equal those of a plain
`cullbench sweep` of the same experiment, with its tables and plots written. With --profile
(e.g. scripts/workflow/profiles/slurm) the shards go through that profile's executor.
Exit 77 (CTest's skip) with a message when snakemake (or, with a SLURM profile, sbatch) is absent."""

import argparse
import csv
import json
import os
import pwd
import shutil
import signal
import subprocess
import sys
import tempfile
import time

TIMING_COLUMNS = {"build_ms", "time_ms", "time_ms_min", "time_ms_max", "time_ms_stddev", "mrays_per_s",
                  "speedup_brute", "speedup_baseline", "count_ms", "count_overhead"}


def counts(path):
    """The CSV's rows without the columns that differ between two runs of the same cells."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [{k: v for k, v in r.items() if k not in TIMING_COLUMNS} for r in rows]


def finished_shards(work):
    """Shard id -> (inode, mtime_ns) of its shard.json, for every complete shard folder."""
    out = {}
    for name in os.listdir(work) if os.path.isdir(work) else []:
        manifest = os.path.join(work, name, "shard.json")
        if os.path.isfile(manifest) and not name.endswith(".partial"):
            st = os.stat(manifest)
            out[name] = (st.st_ino, st.st_mtime_ns)
    return out


def check_cluster():
    """Exits 77 unless a SLURM cluster answers; uses scripts/slurm-local's when SLURM_CONF is unset."""
    if not shutil.which("sbatch"):
        print("workflow_test: skipped: sbatch is not installed (scripts/slurm-local start installs and starts a cluster)")
        sys.exit(77)
    local = os.path.join(os.environ.get("CB_SLURM_DIR", "/tmp/cullbench-slurm"), "etc", "slurm.conf")
    if "SLURM_CONF" not in os.environ and os.path.exists(local):
        os.environ["SLURM_CONF"] = local
    # Snakemake's SLURM executor reads $USER (for sacct); a container's shell may not set it.
    os.environ.setdefault("USER", pwd.getpwuid(os.getuid()).pw_name)
    if subprocess.run(["sinfo", "-h"], capture_output=True).returncode != 0:
        print("workflow_test: skipped: no SLURM cluster answers sinfo (scripts/slurm-local start)")
        sys.exit(77)


def completed_shard_jobs(since):
    """The shard jobs sacct lists as COMPLETED since `since` (a time.time())."""
    start = time.strftime("%Y-%m-%dT%H:%M:%S", time.localtime(since - 1))
    out = subprocess.run(["sacct", "-X", "-n", "-P", "-S", start, "-o", "JobName,State"], check=True,
                         capture_output=True, text=True).stdout
    return sum(1 for line in out.splitlines() if line.startswith("snakejob_shard") and line.endswith("|COMPLETED"))


def fail(message):
    print(f"workflow_test: FAILED: {message}", file=sys.stderr)
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cullbench")
    ap.add_argument("source_dir")
    ap.add_argument("--experiment", default="experiments/quick.json")
    ap.add_argument("--profile", help="a Snakemake profile folder (relative to SOURCE_DIR)")
    ap.add_argument("--no-kill", action="store_true", help="run once, without the kill and restart")
    ap.add_argument("--keep", action="store_true", help="keep the scratch folder (logs, shards) and print its path")
    args = ap.parse_args()
    snakemake = shutil.which("snakemake")
    if not snakemake:
        print("workflow_test: skipped: snakemake is not installed (scripts/setup installs it)")
        sys.exit(77)
    slurm = bool(args.profile and "slurm" in args.profile)
    if slurm:
        check_cluster()

    os.chdir(args.source_dir)
    experiment, cullbench = os.path.abspath(args.experiment), os.path.abspath(args.cullbench)
    tmp = tempfile.mkdtemp(prefix="cb_workflow_")
    try:
        out, work = os.path.join(tmp, "results"), os.path.join(tmp, "shards")
        # --directory: Snakemake's own state (.snakemake/, its lock) lives in the scratch folder.
        cmd = [snakemake, "-s", os.path.abspath("scripts/workflow/Snakefile"), "--directory", tmp,
               "--cores", "2", "--config", f"experiment={experiment}", f"cullbench={cullbench}",
               f"out={out}", f"work={work}"]
        if args.profile:
            cmd += ["--profile", os.path.abspath(args.profile)]
        shards = subprocess.run([cullbench, "sweep", experiment, "--plan"], check=True,
                                capture_output=True, text=True).stdout.split("\n")
        total = sum(1 for s in shards if s.strip())
        log = open(os.path.join(tmp, "snakemake.log"), "w")
        started = time.time()

        before = {}
        if not args.no_kill:
            # A process group of its own, so that one SIGKILL takes the workflow and its shards.
            first = subprocess.Popen(cmd, stdout=log, stderr=log, start_new_session=True)
            deadline = time.time() + 600
            while len(finished_shards(work)) < max(1, total // 3) and first.poll() is None and time.time() < deadline:
                time.sleep(0.05)
            if first.poll() is not None:
                fail(f"the workflow ended (exit {first.returncode}) before it could be killed; see {log.name}")
            os.killpg(first.pid, signal.SIGKILL)
            first.wait()
            if slurm:
                # Cluster jobs outlive the workflow: cancel its shards and wait until they are
                # gone (a job cancelled after its shard's rename but before its own end is not
                # finished: Snakemake's job step removes the output of a job that did not end).
                subprocess.run(["scancel", "--user", os.environ["USER"]], check=False)
                wait_until = time.time() + 120
                while subprocess.run(["squeue", "-h", "-u", os.environ["USER"]], capture_output=True,
                                     text=True).stdout.strip() and time.time() < wait_until:
                    time.sleep(0.2)
            before = finished_shards(work)
            print(f"workflow_test: killed with {len(before)} of {total} shards finished")

            # The restart of docs/cluster.md: a SIGKILLed Snakemake leaves its lock behind, and
            # marks as incomplete the shards whose jobs it had not yet seen end, even those
            # whose folders are complete; touching those folders marks them done.
            subprocess.run(cmd + ["--unlock"], stdout=log, stderr=log, check=True)
            if before:
                subprocess.run(cmd + ["--touch", "--rerun-incomplete"] + [os.path.join(work, s) for s in before],
                               stdout=log, stderr=log, check=True)
        restart = subprocess.run(cmd + ["--rerun-incomplete"], stdout=log, stderr=log)
        log.close()
        if restart.returncode != 0:
            fail(f"the restarted workflow failed (exit {restart.returncode}); log: {open(log.name).read()[-3000:]}")
        after = finished_shards(work)
        if len(after) != total:
            fail(f"{len(after)} of {total} shard folders after the restart")
        rerun = [s for s, stamp in before.items() if after.get(s) != stamp]
        if rerun:
            fail(f"finished shards ran again after the restart: {rerun}; log: {open(log.name).read()[-6000:]}")
        leftovers = [n for n in os.listdir(work) if n.endswith(".partial")]
        if leftovers:
            fail(f"partial shard folders left: {leftovers}")
        accounted = ""
        if slurm:
            # Each shard ran as a job: those finished before the kill and those after the restart.
            jobs = completed_shard_jobs(started)
            if jobs < total - len(before) or jobs == 0:
                fail(f"sacct lists {jobs} completed shard jobs, {total - len(before)} at least expected")
            accounted = f", {jobs} completed shard jobs in sacct"

        with open(experiment) as f:
            name = json.load(f).get("name", os.path.splitext(os.path.basename(experiment))[0])
        plain = os.path.join(tmp, "plain")
        subprocess.run([cullbench, "sweep", experiment, "--out", plain], check=True,
                       stdout=subprocess.DEVNULL)
        merged_rows, plain_rows = counts(os.path.join(out, f"{name}.csv")), counts(os.path.join(plain, f"{name}.csv"))
        if merged_rows != plain_rows:
            diff = [(a["cell"], k) for a, b in zip(merged_rows, plain_rows) for k in a if a[k] != b.get(k)]
            fail(f"merged counts differ from a plain sweep ({len(merged_rows)} vs {len(plain_rows)} rows; first {diff[:5]})")
        for target in ("tables.md", "plots"):
            if not os.path.exists(os.path.join(out, target)):
                fail(f"{target} not written")
        print(f"workflow_test: {total} shards, {len(merged_rows)} cells: merged counts equal a plain sweep's"
              f" ({len(before)} shards kept across the kill{accounted})")
    finally:
        if args.keep:
            print(f"workflow_test: kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
