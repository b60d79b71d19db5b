"""Best fit on particle translations (thesis eqs. 30-33) written out for a 2D MercuryDPM .data file of a
periodic run: reference = the first snapshot, current = the last. Prints e = B A^-1 and the largest residual."""
import sys

def snapshots(path):
    lines, out, k = open(path).read().split("\n"), [], 0
    while k < len(lines) and lines[k].strip():
        h = [float(v) for v in lines[k].split()]
        n = int(h[0])
        xy = [[float(v) for v in l.split()[:2]] for l in lines[k + 1:k + 1 + n]]
        out.append((h[2:4], h[4:6], xy))  # box low, box high, positions
        k += 1 + n
    return out[0], out[-1]

(lo, hi, x), (lo2, hi2, y) = snapshots(sys.argv[1])
L, L2 = [hi[i] - lo[i] for i in (0, 1)], [hi2[i] - lo2[i] for i in (0, 1)]
u = []
for p, q in zip(x, y):  # the current image nearest to the reference position, in box fractions
    s = [(p[i] - lo[i]) / L[i] - (q[i] - lo2[i]) / L2[i] for i in (0, 1)]
    u.append([q[i] + round(s[i]) * L2[i] - p[i] for i in (0, 1)])
n = len(x)
xm = [sum(p[i] for p in x) / n for i in (0, 1)]
um = [sum(v[i] for v in u) / n for i in (0, 1)]
X = [[p[i] - xm[i] for i in (0, 1)] for p in x]
U = [[v[i] - um[i] for i in (0, 1)] for v in u]
A = [[sum(r[i] * r[j] for r in X) for j in (0, 1)] for i in (0, 1)]                   # eq. 32
B = [[sum(v[i] * r[j] for v, r in zip(U, X)) for j in (0, 1)] for i in (0, 1)]        # sum u (x) x
det = A[0][0] * A[1][1] - A[0][1] * A[1][0]
Ai = [[A[1][1] / det, -A[0][1] / det], [-A[1][0] / det, A[0][0] / det]]
e = [[sum(B[i][k] * Ai[k][j] for k in (0, 1)) for j in (0, 1)] for i in (0, 1)]       # eq. 33
res = [(sum((v[i] - sum(e[i][j] * r[j] for j in (0, 1))) ** 2 for i in (0, 1)) ** 0.5, p + 1)
       for p, (v, r) in enumerate(zip(U, X))]
print("e =", " ".join(f"{e[i][j]:.6g}" for i in (0, 1) for j in (0, 1)))
print(f"largest residual |u - e x| = {max(res)[0]:.3g} at disk {max(res)[1]}; mean |u| = {sum((v[0]**2 + v[1]**2)**0.5 for v in U) / n:.3g}")
