"""Kuhn's eq. (25) for one void cell, by hand: python3 one_cell.py RUN.data ID,ID,... (the cell's disk ids,
counter-clockwise, as `grainproof analyze --cells --json` lists them). Reads the first and the last snapshot
of a MercuryDPM 2D .data file (header "N time xmin ymin xmax ymax", lines "x y vx vy r angleZ omegaZ info"),
forms du^j = u_{j+1} - u_j and b^j = (x_{j+1} - x_j) turned clockwise, and prints
L = 1/(6 A) sum Q^m_{j1 j2} du^{j1} (x) b^{j2} with Q^m_{j1 j2} = 3 (2 delta - m) / m (qm.py derives it).
A bounded packing (no periodic images). Standard library only."""
import sys


def snapshots(path):
    lines = open(path).read().split("\n")
    out, i = [], 0
    while i < len(lines) and lines[i].strip():
        n = int(lines[i].split()[0])
        out.append([tuple(map(float, l.split()[:2])) for l in lines[i + 1:i + 1 + n]])
        i += n + 1
    return out


snaps = snapshots(sys.argv[1])
ids = [int(v) for v in sys.argv[2].split(",")]
x = [snaps[0][k - 1] for k in ids]
u = [(snaps[-1][k - 1][0] - snaps[0][k - 1][0], snaps[-1][k - 1][1] - snaps[0][k - 1][1]) for k in ids]
m = len(ids)
area = sum(x[k][0] * x[(k + 1) % m][1] - x[(k + 1) % m][0] * x[k][1] for k in range(m)) / 2
du = [(u[(j + 1) % m][0] - u[j][0], u[(j + 1) % m][1] - u[j][1]) for j in range(m)]
b = [(x[(j + 1) % m][1] - x[j][1], -(x[(j + 1) % m][0] - x[j][0])) for j in range(m)]
L = [[0.0, 0.0], [0.0, 0.0]]
for j1 in range(m):
    for j2 in range(m):
        d = (j1 - j2) % m
        q = 3 * (2 * d - m) / m if d else 0.0
        for a in range(2):
            for c in range(2):
                L[a][c] += q * du[j1][a] * b[j2][c]
L = [[v / (6 * area) for v in row] for row in L]
print(f"m = {m}, area {area:.6e}")
print(f"  gradient [[{L[0][0]:.6e}, {L[0][1]:.6e}], [{L[1][0]:.6e}, {L[1][1]:.6e}]]")
