"""Derive Kuhn's Q^m (thesis eqs. 25-26) from his assumption, with SymPy, for the m given on the command line.

The assumption: the velocity (here: displacement) is linear along each edge of a void cell. Then the cell's
mean gradient times its area is the boundary integral (divergence theorem, thesis eq. 58)

    A L = sum_k (u_k + u_{k+1})/2 (x) b^k,      b^k = (x_{k+1} - x_k) turned clockwise (outward normal * length),

for vertices x_0..x_{m-1} counter-clockwise. Eq. (25) writes the same as (1/6) sum Q_{j1 j2} du^{j1} (x) b^{j2}
with du^j = u_{j+1} - u_j. We ask which m x m matrices Q make the two equal for EVERY polygon and EVERY
displacement (an identity in the 4m coordinates), solve that linear system for the m^2 entries, and print
  - the dimension of the solution family (the freedom: sum_j du^j = 0 and sum_k b^k = 0 let one add
    c 1^T + 1 d^T, 2m - 1 dimensions),
  - the one solution that is also circulant (unchanged when the edges are renumbered from another start) and
    antisymmetric, and that it equals 3 (2 delta - m) / m, delta = (j1 - j2) mod m (grainproof's kuhn_q).
Usage: python3 qm.py 3 4 5"""
import sys

import sympy as sp


def derive(m):
    x = [sp.Matrix(sp.symbols(f"x{k}_1 x{k}_2")) for k in range(m)]
    u = [sp.Matrix(sp.symbols(f"u{k}_1 u{k}_2")) for k in range(m)]
    cw = lambda v: sp.Matrix([v[1], -v[0]])
    b = [cw(x[(k + 1) % m] - x[k]) for k in range(m)]
    du = [u[(k + 1) % m] - u[k] for k in range(m)]
    lhs = sum(((u[k] + u[(k + 1) % m]) / 2 * b[k].T for k in range(m)), sp.zeros(2, 2))
    Q = sp.Matrix(m, m, lambda i, j: sp.Symbol(f"q{i}_{j}"))
    rhs = sum((Q[i, j] * du[i] * b[j].T for i in range(m) for j in range(m)), sp.zeros(2, 2)) / 6
    coords = [s for v in x + u for s in v]
    eqs = []
    for e in (lhs - rhs):
        eqs += sp.Poly(sp.expand(e), *coords).coeffs()
    unknowns = list(Q)
    A, rhs_vec = sp.linear_eq_to_matrix(eqs, unknowns)
    family = len(unknowns) - A.rank()
    # circulant (Q_{j1 j2} depends on (j1 - j2) mod m only) and antisymmetric
    c = sp.symbols(f"c0:{m}")
    Qc = sp.Matrix(m, m, lambda i, j: c[(i - j) % m])
    sub = dict(zip(unknowns, list(Qc)))
    sol = sp.solve([e.subs(sub) for e in eqs] + [Qc[i, j] + Qc[j, i] for i in range(m) for j in range(m)], c, dict=True)
    assert len(sol) == 1, sol
    Qm = Qc.subs(sol[0])
    assert not Qm.free_symbols, "not unique"
    closed = sp.Matrix(m, m, lambda i, j: sp.Rational(3 * (2 * ((i - j) % m) - m), m) if (i - j) % m else 0)
    return Qm, family, Qm == closed


for m in map(int, sys.argv[1:]):
    Qm, family, same = derive(m)
    print(f"m = {m}: every Q that works: a family of dimension {family} (2m - 1 = {2 * m - 1}); "
          f"the circulant antisymmetric one (unique):")
    for row in Qm.tolist():
        print("  [" + " ".join(f"{str(v):>5}" for v in row) + " ]")
    print(f"  equals 3 (2 delta - m) / m: {same}")
