"""The internal shift of an HCP run and what the best fit makes of it (lesson 07). Reads a 3D MercuryDPM .data
file of a periodic run (reference = first snapshot, current = last) and the exact internal shift of
`grainproof theory --json` (theory.json), and prints:
  - the imposed strain E_yy = (L'_y - L_y)/L_y of the box;
  - the shift s of the B layers against the A layers, measured: the mean of u - E x over the B spheres minus
    the mean over the A spheres, in units of E_yy l (the theory's S_yy);
  - the best fit that u = E x + s [p in B] gives exactly (eqs. 30-33): e = E + s (x) c, c = A^-1 sum_B (x - x_mean).
Layers: sphere centres at z = a + k l sqrt(2/3); even k is A, odd k is B (the generator's stacking)."""
import json
import math
import sys


def snapshots(path):
    lines, out, k = open(path).read().split("\n"), [], 0
    while k < len(lines) and lines[k].strip():
        h = [float(v) for v in lines[k].split()]
        n = int(h[0])
        rows = [[float(v) for v in l.split()] for l in lines[k + 1:k + 1 + n]]
        out.append((h[2:5], h[5:8], [r[:3] for r in rows], None))
        k += 1 + n
    return out[0], out[-1]


def solve3(A, b):
    """x with A x = b (Cramer's rule: A is 3x3 and well conditioned here)."""
    det = lambda M: (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0])
                     + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]))
    d = det(A)
    return [det([[b[r] if c == k else A[r][c] for c in range(3)] for r in range(3)]) / d for k in range(3)]


(lo, hi, x, _), (lo2, hi2, y, _) = snapshots(sys.argv[1])
theory = json.load(open(sys.argv[2]))
L = [hi[i] - lo[i] for i in range(3)]
L2 = [hi2[i] - lo2[i] for i in range(3)]
E = [(L2[i] - L[i]) / L[i] for i in range(3)]
zs = sorted(set(round(p[2], 9) for p in x))
dz = zs[1] - zs[0]
l = dz / math.sqrt(2.0 / 3.0)
layer_b = [round((p[2] - zs[0]) / dz) % 2 == 1 for p in x]
u = []
for p, q in zip(x, y):  # the current image nearest to the reference position, in box fractions
    s = [(p[i] - lo[i]) / L[i] - (q[i] - lo2[i]) / L2[i] for i in range(3)]
    u.append([q[i] + round(s[i]) * L2[i] - p[i] for i in range(3)])
w = [[u[k][i] - E[i] * (x[k][i] - lo[i]) for i in range(3)] for k in range(len(x))]  # u - E (x - low)
nb = sum(layer_b)
na = len(x) - nb
mean = lambda rows: [sum(r[i] for r in rows) / len(rows) for i in range(3)]
sB = mean([w[k] for k in range(len(x)) if layer_b[k]])
sA = mean([w[k] for k in range(len(x)) if not layer_b[k]])
shift = [sB[i] - sA[i] for i in range(3)]
S = theory["emt_prestressed"]["internal_shift"][1][1]
S0 = theory["internal_shift"][1][1]
print(f"spheres {len(x)} ({na} in A layers, {nb} in B), l = {l:.6g} m")
print(f"imposed strain E_yy = {E[1]:.6e}")
f5 = lambda v: f"{round(v, 5) + 0.0:.5f}"  # + 0.0: no "-0.00000" for a round-off of either sign
print("measured shift of B against A / (E_yy l) = (" + ", ".join(f5(v / (E[1] * l)) for v in shift) + ")")
print(f"theory S_yy: pre-stressed {S['exact']} = {f5(S['value'])}, unstressed {S0['exact']} = {f5(S0['value'])}")
xm = mean(x)
X = [[p[i] - xm[i] for i in range(3)] for p in x]
A = [[sum(r[i] * r[j] for r in X) for j in range(3)] for i in range(3)]
c = solve3(A, [sum(X[k][i] for k in range(len(x)) if layer_b[k]) for i in range(3)])
for name, s in (("measured shift", shift[1]), ("pre-stressed theory", S["value"] * E[1] * l)):
    e = [E[1] + s * c[1], s * c[2]]
    print(f"best fit from u = E x + s [B], s the {name}: e22 = {e[0]:.6e}, e23 = {e[1]:.6e}")
