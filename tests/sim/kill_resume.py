"""Kill-resume test of `grainproof run` (registered in tests/cli/hardening.cmake, label quick). Standard library only.

A checkpointed run (--checkpoint-every 1e-3: 20 checkpoints, the relaxation spans the first three) of
tests/sim/kill_resume.toml is killed with SIGKILL at three moments (right after its first checkpoint, in the
relaxation; after checkpoint 8, in the loading phase; after checkpoint 14, and its resumed run killed a second time
three checkpoints later), each then continued with `grainproof run --resume`. Checked:
  * at the moment of each kill nothing looks complete: no summary.json, no NAME.ene / .fstat / .data / .pvd
    (the time series grow as NAME.<ext>.part, lib/io/atomic_file.hpp); each .part time series is a strict prefix
    of the uninterrupted run's file; every other file is checkpoint.bin, another *.part (an atomic write that
    was cut), or a complete VTK snapshot equal byte for byte to the uninterrupted run's file of that name;
  * after the resume the directory holds exactly the files of an uninterrupted run (made without checkpoints),
    each identical byte for byte, except the one wall-time field of summary.json, "wall_seconds" (its value is
    replaced by a placeholder on both sides; the rest of the file is compared byte for byte).
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

failures = []
NAME = "grainproof"  # output.name of the scene (the default)
FINAL = ["summary.json", f"{NAME}.ene", f"{NAME}.fstat", f"{NAME}.data", f"{NAME}.pvd"]
SERIES = [f"{NAME}.ene", f"{NAME}.fstat", f"{NAME}.data"]
WAIT_LIMIT_S = 600  # a run under the sanitizers on a loaded machine is slow; this only stops a hung test


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what, flush=True)


def files_of(d):
    return {p.name: p.read_bytes() for p in sorted(Path(d).iterdir()) if p.is_file()}


def mask_wall_seconds(b, where):
    """summary.json with its one wall-time field's value replaced; checks that there is exactly one."""
    s, n = re.subn(rb'"wall_seconds": [-+0-9.eE]+', b'"wall_seconds": WALL', b)
    check(n == 1, f"{where}: {n} \"wall_seconds\" fields, expected 1")
    return s


def checkpoint_phase(d):
    """The checkpoint's phase byte (lib/sim/run_scene.cpp, SceneWriter::checkpoint: 8 bytes of magic, then 0
    during the relaxation, 1 in the loading phase)."""
    b = (Path(d) / "checkpoint.bin").read_bytes()
    return "relaxation" if b[8] == 0 else "loading"


def start(cmd):
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)


def inode(ck):
    """The identity of the file now at ck (inode and modification time), None if there is none."""
    try:
        st = ck.stat()
        return (st.st_ino, st.st_mtime_ns)
    except FileNotFoundError:
        return None


def kill_after_checkpoints(proc, d, k, last):
    """Polls DIR/checkpoint.bin; after the k-th new checkpoint (each is a new file renamed into place, so a new
    inode; `last`: inode(...) of the file there before the run started) sends SIGKILL. Returns True when the run was killed
    mid-run."""
    ck = Path(d) / "checkpoint.bin"
    seen = 0
    t0 = time.monotonic()
    while seen < k:
        if proc.poll() is not None:
            out, err = proc.communicate()
            check(False, f"{d}: the run ended (exit {proc.returncode}) after {seen} of {k} checkpoints, before the kill; "
                         f"make the scene longer. stderr: {err.decode().strip()}")
            return False
        ino = inode(ck)
        if ino is not None and ino != last:
            seen, last = seen + 1, ino
        if time.monotonic() - t0 > WAIT_LIMIT_S:
            proc.kill()
            proc.communicate()
            check(False, f"{d}: no {k} checkpoints within {WAIT_LIMIT_S} s")
            return False
        time.sleep(0.001)
    proc.send_signal(signal.SIGKILL)
    proc.communicate()
    check(proc.returncode == -signal.SIGKILL, f"{d}: exit {proc.returncode} after SIGKILL (expected killed by signal 9)")
    return proc.returncode == -signal.SIGKILL


