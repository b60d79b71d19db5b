"""CLI behaviour of `grainproof run` / `verify` (tests/cli/CMakeLists.txt): the progress bar appears on a
terminal only (a pty here), never in a pipe or with --quiet; --json; --version; exit codes 0 / 1 / 2.
Standard library only."""
import json
import os
import pty
import shutil
import subprocess
import sys
from pathlib import Path

from cli_checks import arguments, check, run_pipe, verdict


def run_pty(cmd):
    """Runs cmd with stderr on a pseudo-terminal; returns (rc, stdout, what the terminal received)."""
    master, slave = pty.openpty()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=slave)
    os.close(slave)
    seen = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:  # EIO: the child closed its end
            break
        if not chunk:
            break
        seen += chunk
    out = p.stdout.read().decode()
    rc = p.wait()
    os.close(master)
    return rc, out, seen.decode(errors="replace")


def main():
    a, g, work = arguments()

    # 1. a pipe: no bar, no carriage return; the one summary line on stdout
    p = run_pipe([g, "run", a.scene, "--out", str(work / "pipe")])
    check(p.returncode == 0, f"run in a pipe: exit {p.returncode}: {p.stderr}")
    check("\r" not in p.stderr and "ETA" not in p.stderr, f"run in a pipe drew a bar: {p.stderr!r}")
    check(p.stdout.startswith("grainproof run: ") and p.stdout.count("\n") == 1, f"run in a pipe: stdout {p.stdout!r}")

    # 2. a terminal: the bar with ETA, erased at the end (the last thing on the terminal is a bare '\r')
    rc, out, tty = run_pty([g, "run", a.scene, "--out", str(work / "tty")])
    check(rc == 0, f"run on a terminal: exit {rc}")
    check("\rgrainproof run [" in tty and "ETA" in tty and " steps" in tty, f"run on a terminal drew no bar: {tty!r}")
    check(tty.endswith("\r"), f"the bar was not erased: {tty[-80:]!r}")
    check(out.startswith("grainproof run: "), f"run on a terminal: stdout {out!r}")

    # 3. a terminal with --quiet: nothing at all
    rc, out, tty = run_pty([g, "run", a.scene, "--out", str(work / "quiet"), "--quiet"])
    check(rc == 0 and tty == "" and out == "", f"--quiet on a terminal: exit {rc}, stderr {tty!r}, stdout {out!r}")

    # 4. --json: the summary on stdout, as in DIR/summary.json
    p = run_pipe([g, "run", a.scene, "--out", str(work / "json"), "--json"])
    check(p.returncode == 0, f"--json: exit {p.returncode}")
    try:
        j = json.loads(p.stdout)
        on_disk = json.loads((work / "json" / "summary.json").read_text())
        check(j["steps"] == on_disk["steps"] and j["stress"] == on_disk["stress"], "--json differs from summary.json")
    except (ValueError, KeyError) as e:
        check(False, f"--json output is not the summary: {e}: {p.stdout[:200]!r}")

    # 5. --version and exit codes: 0 ok, 1 the run failed, 2 bad input / usage
    p = run_pipe([g, "--version"])
    check(p.returncode == 0 and p.stdout.startswith("grainproof "), f"--version: exit {p.returncode}, {p.stdout!r}")
    (work / "nocases").mkdir()
    bad = work / "bad.toml"
    bad.write_text(Path(a.scene).read_text().replace("[material]", "[material]\nstifness = 1.0"))
    for cmd, rc_expected, what in [
        ([g, "run", str(work / "missing.toml"), "--out", str(work / "m")], 2, "a missing scene file"),
        ([g, "run", str(bad), "--out", str(work / "b")], 2, "an unknown key"),
        ([g, "frobnicate"], 2, "an unknown subcommand"),
        ([g, "run", a.scene], 2, "a missing --out"),
        ([g, "verify", "--case", "no-such-case", "--cases", str(work / "nocases")], 2, "verify with no matching case"),
        ([g, "run", a.scene, "--out", "/proc/grainproof-cannot-write-here"], 1, "a run that cannot write its output"),
    ]:
        p = run_pipe(cmd)
        check(p.returncode == rc_expected, f"{what}: exit {p.returncode}, expected {rc_expected}; stderr {p.stderr.strip()!r}")
        check(p.stderr.strip().startswith("grainproof") and p.stderr.count("\n") >= 1, f"{what}: the error line {p.stderr!r}")
    p = run_pipe([g, "frobnicate"])
    check("'frobnicate'" in p.stderr and "analyze" in p.stderr, f"an unknown subcommand: the message should name it and the known ones: {p.stderr!r}")
    p = run_pipe([g, "run", str(bad), "--out", str(work / "b")])
    check("stifness" in p.stderr and "stiffness" in p.stderr and str(bad) in p.stderr,
          f"an unknown key: the message should name the file, the key and the suggestion: {p.stderr!r}")

    rc = verdict("all CLI behaviour checks passed")
    if rc == 0:
        shutil.rmtree(work, ignore_errors=True)
    return rc


if __name__ == "__main__":
    sys.exit(main())
