#!/usr/bin/python3
"""Compare grainproof's exact 2D lattices with the independent SymPy oracle (lattice2d_oracle.py), exactly.

    compare_lattice2d.py --grainproof build/release/lib/cli/grainproof   # run the binary and compare
    compare_lattice2d.py --self-test                                     # planted defects must be found

Runs `grainproof theory --lattice hex2d|square2d --json` and `grainproof theory --packing LATTICE:n,p[:periodic]
--json` for the sizes of lattice2d_oracle.PACKING_SIZES (walls, and periodic where the size allows it), and checks
every number three ways with the comparator of compare_theory.py (exact by SymPy, value within 2 ulp, decimal within
1e-25).  A periodic size the theory refuses must exit 2.  The last line is `N passed, M failed`; exit 1 on any
failure.
"""
from __future__ import annotations

import argparse
import copy
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_theory  # noqa: E402
import lattice2d_oracle as oracle  # noqa: E402


def run(binary, args):
    proc = subprocess.run([binary, "theory", *args, "--json"], capture_output=True, text=True, timeout=300)
    return proc.returncode, proc.stdout, proc.stderr


def cpp_documents(binary):
    docs = {}
    for lattice in oracle.LATTICES:
        code, out, err = run(binary, ["--lattice", lattice])
        if code != 0:
            raise SystemExit(f"compare_lattice2d: theory --lattice {lattice} exited {code}: {err}")
        docs[lattice] = json.loads(out)
        for n, p in oracle.PACKING_SIZES:
            for boundary in ("walls", "periodic"):
                code, out, err = run(binary, ["--packing", f"{lattice}:{n},{p}:{boundary}"])
                key = f"{lattice}:{n},{p}:{boundary}"
                if boundary == "periodic" and not oracle.periodic_sizes_ok(lattice, n, p):
                    docs[key] = {"exit": code, "stderr": err}
                    continue
                if code != 0:
                    raise SystemExit(f"compare_lattice2d: theory --packing {key} exited {code}: {err}")
                docs[key] = json.loads(out)
    return docs


# Bad input: exit 2 and one line on stderr that names the offending value.
BAD_INPUT = [(["--packing", "hex2d:5,x"], "'x'"), (["--packing", "hex2d:5,4:open"], "'open'"),
             (["--packing", "tri:3,3"], "'tri'"), (["--packing", "hex2d:5"], "1 numbers"),
             (["--packing", "square2d:0,3"], "'0'"), (["--lattice", "hex"], "'hex'")]


def check_bad_input(binary, rep):
    for args, named in BAD_INPUT:
        code, out, err = run(binary, args)
        if code == 2 and named in err and not out.strip():
            rep.ok()
        else:
            rep.fail(" ".join(args), f"expected exit 2 naming {named}", f"exit {code}: {err.strip()}", "exit 2")
    proc = subprocess.run([binary, "theory", "--lattice", "hex2d", "--md", os.devnull], capture_output=True, text=True)
    if proc.returncode == 2 and "--json alone" in proc.stderr:
        rep.ok()
    else:
        rep.fail("--lattice hex2d --md", "expected exit 2: --lattice goes with --json alone", proc.stderr, "exit 2")


def oracle_documents():
    keys = {}
    for lattice in oracle.LATTICES:
        keys[lattice] = oracle.derive(lattice)
        for boundary, n, p, doc in oracle.derive_packings(lattice):
            keys[f"{lattice}:{n},{p}:{boundary}"] = doc
    return keys


def compare_all(cpp, keys, quiet=False):
    rep = compare_theory.Report(quiet=quiet)
    for name, want in keys.items():
        compare_theory.compare(name, want, cpp.get(name), rep)
    for lattice in oracle.LATTICES:
        for n, p in oracle.PACKING_SIZES:
            if oracle.periodic_sizes_ok(lattice, n, p):
                continue
            got = cpp.get(f"{lattice}:{n},{p}:periodic", {})
            if got.get("exit") == 2 and got.get("stderr", "").strip():
                rep.ok()
            else:
                rep.fail(f"{lattice}:{n},{p}:periodic", "an impossible periodic size must be refused with exit 2 and a message",
                         got, "exit 2")
    return rep


def self_test(keys):
    good = {k: compare_theory.copy.deepcopy(oracle.to_json(v)) for k, v in keys.items()}
    for lattice in oracle.LATTICES:
        for n, p in oracle.PACKING_SIZES:
            if not oracle.periodic_sizes_ok(lattice, n, p):
                good[f"{lattice}:{n},{p}:periodic"] = {"exit": 2, "stderr": "refused"}
    failures = []

    def expect(name, doc, want_fail):
        rep = compare_all(doc, keys, quiet=True)
        if (rep.failed > 0) != want_fail:
            failures.append(name)
        print(f"self-test {'ok' if (rep.failed > 0) == want_fail else 'WRONG'}: {name} ({rep.passed} passed, {rep.failed} failed)")

    expect("oracle JSON against the oracle", good, False)
    planted = {
        "C12 of hex2d off by sqrt3/8": lambda d: d["hex2d"]["emt_affine_voigt"][0][1].update(exact="sqrt(3)/8"),
        "square2d C66 not zero": lambda d: d["square2d"]["emt_affine_voigt"][2][2].update(exact="1/4"),
        "hex2d energy coefficient sqrt2": lambda d: d["hex2d"].update(
            energy_density_coefficient={"exact": "sqrt(2)", "value": 2 ** 0.5, "decimal": "1.41421356237309504880168872421"}),
        "wall contact x+ one too many": lambda d: d["hex2d:5,4:walls"]["wall_contacts"].update({"x+": 3}),
        "complementary vector with the opposite sign": lambda d: d["hex2d"]["delaunay"]["complementary_area"]["1-2"][0].update(
            exact="sqrt(3)/3"),
        "nw subdivision missing": lambda d: d["square2d"].pop("delaunay_nw"),
        "Kruyt-Rothenburg h turned the wrong way": lambda d: d["square2d"]["kruyt_rothenburg"]["h"]["1-2"][0].update(
            exact="-1", value=-1.0, decimal="-1"),
        "impossible periodic size accepted": lambda d: d.update({"hex2d:5,4:periodic": d["hex2d:6,6:periodic"]}) or d.update(
            {"hex2d:4,5:periodic": {"exit": 0, "stderr": ""}}),
    }
    for name, tweak in planted.items():
        doc = copy.deepcopy(good)
        tweak(doc)
        expect(name, doc, True)
    print(f"self-test: {len(failures)} wrong" + (f": {', '.join(failures)}" if failures else ""))
    return 1 if failures else 0


def main(argv=None):
    ap = argparse.ArgumentParser(description="compare grainproof's 2D lattice theory with the SymPy oracle")
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--grainproof", metavar="BINARY")
    src.add_argument("--self-test", action="store_true")
    args = ap.parse_args(argv)
    cpp = cpp_documents(args.grainproof) if args.grainproof else None
    keys = oracle_documents()
    if args.self_test:
        return self_test(keys)
    rep = compare_all(cpp, keys)
    check_bad_input(args.grainproof, rep)
    print(f"{rep.passed} passed, {rep.failed} failed")
    return 1 if rep.failed else 0


if __name__ == "__main__":
    sys.exit(main())
