"""Write a snapshot pair with a known displacement field: python3 field.py IN OUT (--gradient A,B,C,D |
--rotate THETA [--spin]). OUT holds two snapshots: the first snapshot of the MercuryDPM 2D .data file IN as it
is, and the same disks moved by u = H x with H = [[A, B], [C, D]] (e_ij = du_i/dx_j), or turned rigidly about
the origin by THETA rad (u = (R - I) x); --spin also turns every disk by THETA (the angleZ column), as a rigid
body turns its parts. Analyse OUT:first against OUT:last with --boundary open (the box of IN is kept as text;
it does not move with the disks). Standard library only."""
import argparse
import math

ap = argparse.ArgumentParser()
ap.add_argument("inp")
ap.add_argument("out")
ap.add_argument("--gradient")
ap.add_argument("--rotate", type=float)
ap.add_argument("--spin", action="store_true")
a = ap.parse_args()
lines = open(a.inp).read().split("\n")
n = int(lines[0].split()[0])
head, body = lines[0], lines[1:1 + n]
if a.gradient:
    H = [float(v) for v in a.gradient.split(",")]
else:
    c, s = math.cos(a.rotate), math.sin(a.rotate)
    H = [c - 1, -s, s, c - 1]
out = [head] + body
h = head.split()
h[1] = "1"
out.append(" ".join(h))
for line in body:
    f = line.split()
    x, y = float(f[0]), float(f[1])
    f[0], f[1] = repr(x + H[0] * x + H[1] * y), repr(y + H[2] * x + H[3] * y)
    if a.spin:
        f[5] = repr(float(f[5]) + a.rotate)
    out.append(" ".join(f))
open(a.out, "w").write("\n".join(out) + "\n")
