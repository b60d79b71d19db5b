"""Print values from grainproof's JSON (jq is not installed): `grainproof analyze ... --json | /usr/bin/python3
tools/jget.py PATH...` prints, one line per PATH, `PATH = VALUE`. A PATH is dotted keys and list indices
(`strain.bagi.gradient`, `strain.bagi.gradient.0.0`, `cells.bagi.3.vertices`); a number is printed with --sig
significant digits (default 6, %g style), a list of numbers as [a, b, ...], a matrix row by row. With --zero EPS
every number of magnitude below EPS prints as 0: round-off (1e-20 where the exact value is 0) is not a result,
and its digits change with the compiler. --file F reads F instead of standard input. Standard library
only; exit 2 on a path that does not exist, naming it and the keys there."""
import argparse
import json
import sys


def fmt(v, sig, zero):
    if isinstance(v, bool) or v is None or isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (int, float)):
        if zero is not None and abs(v) < zero:
            return "0"
        if isinstance(v, int):
            return str(v)
        return f"{v:.{sig}g}"
    if isinstance(v, list):
        if v and all(isinstance(r, list) for r in v):
            return "\n" + "\n".join("  [" + ", ".join(fmt(x, sig, zero) for x in r) + "]" for r in v)
        return "[" + ", ".join(fmt(x, sig, zero) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {fmt(x, sig, zero)}" for k, x in v.items()) + "}"
    return str(v)


def get(doc, path):
    v = doc
    for key in path.split("."):
        if isinstance(v, list):
            if not key.lstrip("-").isdigit() or not -len(v) <= int(key) < len(v):
                raise KeyError(f"{path}: '{key}' is no index of a list of {len(v)}")
            v = v[int(key)]
        elif isinstance(v, dict):
            if key not in v:
                raise KeyError(f"{path}: no key '{key}' (keys: {', '.join(v)})")
            v = v[key]
        else:
            raise KeyError(f"{path}: '{key}' below a value")
    return v


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="+")
    ap.add_argument("--sig", type=int, default=6)
    ap.add_argument("--zero", type=float)
    ap.add_argument("--file")
    a = ap.parse_args()
    doc = json.load(open(a.file) if a.file else sys.stdin)
    for p in a.paths:
        try:
            print(f"{p} = {fmt(get(doc, p), a.sig, a.zero)}")
        except KeyError as e:
            print(f"jget: {e.args[0]}", file=sys.stderr)
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
