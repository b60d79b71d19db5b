"""The strains of `grainproof analyze ... --json` as a table: `grainproof analyze ... --strain all --json |
/usr/bin/python3 tools/strains.py [--sig N] [--zero EPS] [--part gradient|symmetric]` prints one line per
definition (in the order given by --names, default the JSON's; --box: first the periodic box's own
(L_cur - L_ref)/L_ref; --matrix: each as a matrix, row by row): name, n_used, the gradient e_ij = du_i/dx_j row by
row (2D: e11 e12 e21 e22; 3D: the nine), each with N significant digits (default 6); |e| < EPS prints as 0 (say
in the lesson why EPS is round-off). Standard library only; exit 2 when a named definition is missing."""
import argparse
import json
import sys


def num(v, sig, zero):
    if zero is not None and abs(v) < zero:
        return "0"
    return f"{v:.{sig}g}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sig", type=int, default=6)
    ap.add_argument("--zero", type=float)
    ap.add_argument("--part", default="gradient", choices=["gradient", "symmetric"])
    ap.add_argument("--names", help="comma list: these definitions, in this order")
    ap.add_argument("--matrix", action="store_true", help="each gradient as a matrix, one row a line (for 3D)")
    ap.add_argument("--box", action="store_true",
                    help="first a row 'box': the periodic box's own gradient, (L_cur - L_ref) / L_ref on the diagonal")
    a = ap.parse_args()
    doc = json.load(sys.stdin)
    strain = doc.get("strain", {})
    names = a.names.split(",") if a.names else list(strain)
    missing = [n for n in names if n not in strain]
    if missing:
        print(f"strains.py: no strain.{missing[0]} in the JSON (there: {', '.join(strain)})", file=sys.stderr)
        return 2
    dim = doc.get("dimension", 3)
    cols = [f"e{i + 1}{j + 1}" for i in range(dim) for j in range(dim)]
    rows = [["definition", "n_used"] + cols]
    if a.box:
        ref, cur = doc["ref"], doc["cur"]
        if ref.get("boundary") != "periodic":
            print("strains.py: --box needs a periodic snapshot", file=sys.stderr)
            return 2
        box = [[(cur["box_length"][i] - ref["box_length"][i]) / ref["box_length"][i] if i == j else 0.0 for j in range(dim)]
               for i in range(dim)]
        rows.append(["box", "-"] + [num(box[i][j], a.sig, a.zero) for i in range(dim) for j in range(dim)])
    for n in names:
        m = strain[n][a.part]
        rows.append([n, str(strain[n]["n_used"])] + [num(m[i][j], a.sig, a.zero) for i in range(dim) for j in range(dim)])
    if a.matrix:
        for r in rows[1:]:
            cells = r[2:]
            w = max(len(c) for c in cells)
            print(f"{r[0]} (n_used {r[1]}):")
            for i in range(dim):
                print("  [" + "  ".join(c.rjust(w) for c in cells[i * dim:(i + 1) * dim]) + "]")
        return 0
    width = [max(len(r[k]) for r in rows) for k in range(len(rows[0]))]
    for r in rows:
        print("  ".join(c.ljust(w) if k == 0 else c.rjust(w) for k, (c, w) in enumerate(zip(r, width))).rstrip())
    return 0


if __name__ == "__main__":
    sys.exit(main())
