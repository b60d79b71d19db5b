"""Cambou & Dedecker's eqs. (28)-(29) for one triangle, by hand: python3 triangle.py RUN.data I,J,K.
Reads the first and last snapshot of a MercuryDPM 2D .data file; the displacement linear in x over the
triangle, u = a x + u0 (eq. 28), gives a = [u_J - u_I, u_K - u_I] [x_J - x_I, x_K - x_I]^-1; prints a, its
symmetric part epsilon and antisymmetric part omega (eq. 29). A triangle that crosses a periodic face: the
vertices are taken by minimum image from I. Standard library only."""
import sys


def snapshots(path):
    lines = open(path).read().split("\n")
    out, i = [], 0
    while i < len(lines) and lines[i].strip():
        head = lines[i].split()
        n = int(head[0])
        box = (float(head[4]) - float(head[2]), float(head[5]) - float(head[3]))
        out.append((box, [tuple(map(float, l.split()[:2])) for l in lines[i + 1:i + 1 + n]]))
        i += n + 1
    return out


snaps = snapshots(sys.argv[1])
ids = [int(v) for v in sys.argv[2].split(",")]


def rel(snap, k):
    """x_k - x_I by minimum image in snap's periodic box."""
    box, p = snap
    d = [p[k - 1][a] - p[ids[0] - 1][a] for a in range(2)]
    return [d[a] - box[a] * round(d[a] / box[a]) for a in range(2)]


X = [rel(snaps[0], k) for k in ids[1:]]   # columns x_J - x_I, x_K - x_I
U = [[rel(snaps[-1], k)[a] - X[n][a] for a in range(2)] for n, k in enumerate(ids[1:])]
# U here is (u_k - u_I) when the reference and current images agree (small displacements)
det = X[0][0] * X[1][1] - X[1][0] * X[0][1]
Xinv = [[X[1][1] / det, -X[1][0] / det], [-X[0][1] / det, X[0][0] / det]]  # inverse of [[X0x, X1x], [X0y, X1y]]
a = [[U[0][i] * Xinv[0][j] + U[1][i] * Xinv[1][j] for j in range(2)] for i in range(2)]
f = lambda m: "[[" + ", ".join(f"{v:.6e}" for v in m[0]) + "], [" + ", ".join(f"{v:.6e}" for v in m[1]) + "]]"
print(f"area {abs(det) / 2:.6e}")
print(f"  a       {f(a)}")
print(f"  epsilon {f([[(a[i][j] + a[j][i]) / 2 for j in range(2)] for i in range(2)])}")
print(f"  omega   {f([[(a[i][j] - a[j][i]) / 2 for j in range(2)] for i in range(2)])}")
