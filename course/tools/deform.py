"""Move the particles of a MercuryDPM .data snapshot (the first one; 2D format 8 or 3D format 14, as grainproof run
writes them) by a chosen field and write the result as a new .data file, for experiments with a known answer:

    /usr/bin/python3 tools/deform.py IN.data OUT.data --gradient 'H11,H12;H21,H22' [--rotate THETA] [--noise EPS --seed S]

u = H (x - c) with c the box centre (--gradient, rows separated by ';', 2x2 or 3x3), then a rigid rotation by THETA
radians about c (in the x-y plane; the exact finite rotation), then an independent uniform random displacement
in [-EPS, EPS] per coordinate (Python's random.Random(S), the same bytes on every machine), then a rigid
translation (--translate 'tx,ty'); --spin PHI turns every disk about its own centre by PHI (its angleZ, which
Liao's definition reads). The box and the radii
are kept, so analyse the pair with --boundary open unless H is that of the box. Positions are written with
repr() (17 significant digits). Standard library only; exit 2 on a file that is not a .data snapshot."""
import argparse
import math
import random
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("inp")
    ap.add_argument("out")
    ap.add_argument("--gradient", default=None)
    ap.add_argument("--rotate", type=float, default=0.0)
    ap.add_argument("--translate", default=None, help="'tx,ty' (3D: 'tx,ty,tz'): a rigid translation, added last")
    ap.add_argument("--spin", type=float, default=None,
                    help="2D: add this angle (rad) to every disk's orientation angleZ (column 6), e.g. with --rotate")
    ap.add_argument("--noise", type=float, default=0.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--time", type=float, default=1.0, help="the time written into the header (default 1)")
    a = ap.parse_args()
    lines = open(a.inp).read().split("\n")
    head = lines[0].split()
    if len(head) not in (6, 8):
        print(f"deform.py: {a.inp}: the header '{lines[0]}' is no MercuryDPM .data header (6 numbers in 2D, 8 in 3D)",
              file=sys.stderr)
        return 2
    n, dim = int(head[0]), 2 if len(head) == 6 else 3
    low = [float(x) for x in head[2:2 + dim]]
    high = [float(x) for x in head[2 + dim:2 + 2 * dim]]
    c = [(lo + hi) / 2 for lo, hi in zip(low, high)]
    H = [[0.0] * dim for _ in range(dim)]
    if a.gradient:
        rows = [[float(x) for x in r.split(",")] for r in a.gradient.split(";")]
        if len(rows) != dim or any(len(r) != dim for r in rows):
            print(f"deform.py: --gradient {a.gradient}: a {dim}x{dim} matrix 'a,b;c,d' for this {dim}D file", file=sys.stderr)
            return 2
        H = rows
    rng = random.Random(a.seed)
    cs, sn = math.cos(a.rotate), math.sin(a.rotate)
    out = [" ".join([head[0], repr(a.time)] + head[2:])]
    for k in range(1, n + 1):
        f = lines[k].split()
        x = [float(v) for v in f[:dim]]
        r = [x[i] - c[i] for i in range(dim)]
        y = [x[i] + sum(H[i][j] * r[j] for j in range(dim)) for i in range(dim)]
        if a.rotate:
            d = [y[0] - c[0], y[1] - c[1]]
            y[0], y[1] = c[0] + cs * d[0] - sn * d[1], c[1] + sn * d[0] + cs * d[1]
        if a.noise:
            y = [v + rng.uniform(-a.noise, a.noise) for v in y]
        if a.translate:
            y = [v + float(t) for v, t in zip(y, a.translate.split(","))]
        rest = f[dim:]
        if a.spin is not None:
            if dim != 2:
                print("deform.py: --spin is for 2D files (3D orientations are Euler angles)", file=sys.stderr)
                return 2
            rest[3] = repr(float(rest[3]) + a.spin)
        out.append(" ".join([repr(v) for v in y] + rest))
    open(a.out, "w").write("\n".join(out) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
