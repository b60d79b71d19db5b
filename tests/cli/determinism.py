"""Determinism of grainproof's outputs (registered in tests/cli/hardening.cmake, label quick). Standard library only.

The same input twice must give the same bytes, except the fields that hold measured wall time:
  * `grainproof run` of tests/cli/determinism.toml at each precision (double, quad, mpfr50; the script sets
    run.precision and a shorter run.duration for the slower types): the same file names in both output
    directories and every file byte for byte equal (.ene, .fstat, .data, the .vtu/.vtp with per-particle strain,
    the .pvd), summary.json except its one wall-time field "wall_seconds";
  * `grainproof verify --case C --json`: byte for byte except the wall-time fields "seconds" (of the case, of
    each run, of each run stage) and "saving_seconds" (of a run);
  * `grainproof analyze --json` (strains, stress, EMT of the double run): byte for byte, it has no wall-time field.
Excluded fields are excluded by replacing their values (a JSON number) with a placeholder in the text, on both
sides; the number of replacements must equal the number of such keys in the parsed JSON, and the rest of the
text is compared byte for byte.
"""
import argparse
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

failures = []
# precision -> run.duration (s): 445 steps in double, fewer for the slower quad and mpfr50 (each still has an output between the first and the last)
PRECISIONS = [("double", "2e-4"), ("quad", "1e-4"), ("mpfr50", "7.5e-5")]
RUN_WALL_FIELDS = ["wall_seconds"]
VERIFY_WALL_FIELDS = ["seconds", "saving_seconds"]


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what, flush=True)


def run(cmd):
    p = subprocess.run(cmd, capture_output=True)
    check(p.returncode == 0, f"{' '.join(map(str, cmd))}: exit {p.returncode}; stderr: {p.stderr.decode().strip()}")
    return p.stdout


def count_keys(j, names):
    if isinstance(j, dict):
        return sum((k in names) + count_keys(v, names) for k, v in j.items())
    if isinstance(j, list):
        return sum(count_keys(v, names) for v in j)
    return 0


def mask(b, names, where):
    """b (JSON text) with the values of the keys `names` replaced by a placeholder; checks that every such key
    was replaced and that at least one was."""
    pattern = rb'"(' + b"|".join(n.encode() for n in names) + rb')": [-+0-9.eE]+'
    s, n = re.subn(pattern, rb'"\1": WALL', b)
    expected = count_keys(json.loads(b), set(names))
    check(n == expected and n > 0, f"{where}: {n} wall-time values replaced, {expected} keys {names} in the JSON")
    return s


def same(a, b, what):
    check(a == b, f"{what}: differs between two identical runs ({len(a)} vs {len(b)} bytes)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grainproof", required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--cases", required=True, help="verify/cases")
    ap.add_argument("--case", required=True, help="a small case for grainproof verify")
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    g, work = a.grainproof, Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    template = Path(a.scene).read_text()

    for prec, duration in PRECISIONS:
        text, n1 = re.subn(r'(?m)^precision = "double"$', f'precision = "{prec}"', template)
        text, n2 = re.subn(r"(?m)^duration = \S+$", f"duration = {duration}", text)
        check(n1 == 1 and n2 == 1, f"{a.scene}: expected one run.precision and one run.duration line")
        scene = work / f"{prec}.toml"
        scene.write_text(text)
        dirs = [work / f"{prec}_{k}" for k in ("a", "b")]
        for d in dirs:
            run([g, "run", str(scene), "--out", str(d), "-q"])
        fa = {p.name: p.read_bytes() for p in sorted(dirs[0].iterdir())}
        fb = {p.name: p.read_bytes() for p in sorted(dirs[1].iterdir())}
        check(sorted(fa) == sorted(fb), f"{prec}: the two runs wrote different files: {sorted(set(fa) ^ set(fb))}")
        check("summary.json" in fa and "grainproof.ene" in fa and any(f.endswith(".vtu") for f in fa),
              f"{prec}: missing outputs, found {sorted(fa)}")
        if "summary.json" not in fa or "summary.json" not in fb:
            continue
        check(json.loads(fa["summary.json"])["precision"] == prec, f"{prec}: summary.json precision is not {prec}")
        for f in sorted(set(fa) & set(fb)):
            x, y = fa[f], fb[f]
            if f == "summary.json":
                x, y = mask(x, RUN_WALL_FIELDS, f"{prec} a/{f}"), mask(y, RUN_WALL_FIELDS, f"{prec} b/{f}")
            same(x, y, f"{prec}: {f}")
        print(f"run, {prec}: {len(fa)} files, identical (summary.json but wall_seconds)", flush=True)

    v = [run([g, "verify", "--cases", a.cases, "--case", a.case, "--json", "-q"]) for _ in range(2)]
    if all(v):
        check(json.loads(v[0])[0]["name"] == a.case, f"verify --case {a.case}: another case in the JSON")
        same(mask(v[0], VERIFY_WALL_FIELDS, "verify 1"), mask(v[1], VERIFY_WALL_FIELDS, "verify 2"), f"verify --case {a.case} --json")
        print(f"verify --case {a.case} --json: {len(v[0])} bytes, identical but {VERIFY_WALL_FIELDS}", flush=True)

    rd = str(work / "double_a")
    cmd = [g, "analyze", "--ref", rd + ":first", "--cur", rd + ":last", "--strain", "all", "--stress", "--emt", "eq74",
           "--stiffness", "1e5", "--json"]
    z = [run(cmd) for _ in range(2)]
    if all(z):
        names = {"seconds", "wall_seconds", "saving_seconds", "elapsed"}
        check(count_keys(json.loads(z[0]), names) == 0, "analyze --json has a wall-time field: exclude it here")
        same(z[0], z[1], "analyze --json")
        print(f"analyze --json: {len(z[0])} bytes, identical", flush=True)

    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("determinism: every output identical in two runs (but the wall-time fields named above)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