def nothing_looks_complete(d, ref, moment):
    """The state a SIGKILL left: only partial-marked files, the checkpoint and complete VTK snapshots."""
    got = files_of(d)
    for f in FINAL:
        check(f not in got, f"{moment}: {f} exists at the kill (looks complete before the run is)")
    check("checkpoint.bin" in got, f"{moment}: no checkpoint.bin after the kill")
    for f in SERIES:
        part = got.get(f + ".part")
        check(part is not None, f"{moment}: no {f}.part")
        if part is not None:
            check(len(part) < len(ref[f]) and ref[f].startswith(part),
                  f"{moment}: {f}.part ({len(part)} bytes) is not a strict prefix of the complete file ({len(ref[f])} bytes)")
    for f, b in got.items():
        if f.endswith(".part") or f == "checkpoint.bin":
            continue
        if f.endswith(".vtu") or f.endswith(".vtp"):
            check(ref.get(f) == b, f"{moment}: {f} exists but is not the complete snapshot of the uninterrupted run")
        else:
            check(False, f"{moment}: unexpected file {f} at the kill")
    n_vtk = sum(1 for f in got if f.endswith(".vtu"))
    return n_vtk


def same_as_reference(d, ref, moment):
    got = files_of(d)
    check(sorted(got) == sorted(ref), f"{moment}: files after the resume {sorted(set(got) ^ set(ref))} differ from the uninterrupted run's")
    for f in sorted(set(got) & set(ref)):
        a, b = ref[f], got[f]
        if f == "summary.json":
            a, b = mask_wall_seconds(a, f"reference {f}"), mask_wall_seconds(b, f"{moment} {f}")
        check(a == b, f"{moment}: {f} differs from the uninterrupted run's ({len(b)} vs {len(a)} bytes)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grainproof", required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--checkpoint-every", default="1e-3", help="s of simulated time between checkpoints")
    a = ap.parse_args()
    g, work = a.grainproof, Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)

    t0 = time.monotonic()
    rd = work / "uninterrupted"
    p = subprocess.run([g, "run", a.scene, "--out", str(rd), "-q"], capture_output=True, text=True)
    check(p.returncode == 0, f"uninterrupted run: exit {p.returncode}: {p.stderr.strip()}")
    if p.returncode != 0:
        return 1
    ref = files_of(rd)
    run_s = time.monotonic() - t0
    print(f"uninterrupted run: {len(ref)} files in {run_s:.2f} s", flush=True)

    ckpt = ["--checkpoint-every", a.checkpoint_every]
    # (name, checkpoints to wait for before each kill, phase the resumed-from checkpoint must be in)
    scenarios = [("kill after the first checkpoint", [1], "relaxation"),
                 ("kill after checkpoint 8", [8], "loading"),
                 ("kill after checkpoint 14, resume, kill after 3 more", [14, 3], "loading")]
    for name, kills, phase in scenarios:
        d = work / re.sub(r"[^a-z0-9]+", "_", name)
        ok = True
        for i, k in enumerate(kills):
            before = inode(d / "checkpoint.bin")
            proc = start([g, "run", a.scene, "--out", str(d), "-q"] + (["--resume"] if i > 0 else []) + ckpt)
            moment = f"{name} (kill {i + 1})"
            if not kill_after_checkpoints(proc, d, k, before):
                ok = False
                break
            n_vtk = nothing_looks_complete(d, ref, moment)
            got_phase = checkpoint_phase(d)
            if i == 0:
                check(got_phase == phase, f"{moment}: resuming from a checkpoint in the {got_phase}, meant to test the {phase}")
            print(f"{moment}: killed; {n_vtk} complete .vtu so far; the checkpoint is in the {got_phase}", flush=True)
        if not ok:
            continue
        p = subprocess.run([g, "run", a.scene, "--out", str(d), "-q", "--resume"] + ckpt, capture_output=True, text=True)
        check(p.returncode == 0, f"{name}: resume: exit {p.returncode}: {p.stderr.strip()}")
        same_as_reference(d, ref, name)
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print(f"kill-resume: {len(scenarios)} scenarios, 4 kills, every file bit for bit equal to the uninterrupted run "
          f"(summary.json but its wall_seconds) in {time.monotonic() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
