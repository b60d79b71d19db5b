#!/usr/bin/python3
"""Compare `grainproof theory --json` with the independent SymPy oracle (hcp_oracle.py), exactly.

    compare_theory.py --grainproof build/release/lib/cli/grainproof   # run the binary and compare
    compare_theory.py --json-file saved.json                          # compare a saved JSON
    compare_theory.py --oracle-only                                   # print the oracle's JSON
    compare_theory.py --self-test                                     # the comparator on itself

For every key the oracle derives, the C++ JSON must hold the same structure; every number object
{"exact", "value", "decimal"} is checked three ways:
  exact    parsed with SymPy (only integers, + - * / ( ), sqrt and pi are accepted) and
           (cpp - oracle) must be exactly zero: canonical form over the basis {1, sqrt2, sqrt3, sqrt6}
           x {1, pi}, with minimal_polynomial as the fallback for any other shape of expression;
  value    within 2 ulp of the exact value (see VALUE_ULPS);
  decimal  within 1e-25 relative of the exact value (see DECIMAL_REL); an exact zero must print 0.
Missing keys, wrong shapes and every difference are failures; the report names key, index, cpp
and oracle.  Exit status 1 on any failure, 0 otherwise; the last line is `N passed, M failed`.
"""
from __future__ import annotations

import argparse
import copy
import functools
import json
import math
import os
import re
import subprocess
import sys

import mpmath
import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hcp_oracle  # noqa: E402  (the oracle lives beside this script)

# A correctly rounded double is within 0.5 ulp of the exact value; one produced by rounding a
# correctly rounded decimal or a tight interval is within 1 ulp.  2 ulp leaves room for one such
# extra rounding and nothing more: any real error in the C++ double is far larger.
VALUE_ULPS = 2
# The decimal carries 30 significant digits, i.e. a relative rounding error below 5e-30;
# 1e-25 leaves four orders of margin for a last-digit rounding and still catches a wrong digit 26.
DECIMAL_REL = mpmath.mpf("1e-25")
mpmath.mp.dps = 80

_ALLOWED_BASIS = {sp.S.One, sp.sqrt(2), sp.sqrt(3), sp.sqrt(6)}
_ALLOWED_BASIS |= {b * sp.pi for b in list(_ALLOWED_BASIS)}
_SAFE_REST = re.compile(r"^[0-9+\-*/(). \t]*$")


class ParseError(ValueError):
    pass


def parse_exact(text):
    """SymPy expression of a C++ "exact" string; only integers, + - * / ( ), sqrt and pi."""
    if not isinstance(text, str) or not text.strip():
        raise ParseError(f"exact must be a non-empty string, got {text!r}")
    rest = re.sub(r"\bsqrt\b|\bpi\b", " ", text)
    if not _SAFE_REST.match(rest):
        raise ParseError(f"exact string {text!r} contains something other than integers, "
                         "+ - * / ( ), sqrt and pi")
    try:
        return sp.parse_expr(text, local_dict={"sqrt": sp.sqrt, "pi": sp.pi}, evaluate=True)
    except Exception as exc:  # SymPy raises several kinds for malformed text
        raise ParseError(f"exact string {text!r} does not parse: {exc}") from None


def exactly_zero(d):
    """True iff the number d (an element of Q(sqrt2, sqrt3)[pi] as produced here) is exactly 0."""
    d = sp.expand(sp.radsimp(sp.expand(d)))
    if d == 0:
        return True
    coeffs = d.as_coefficients_dict()
    if all(b in _ALLOWED_BASIS and c.is_Rational for b, c in coeffs.items()):
        # a combination of Q-linearly independent numbers with a nonzero rational coefficient
        return False
    # any other shape: split off pi (transcendental) and test each algebraic coefficient exactly
    X = sp.Symbol("X")
    try:
        parts = sp.Poly(d, sp.pi).all_coeffs()
        return all(sp.minimal_polynomial(c, X) == X for c in parts)
    except Exception:  # not algebraic or not polynomial in pi: refuse to call it equal
        return False


