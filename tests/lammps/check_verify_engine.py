"""`grainproof verify --engine lammps` (tests/lammps/CMakeLists.txt): the validation cases run on LAMMPS through the
engine adapter (lib/validation/lammps_adapter.hpp) and on grainproof, judged by the same checks. Standard library only.
Exit 77 (ctest: skipped) with the reason when lmp is missing (verify itself exits 77 then; checked here too).

  check_verify_engine.py --grainproof G --cases DIR --work W [--np N] --case NAME[=pass|fail|notrun:TEXT] ...

Each --case NAME=EXPECT runs `grainproof verify --engine lammps --case NAME --json` and checks
  pass         LAMMPS passes the case (and grainproof does);
  fail         LAMMPS fails it while grainproof passes, and the result says where they part (check, both values,
               the difference, known causes);
  notrun:TEXT  LAMMPS cannot run it, the case is listed with a reason containing TEXT, and grainproof's result is there;
and for every case: the JSON is the LAMMPS result ("engine": "lammps") with grainproof's under "grainproof", the checks
are the case's (same observables, references, tolerances) in the same order, and the table form names the case.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

failures = []


def check(cond, what):
    print(("ok:   " if cond else "FAIL: ") + what, flush=True)
    if not cond:
        failures.append(what)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grainproof", required=True)
    ap.add_argument("--cases", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--case", action="append", default=[])
    a = ap.parse_args()
    if not shutil.which(os.environ.get("LMP", "lmp")):
        # verify's own answer without LAMMPS: exit 77 and a message that says what to install
        p = subprocess.run([a.grainproof, "verify", "--engine", "lammps", "--cases", a.cases, "--case", a.case[0].split("=")[0], "-q"],
                           capture_output=True, text=True)
        check(p.returncode == 77, f"verify --engine lammps without lmp exits 77 (got {p.returncode})")
        check("not installed" in p.stderr and "apt-get install lammps" in p.stderr, "the message says what to install: " + p.stderr.strip())
        print("SKIP: lmp not found (Debian: apt-get install lammps openmpi-bin; GRAINPROOF_WITH_LAMMPS=1 script/bootstrap)")
        sys.exit(1 if failures else 77)
    shutil.rmtree(a.work, ignore_errors=True)
    for spec in a.case:
        name, _, expect = spec.partition("=")
        expect = expect or "pass"
        cmd = [a.grainproof, "verify", "--engine", "lammps", "--cases", a.cases, "--case", name, "--np", str(a.np), "--work", a.work, "--json",
               "-q"]
        p = subprocess.run(cmd, capture_output=True, text=True)
        check(p.returncode in (0, 1), f"{name}: verify --engine lammps exits 0 or 1 (got {p.returncode}): {p.stderr[-2000:]}")
        if p.returncode not in (0, 1):
            continue
        [r] = json.loads(p.stdout)
        g = r.get("grainproof", {})
        check(r.get("engine") == "lammps" and r.get("name") == name, f"{name}: the entry is LAMMPS' result of the case")
        check(g.get("name") == name and "engine" not in g, f"{name}: grainproof's own result beside it")
        part = r.get("parting", {})
        if expect == "pass":
            check(r["pass"] and g["pass"], f"{name}: passes on LAMMPS and on grainproof: {r.get('failure', '')}")
            check(p.returncode == 0, f"{name}: exit 0")
        elif expect == "fail":
            check(not r["pass"] and g["pass"], f"{name}: fails on LAMMPS, passes on grainproof")
            check(part.get("parts") and part.get("text") and (part.get("observable") or "outside a check" in part["text"]),
                  f"{name}: says where they part: {part.get('text')}")
            check(len(part.get("known_causes", [])) > 0, f"{name}: with the known causes")
        elif expect.startswith("notrun:"):
            check("not_run" in r and expect[7:] in r["not_run"], f"{name}: listed as not run with the reason: {r.get('not_run')}")
            check(not r.get("checks") and g.get("pass") is True, f"{name}: no LAMMPS check judged, grainproof's result (passed) is there")
            check(p.returncode == 0, f"{name}: a case LAMMPS cannot run does not fail the session")
        if r.get("checks") and g.get("checks"):
            same = [(x["observable"], x["reference"], x["tolerance"]) for x in r["checks"]] == [
                (x["observable"], x["reference"], x["tolerance"]) for x in g["checks"]]
            check(same, f"{name}: the same checks (observables, references, tolerances) on both engines")
        if spec == a.case[0]:  # the table form once (it runs the case again)
            t = subprocess.run(cmd[:-2] + ["-q"], capture_output=True, text=True)
            check(name in t.stdout and "lammps" in t.stdout, f"{name}: the table names the case and the engine")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
