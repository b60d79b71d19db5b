"""Shared pieces of the end-to-end CLI checks (check_*.py in this folder): the failure list, check(), run(), the
common arguments and the closing verdict. Standard library only."""
import argparse
import shutil
import subprocess
from pathlib import Path

failures = []


def check(cond, what):
    """Records and prints a failed check; the script goes on to the next one."""
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run_pipe(cmd):
    """Runs cmd with stdout and stderr captured (a pipe, not a terminal)."""
    return subprocess.run(cmd, capture_output=True, text=True)


def run(cmd, expect_rc=0):
    """run_pipe(cmd), checking the exit status."""
    p = run_pipe(cmd)
    check(p.returncode == expect_rc, f"{' '.join(map(str, cmd))}: exit {p.returncode}, expected {expect_rc}; stderr: {p.stderr.strip()}")
    return p


def arguments():
    """Parses --grainproof, --scene, --work and empties the work folder; returns (args, grainproof, work)."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--grainproof", required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    work = Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    return a, a.grainproof, work


def verdict(passed):
    """The exit status: 1 with the number of failed checks, else 0 with the line `passed`."""
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print(passed)
    return 0