@functools.lru_cache(maxsize=None)
def exact_mismatch(text, exact):
    """'' when the C++ string `text` is exactly the number `exact`, else the reason (cached: the
    self-test compares the same strings many times)."""
    try:
        got = parse_exact(text)
    except ParseError as exc:
        return str(exc)
    return "" if exactly_zero(got - exact) else "exact value differs"


def ulp_ok(value, exact):
    ref = float(sp.N(exact, 40))
    if exact == 0:
        return value == 0.0
    return abs(value - ref) <= VALUE_ULPS * math.ulp(ref)


def decimal_ok(text, exact):
    try:
        v = mpmath.mpf(text.strip())
    except Exception:
        return False
    ref = mpmath.mpf(sp.N(exact, 60))
    if exact == 0:
        return v == 0
    return abs(v - ref) <= DECIMAL_REL * abs(ref)


class Report:
    def __init__(self, out=sys.stdout, quiet=False):
        self.passed = 0
        self.failed = 0
        self.skipped = []
        self.out = out
        self.quiet = quiet

    def fail(self, path, why, cpp="", oracle=""):
        self.failed += 1
        if not self.quiet:
            print(f"FAIL {path}: {why}" + (f"\n     cpp:    {cpp}\n     oracle: {oracle}"
                                           if cpp != "" or oracle != "" else ""), file=self.out)

    def ok(self):
        self.passed += 1


def _shape_of(node):
    if isinstance(node, list):
        return f"list of {len(node)}"
    return type(node).__name__


def compare_number(path, exact, cpp, rep):
    if isinstance(cpp, str):  # a bare exact string, e.g. "delta_over_l": "1/2139"
        cpp = {"exact": cpp}
        bare = True
    else:
        bare = False
    if isinstance(cpp, bool) or not isinstance(cpp, (dict, int)):
        rep.fail(path, f"expected a number object, found {_shape_of(cpp)}", cpp, exact)
        return
    if isinstance(cpp, int):
        if sp.Integer(cpp) == exact:
            rep.ok()
        else:
            rep.fail(path, "integer differs", cpp, exact)
        return
    problems = []
    if "exact" not in cpp:
        problems.append("no 'exact' field")
    else:
        text = cpp["exact"]
        why = (exact_mismatch(text, exact) if isinstance(text, str)
               else f"exact must be a string, got {text!r}")
        if why:
            problems.append(why)
    if not bare:
        v = cpp.get("value")
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            problems.append(f"'value' missing or not a number ({v!r})")
        elif not ulp_ok(float(v), exact):
            problems.append(f"value {v!r} is not within {VALUE_ULPS} ulp of {float(sp.N(exact, 40))!r}")
        dtext = cpp.get("decimal")
        if not isinstance(dtext, str):
            problems.append(f"'decimal' missing or not a string ({dtext!r})")
        elif not decimal_ok(dtext, exact):
            problems.append(f"decimal {dtext} differs from {sp.N(exact, 30)} by more than 1e-25 relative")
    if problems:
        rep.fail(path, "; ".join(problems), json.dumps(cpp), f"{sp.sstr(exact)} = {sp.N(exact, 30)}")
    else:
        rep.ok()


def as_nested(node):
    """Oracle node with SymPy matrices turned into (nested) lists, as the JSON holds them."""
    if isinstance(node, sp.MatrixBase):
        if node.shape[1] == 1:
            return list(node)
        return [list(node.row(i)) for i in range(node.shape[0])]
    return node


def compare(path, oracle, cpp, rep, optional=False):
    """Walk the oracle tree; `optional`: an object key the C++ output lacks is skipped, not failed
    (for quantities beyond the required keys; what is present must still agree)."""
    oracle = as_nested(oracle)
    if isinstance(oracle, dict):
        if not isinstance(cpp, dict):
            rep.fail(path or "<root>", f"expected an object, found {_shape_of(cpp)}")
            return
        for key, sub in oracle.items():
            p = f"{path}.{key}" if path else key
            if key not in cpp:
                if optional:
                    rep.skipped.append(p)
                else:
                    rep.fail(p, "missing in the C++ output")
                continue
            compare(p, sub, cpp[key], rep, optional)
        return
    if isinstance(oracle, (list, tuple)):
        if not isinstance(cpp, list) or len(cpp) != len(oracle):
            rep.fail(path, f"shape: oracle has a list of {len(oracle)}, cpp has {_shape_of(cpp)}")
            return
        for i, (o, c) in enumerate(zip(oracle, cpp)):
            compare(f"{path}[{i}]", o, c, rep, optional)
        return
    compare_number(path, sp.sympify(oracle), cpp, rep)


