"""Summarise the per-cell results of `grainproof analyze ... --cells --json` (cells.<name>: vertices, area or
volume, gradient): `... --json | /usr/bin/python3 tools/cells.py NAME [--sig N] [--zero EPS]` prints the number
of cells, their total area (2D) or volume (3D), the measure-weighted mean of the cells' gradients (which is
strain.<NAME>.gradient: the definition is that average) beside strain.<NAME>.gradient itself, and the smallest
and largest value of each component over the cells. --list K prints the first K cells as well. Standard library
only; exit 2 when the JSON has no cells.<NAME>."""
import argparse
import json
import sys


def num(v, sig, zero):
    return "0" if zero is not None and abs(v) < zero else f"{v:.{sig}g}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("name")
    ap.add_argument("--sig", type=int, default=6)
    ap.add_argument("--zero", type=float)
    ap.add_argument("--list", type=int, default=0)
    a = ap.parse_args()
    doc = json.load(sys.stdin)
    cells = doc.get("cells", {}).get(a.name)
    if cells is None:
        print(f"cells.py: no cells.{a.name} in the JSON (ask --strain {a.name} --cells --json)", file=sys.stderr)
        return 2
    key = "area" if "area" in cells[0] else "volume"
    dim = len(cells[0]["gradient"])
    total = sum(c[key] for c in cells)
    mean = [[sum(c[key] * c["gradient"][i][j] for c in cells) / total for j in range(dim)] for i in range(dim)]
    whole = doc["strain"][a.name]["gradient"]
    f = lambda v: num(v, a.sig, a.zero)
    print(f"{a.name}: {len(cells)} cells, total {key} {f(total)} ({doc['strain'][a.name]['volume']:.{a.sig}g} in strain.{a.name})")
    for i in range(dim):
        for j in range(dim):
            vals = [c["gradient"][i][j] for c in cells]
            print(f"  e{i + 1}{j + 1}: mean over cells {f(mean[i][j])}, strain.{a.name} {f(whole[i][j])}, "
                  f"cells from {f(min(vals))} to {f(max(vals))}")
    for c in cells[:a.list]:
        g = "; ".join(", ".join(f(x) for x in r) for r in c["gradient"])
        print(f"  cell {'-'.join(map(str, c['vertices']))}: {key} {f(c[key])}, gradient [{g}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
