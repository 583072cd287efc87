"""The provenance header of a committed result's README, which scripts/reproduce writes.

A README is the header (commit, date, CPU, threads, the exact command), a marker line, then the
hand-written text, which regeneration keeps. The header's lines are markdown list items whose
keys (`commit:`, `date:`, ...) this module also reads back for `scripts/reproduce --status`."""

import datetime
import os
import re
import subprocess

MARKER = "<!-- end of the provenance that scripts/reproduce writes; hand-written text below -->"
HEADER_NOTE = ("<!-- scripts/reproduce writes the lines down to the marker below: "
               "do not edit them -->")
COMMIT_LINE = re.compile(r"^\* commit: `?([0-9a-f]{4,40}|unknown)`?")
RUN_TIME_LINE = re.compile(r"^\* run time: (\d+) s")


def git(root, *args):
    """git's stdout, stripped, or None when git fails (no git, not a repository, bad commit)."""
    try:
        done = subprocess.run(["git", "-C", root, *args], capture_output=True, text=True)
    except OSError:
        return None
    return done.stdout.strip() if done.returncode == 0 else None


def tree_commit(root):
    """HEAD's short hash, plus " dirty" when tracked files outside results/ differ from it."""
    head = git(root, "rev-parse", "--short", "HEAD")
    if head is None:
        return "unknown"
    changes = git(root, "status", "--porcelain", "--untracked-files=no", "--", ".", ":!results")
    return head + (" dirty" if changes else "")


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def thread_count():
    return len(os.sched_getaffinity(0))


def header(name, commit, commands, output, seconds, kept=(), load=None):
    """The header lines of a result made now by `scripts/reproduce NAME` at COMMIT in SECONDS;
    KEPT are the patterns of the old result's files that were copied in before the commands ran;
    LOAD is the (lowest, highest) one-minute load average seen while the commands ran."""
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = [HEADER_NOTE,
             f"* command: `scripts/reproduce {name}` "
             "(its commands below, from scripts/results_manifest.json)",
             f"* commit: {commit}",
             f"* date: {date}",
             f"* cpu: {cpu_model()}",
             f"* threads: {thread_count()}",
             f"* run time: {seconds:.0f} s",
             *([load_line(load)] if load else []),
             f"* commands, run from the repository's root with OUT a temporary {output_kind(output)}"
             f" that then replaces {output} and WORK a scratch folder:",
             ""]
    lines += ["      " + c for c in commands]
    if kept:
        names = ", ".join(f"`{k}`" for k in kept)
        lines += ["", f"  with the old result's {names} copied into OUT first."]
    return "\n".join(lines) + "\n\n" + MARKER + "\n"


def load_line(load):
    low, high = load
    return (f"* load: one-minute load average {low:.1f} to {high:.1f} during the run "
            f"(the run's own busy threads count; above them, other work shared the machine)")


def output_kind(output):
    return "file" if output.endswith(".md") else "folder"


def split(text):
    """(header, body) of a README's text; a README without the marker is all body."""
    at = text.find(MARKER + "\n")
    if at < 0:
        return "", text
    return text[:at], text[at + len(MARKER) + 1:]


def recorded_commit(text):
    """The commit a README's header names ("abc1234", "abc1234 dirty"), or None without one."""
    head, _ = split(text)
    for line in head.splitlines():
        m = COMMIT_LINE.match(line)
        if m:
            return m.group(1), "dirty" in line[m.end():m.end() + 8]
    return None, False


def recorded_seconds(text):
    """The run time a README's header gives, in seconds, or None."""
    head, _ = split(text)
    for line in head.splitlines():
        m = RUN_TIME_LINE.match(line)
        if m:
            return int(m.group(1))
    return None