def oracle_keys():
    """(required keys, optional keys) of the oracle."""
    keys, extra = hcp_oracle.derive()
    return keys, extra["optional"]


def run_comparison(cpp, keys, optional=None, out=sys.stdout, quiet=False):
    rep = Report(out, quiet)
    compare("", keys, cpp, rep)
    if optional and isinstance(cpp, dict):
        compare("", optional, cpp, rep, optional=True)
        if rep.skipped and not quiet:
            print(f"note: optional keys absent from the C++ output: {', '.join(rep.skipped)}", file=out)
    if isinstance(cpp, dict):
        extra = sorted(set(cpp) - set(keys) - set(optional or {}))
        if extra and not quiet:
            print(f"note: keys not checked by the oracle: {', '.join(extra)}", file=out)
    return rep


def run_binary(path):
    try:
        proc = subprocess.run([path, "theory", "--json"], capture_output=True, text=True, timeout=300)
    except FileNotFoundError:
        raise SystemExit(f"compare_theory: grainproof binary {path!r} not found")
    if proc.returncode != 0:
        print(proc.stderr, file=sys.stderr)
        raise SystemExit(f"compare_theory: '{path} theory --json' exited with {proc.returncode}")
    try:
        return json.loads(proc.stdout)
    except json.JSONDecodeError as exc:
        raise SystemExit(f"compare_theory: '{path} theory --json' printed invalid JSON: {exc}")


# ------------------------------------------------------------------------------------------------
# Self-test: the comparator must accept the oracle's own JSON and reject every planted defect.
# ------------------------------------------------------------------------------------------------
def _first_number(node, path=()):
    """Path to the first nonzero number object in a JSON tree."""
    if isinstance(node, dict) and "exact" in node:
        return path if node["exact"] != "0" else None
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else []
    for k, v in items:
        p = _first_number(v, path + (k,))
        if p is not None:
            return p
    return None


def _get(tree, path):
    for k in path:
        tree = tree[k]
    return tree


