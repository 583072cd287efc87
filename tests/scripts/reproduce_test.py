#!/usr/bin/python3
"""scripts/reproduce: the repository's manifest declares exactly the entries of results/, --status
and --dry-run work on the repository, and on a made-up repository in a temporary folder a
failing command leaves the old result as it was, a successful run writes the provenance header
and keeps the hand-written text, and --status tells a current result from a stale one."""

import contextlib
import importlib.machinery
import importlib.util
import io
import json
import os
import signal
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCRIPT = os.path.join(ROOT, "scripts", "reproduce")
MANIFEST = os.path.join(ROOT, "scripts", "results_manifest.json")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import provenance  # noqa: E402


def load_script():
    loader = importlib.machinery.SourceFileLoader("reproduce", SCRIPT)
    module = importlib.util.module_from_spec(importlib.util.spec_from_loader("reproduce", loader))
    loader.exec_module(module)
    return module


SCRIPT_MODULE = load_script()


def reproduce(*args):
    """scripts/reproduce ARGS run in this process (a Python start per call would be most of the
    suite's time): its exit code, stdout and stderr."""
    out, err = io.StringIO(), io.StringIO()
    saved_argv = sys.argv
    saved_signals = {s: signal.getsignal(s) for s in (signal.SIGTERM, signal.SIGPIPE)}
    sys.argv, code = ["reproduce", *args], 0
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            SCRIPT_MODULE.main()
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else 1
        if isinstance(e.code, str):
            err.write(e.code + "\n")
    finally:
        sys.argv = saved_argv
        for s, handler in saved_signals.items():
            signal.signal(s, handler)
    return subprocess.CompletedProcess(args, code, out.getvalue(), err.getvalue())


def git(repo, *args):
    subprocess.run(["git", "-C", repo, "-c", "user.name=t", "-c", "user.email=t@t", *args],
                   check=True, capture_output=True)


class RepositoryManifestTest(unittest.TestCase):
    def test_manifest_declares_every_result_and_nothing_else(self):
        with open(MANIFEST) as f:
            outputs = sorted(t["output"] for t in json.load(f)["targets"])
        entries = os.listdir(os.path.join(ROOT, "results"))
        present = sorted("results/" + e for e in entries if not e.startswith("."))
        self.assertEqual(outputs, present)

    def test_status_lists_every_target(self):  # as the command itself, which CI runs
        done = subprocess.run([SCRIPT, "--status"], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(MANIFEST) as f:
            names = [t["name"] for t in json.load(f)["targets"]]
        self.assertEqual([line.split()[0] for line in done.stdout.splitlines()], names)

    def test_dry_run_prints_the_commands(self):
        with open(MANIFEST) as f:
            stability = next(t for t in json.load(f)["targets"] if t["name"] == "stability")
        done = reproduce("--dry-run", "stability")
        self.assertEqual(done.returncode, 0, done.stderr)
        for command in stability["commands"]:
            self.assertIn(command, done.stdout)

    def test_unknown_target_is_refused(self):
        done = reproduce("--dry-run", "no-such-result")
        self.assertNotEqual(done.returncode, 0)
        self.assertIn("no-such-result", done.stderr)


class MadeUpRepositoryTest(unittest.TestCase):
    """A git repository with one result, results/r, whose second command fails when FAIL is set."""

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.repo = self.dir.name
        os.makedirs(os.path.join(self.repo, "results", "r"))
        os.makedirs(os.path.join(self.repo, "code"))
        self.write("code/x.txt", "1\n")
        self.write("results/r/README.md", "# r\n\nhand-written text\n")
        self.write("results/r/data.txt", "old\n")
        self.manifest = os.path.join(self.repo, "manifest.json")
        self.write("manifest.json", json.dumps({"targets": [{
            "name": "r", "output": "results/r", "depends": ["code"],
            "commands": ["cat code/x.txt > $OUT/data.txt", "exit ${FAIL:-0}"]}]}))
        git(self.repo, "init", "-q")
        git(self.repo, "add", ".")
        git(self.repo, "commit", "-q", "-m", "one")

    def tearDown(self):
        self.dir.cleanup()

    def write(self, path, text):
        with open(os.path.join(self.repo, path), "w") as f:
            f.write(text)

    def read(self, path):
        with open(os.path.join(self.repo, path)) as f:
            return f.read()

    def run_r(self, *args, fail=False):
        os.environ.pop("FAIL", None)
        if fail:
            os.environ["FAIL"] = "3"
        try:
            return reproduce("--manifest", self.manifest, *args)
        finally:
            os.environ.pop("FAIL", None)

    def test_a_failing_command_leaves_the_old_result(self):
        done = self.run_r("r", fail=True)
        self.assertEqual(done.returncode, 1)
        self.assertIn("command 2 exited with 3", done.stderr)
        self.assertEqual(self.read("results/r/data.txt"), "old\n")
        self.assertEqual(self.read("results/r/README.md"), "# r\n\nhand-written text\n")
        self.assertEqual(os.listdir(os.path.join(self.repo, "out", "reproduce")), ["r.log"])

    def test_a_run_writes_the_header_keeps_the_text_and_status_follows_the_code(self):
        for _ in range(2):  # the second run replaces the first one's header, not adds to it
            done = self.run_r("r")
            self.assertEqual(done.returncode, 0, done.stderr)
        readme = self.read("results/r/README.md")
        head, body = provenance.split(readme)
        self.assertEqual(body, "# r\n\nhand-written text\n")
        commit = subprocess.run(["git", "-C", self.repo, "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True).stdout.strip()
        self.assertEqual(provenance.recorded_commit(readme), (commit, False))
        self.assertIn("cat code/x.txt > $OUT/data.txt", head)
        self.assertIn("scripts/reproduce r", head)
        self.assertEqual(self.read("results/r/data.txt"), "1\n")
        self.assertIsNotNone(provenance.recorded_seconds(readme))
        self.assertRegex(head, r"\* load: one-minute load average \d+\.\d to \d+\.\d during the run")
        self.assertIn("(its last run, from its README)", self.run_r("--list").stdout)
        git(self.repo, "commit", "-q", "-am", "result")
        self.assertIn(" current", self.run_r("--status").stdout)
        self.write("code/x.txt", "2\n")
        git(self.repo, "commit", "-q", "-am", "code")
        done = self.run_r("--status")
        self.assertEqual(done.returncode, 0)
        self.assertIn("stale: 1 later commit changes code", done.stdout)
        git(self.repo, "checkout", "-q", "-b", "side")  # a commit that HEAD's history lacks
        git(self.repo, "commit", "-q", "--allow-empty", "-m", "side")
        side = subprocess.run(["git", "-C", self.repo, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True).stdout.strip()
        git(self.repo, "checkout", "-q", "-")
        self.write("results/r/README.md", readme.replace(commit, side))
        self.assertIn("not in HEAD's history", self.run_r("--status").stdout)

    def test_an_undeclared_result_breaks_the_manifest(self):
        os.makedirs(os.path.join(self.repo, "results", "extra"))
        done = self.run_r("--status")
        self.assertEqual(done.returncode, 2)
        self.assertIn("results/extra is not declared", done.stderr)


if __name__ == "__main__":
    unittest.main()