def self_test(keys, optional):
    good = hcp_oracle.to_json(keys)
    opt = hcp_oracle.to_json(optional)
    for k, v in opt.items():  # the optional keys, merged in where the C++ output puts them
        if k not in good:
            good[k] = v
        elif isinstance(v, list):
            for entry, more in zip(good[k], v):
                entry.update(more)
        else:
            good[k].update(v)
    failures = []

    def expect(name, doc, want_fail, extra_check=None):
        rep = run_comparison(doc, keys, optional, quiet=True)
        bad = rep.failed > 0
        status = "ok" if bad == want_fail else "WRONG"
        if bad != want_fail:
            failures.append(name)
        print(f"self-test {status}: {name} ({rep.passed} passed, {rep.failed} failed)")

    expect("oracle JSON against the oracle", good, want_fail=False)
    # equivalent exact forms are accepted: rationalised differently, pi factored differently
    doc = copy.deepcopy(good)
    doc["voronoi_face_areas_A"][0]["exact"] = "1/(2*sqrt(2))"
    doc["volume_fraction"]["exact"] = "pi/(3*sqrt(2))"
    doc["emt_relaxed_voigt"][0][0]["exact"] = "(29/24)*sqrt(2)"
    doc["normals_A"][6][2]["exact"] = "sqrt(2)/sqrt(3)"
    expect("equivalent exact forms", doc, want_fail=False)
    doc = copy.deepcopy(good)
    doc["emt_prestressed"]["delta_over_l"] = "1/2139"
    expect("bare exact string for delta_over_l", doc, want_fail=False)

    # planted defects, each must be reported
    p = _first_number(good["emt_relaxed_voigt"], ("emt_relaxed_voigt",))
    tweaks = {
        "exact off by 10^-40": lambda n: n.update(exact=f"({n['exact']}) + 1/{10 ** 40}"),
        "exact with sqrt(3) for sqrt(2)": lambda n: n.update(exact=n["exact"].replace("sqrt(2)", "sqrt(3)")),
        "exact unparseable": lambda n: n.update(exact="__import__('os')"),
        "value off by 4 ulp": lambda n: n.update(value=n["value"] + 4 * math.ulp(n["value"])),
        "decimal wrong in digit 22": lambda n: n.update(
            decimal=str(mpmath.mpf(n["decimal"]) * (1 + mpmath.mpf("1e-21")))),
        "decimal missing": lambda n: n.pop("decimal"),
        "value as a string": lambda n: n.update(value=str(n["value"])),
    }
    for name, tweak in tweaks.items():
        doc = copy.deepcopy(good)
        tweak(_get(doc, p))
        expect(name, doc, want_fail=True)
    doc = copy.deepcopy(good)
    doc["identities"]["bagi_sum_l_outer_d"][1][1]["exact"] = "0"  # a zero where sqrt2 belongs
    expect("zero where sqrt2 belongs", doc, want_fail=True)
    doc = copy.deepcopy(good)
    doc["internal_shift"][0][5] = {"exact": "0", "value": 0.0, "decimal": "0"}
    expect("zero where -sqrt3/6 belongs", doc, want_fail=True)
    doc = copy.deepcopy(good)
    del doc["complementary_area"]["9-10"]
    expect("missing key complementary_area.9-10", doc, want_fail=True)
    doc = copy.deepcopy(good)
    doc["fabric_voigt"][2].pop()
    expect("shape 6x5 row", doc, want_fail=True)
    doc = copy.deepcopy(good)
    doc["wall_counts"][3]["N"] = 901
    expect("wall count 901 for 900", doc, want_fail=True)
    doc = copy.deepcopy(good)
    doc["dual_branch_A"] = [[{k: (v if k != "exact" else f"-({v})") for k, v in c.items()} for c in r]
                            for r in doc["dual_branch_A"]]  # the thesis' Table 22 orientation
    expect("dual branch with the opposite orientation", doc, want_fail=True)
    doc = copy.deepcopy(good)
    doc["volume_fraction"]["exact"] = "sqrt(2)*314159265358979/(6*100000000000000)"
    expect("pi replaced by a rational approximation", doc, want_fail=True)
    doc = copy.deepcopy(good)
    doc["sphere_positions_A"]["14"][1]["exact"] = "sqrt(3)/3"  # optional key present but wrong
    expect("optional key present and wrong", doc, want_fail=True)
    doc = copy.deepcopy(good)
    del doc["sphere_positions_A"]
    for entry in doc["wall_counts"]:
        del entry["box"]
    expect("optional keys absent", doc, want_fail=False)
    print(f"self-test: {len(failures)} wrong" + (f": {', '.join(failures)}" if failures else ""))
    return 1 if failures else 0


def main(argv=None):
    ap = argparse.ArgumentParser(description="compare grainproof theory --json with the SymPy oracle")
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--grainproof", metavar="BINARY", help="grainproof executable to run")
    src.add_argument("--json-file", metavar="FILE", help="compare a saved `theory --json` output")
    src.add_argument("--oracle-only", action="store_true", help="print the oracle's JSON and exit")
    src.add_argument("--self-test", action="store_true", help="test the comparator on planted defects")
    args = ap.parse_args(argv)

    if args.grainproof:
        cpp = run_binary(args.grainproof)  # run the binary first: it fails fast if absent
    elif args.json_file:
        try:
            with open(args.json_file, encoding="utf-8") as fh:
                cpp = json.load(fh)
        except (OSError, json.JSONDecodeError) as exc:
            raise SystemExit(f"compare_theory: cannot read --json-file {args.json_file!r}: {exc}")
    keys, optional = oracle_keys()
    if args.oracle_only:
        json.dump(hcp_oracle.to_json(keys), sys.stdout, indent=1)
        print()
        return 0
    if args.self_test:
        return self_test(keys, optional)
    rep = run_comparison(cpp, keys, optional)
    print(f"{rep.passed} passed, {rep.failed} failed")
    return 1 if rep.failed else 0


if __name__ == "__main__":
    sys.exit(main())
