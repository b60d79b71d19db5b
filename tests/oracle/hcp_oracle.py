#!/usr/bin/python3
"""Independent SymPy oracle for the exact HCP theory of grainproof (Drummen 2006, chapters 3-5).

Everything is re-derived from the lattice alone -- the stacking rule of two touching triangular
layers -- with SymPy's exact arithmetic; nothing is read from the C++ side and no printed thesis
number is typed in.  Lengths are in units of the branch length l, areas l^2, volumes l^3; elastic
constants in k/l.  Conventions (Voigt order, sphere numbering, orientations) are those of the
project brief and tests/oracle/README.md.

    /usr/bin/python3 tests/oracle/hcp_oracle.py --json      # all keys as JSON number objects
    /usr/bin/python3 tests/oracle/hcp_oracle.py             # a short human-readable summary

Every derivation is followed by exact self-checks (space filling, divergence theorem, Bagi's and
Satake's identities, Delaunay empty spheres, ...); a failed check raises OracleError, so the oracle
never prints numbers it could not confirm.

Floating point is used in exactly two places, both only to *select* candidates that are then
confirmed exactly: the neighbour/hole search in a finite patch, and the angular ordering of the
vertices of a Voronoi face.
"""
from __future__ import annotations

import argparse
import itertools
import json
import math
import sys
from fractions import Fraction

import numpy as np
import sympy as sp
from sympy import Rational as Q
from sympy import pi, sqrt


class OracleError(AssertionError):
    """An exact self-check of the oracle failed: its derivation (not the C++ code) is wrong."""


def check(condition: bool, what: str) -> None:
    if not condition:
        raise OracleError(what)


# ------------------------------------------------------------------------------------------------
# Exact arithmetic in Q(sqrt2, sqrt3) (times pi where a volume fraction is concerned)
# ------------------------------------------------------------------------------------------------
SQ3 = sqrt(3)


def canon(e):
    """Canonical form c0 + c1 sqrt2 + c2 sqrt3 + c3 sqrt6 (rational c_k), optionally times pi.

    expand() multiplies out and SymPy merges products of square roots (sqrt2*sqrt3 -> sqrt6);
    radsimp() rationalises radical denominators (solving linear systems produces them)."""
    e = sp.expand(sp.sympify(e))
    if sp.fraction(sp.together(e))[1].has(sp.Pow):  # a radical left in a denominator
        e = sp.expand(sp.radsimp(e))
    return e


def is_zero(e) -> bool:
    """Exact zero test: the canonical form is structurally 0 (the basis 1, sqrt2, sqrt3, sqrt6 is
    linearly independent over Q, and pi is transcendental over Q(sqrt2, sqrt3))."""
    return canon(e) == 0


def exact_sign(e) -> int:
    """Sign of an element of Q(sqrt2, sqrt3): 0 exactly when canonical 0, else evalf at 50 digits
    (a canonical nonzero element is not 0, and our magnitudes are far above 1e-40)."""
    e = canon(e)
    if e == 0:
        return 0
    v = sp.N(e, 50)
    check(abs(v) > sp.Float("1e-40", 50), f"sign of {e} is not resolvable")
    return 1 if v > 0 else -1


def exact_abs(e):
    e = canon(e)
    return -e if exact_sign(e) < 0 else e


def cvec(v):
    return sp.Matrix([canon(x) for x in v])


def cmat(m):
    return m.applyfunc(canon)


def dot(u, v):
    return canon((u.T * v)[0, 0])


def cross(u, v):
    return cvec(u.cross(v))


def fl(v):
    """Float copy of an exact vector (candidate selection only)."""
    return np.array([float(sp.N(x, 20)) for x in v], dtype=float)


def solve3(A, b):
    """Exact solution of the 3x3 system A x = b by Cramer's rule (radicals rationalised)."""
    det = canon(A.det())
    check(det != 0, "singular 3x3 system")
    inv_det = canon(1 / det)
    out = []
    for c in range(3):
        Ac = A.copy()
        Ac[:, c] = b
        out.append(canon(canon(Ac.det()) * inv_det))
    return sp.Matrix(out)


# ------------------------------------------------------------------------------------------------
# The lattice (thesis sec. 3.2): touching triangular layers stacked A B A B ...
# ------------------------------------------------------------------------------------------------
# Layer A: triangular lattice of unit spacing through the origin.  Layer B: over the centroid of the
# A triangle (0,0), (1,0), (1/2, sqrt3/2), at the height where a B sphere touches its three A
# spheres; the next A layer is the mirror image of the one below, so the period is twice that height.
A1 = sp.Matrix([1, 0, 0])
A2 = sp.Matrix([Q(1, 2), SQ3 / 2, 0])
_CENTROID = (sp.zeros(3, 1) + A1 + A2) / 3
_B_HEIGHT = canon(sqrt(1 - dot(_CENTROID, _CENTROID)))  # |B - A| = 1: touching spheres
B_OFFSET = cvec(_CENTROID + sp.Matrix([0, 0, _B_HEIGHT]))
C_AXIS = sp.Matrix([0, 0, canon(2 * _B_HEIGHT)])
LATTICE = sp.Matrix.hstack(A1, A2, C_AXIS)  # columns: the periodic cell (one A and one B site)


class Site:
    """A lattice site: exact position, float copy, layer 'A'/'B' and integer lattice indices."""

    __slots__ = ("x", "f", "layer", "ijk")

    def __init__(self, ijk, layer):
        i, j, k = ijk
        x = i * A1 + j * A2 + k * C_AXIS + (B_OFFSET if layer == "B" else sp.zeros(3, 1))
        self.x = cvec(x)
        self.f = fl(self.x)
        self.layer = layer
        self.ijk = ijk


def make_patch(radius: float, center=(0.0, 0.0, 0.0)):
    """All A and B sites within `radius` (float selection) of `center`."""
    n = int(math.ceil(radius)) + 2
    kz = int(math.ceil(radius / float(sp.N(C_AXIS[2])))) + 1
    out = []
    c = np.array(center)
    for i in range(-n - 2, n + 3):
        for j in range(-n - 2, n + 3):
            for k in range(-kz, kz + 1):
                for layer in ("A", "B"):
                    # cheap float pre-position before building the exact one
                    fx = np.array([i + 0.5 * j + (0.5 if layer == "B" else 0.0),
                                   math.sqrt(3) / 2 * j + (1 / (2 * math.sqrt(3)) if layer == "B" else 0.0),
                                   k * 2 * math.sqrt(2 / 3) + (math.sqrt(2 / 3) if layer == "B" else 0.0)])
                    if np.linalg.norm(fx - c) <= radius:
                        out.append(Site((i, j, k), layer))
    return out


def lattice_translation(v) -> bool:
    """True when the exact vector v is an integer combination of A1, A2, C_AXIS."""
    coeff = solve3(LATTICE, v)
    return all(c.is_Integer for c in coeff)


def nearest_neighbours(sites, center_x):
    """Sites at the smallest nonzero distance from center_x (must be 1, twelve of them)."""
    fc = fl(center_x)
    d2 = [float(np.dot(s.f - fc, s.f - fc)) for s in sites]
    dmin = min(d for d in d2 if d > 1e-9)
    cand = [s for s, d in zip(sites, d2) if abs(d - dmin) < 1e-9]
    exact_d2 = {canon(dot(s.x - center_x, s.x - center_x)) for s in cand}
    check(exact_d2 == {1}, f"nearest-neighbour distance^2 is {exact_d2}, not 1 (touching spheres)")
    # nothing strictly closer than 1 (exactly, for every site the float search put within 1.1)
    for s, d in zip(sites, d2):
        if 1e-9 < d < 1.1:
            check(exact_sign(dot(s.x - center_x, s.x - center_x) - 1) >= 0, "a site closer than l")
    check(len(cand) == 12, f"{len(cand)} nearest neighbours, not 12")
    return cand


def thesis_numbering(layer: str, sites):
    """Spheres 1..15 of Figs. 14/33/36 by the numbering rule (index 0 unused).

    1 = the center; 2..7 the in-plane neighbours counter-clockwise from +x; 8, 9, 10 the neighbours
    above with x > 0, x < 0, x = 0 (relative to 1); 11, 12, 13 the same below; 14 = 10 + a1,
    15 = 13 + a1."""
    center = sp.zeros(3, 1) if layer == "A" else B_OFFSET
    nb = nearest_neighbours(sites, center)
    rel = [cvec(s.x - center) for s in nb]
    inplane = [r for r in rel if r[2] == 0]
    above = [r for r in rel if exact_sign(r[2]) > 0]
    below = [r for r in rel if exact_sign(r[2]) < 0]
    check((len(inplane), len(above), len(below)) == (6, 3, 3), "HCP: 6 in-plane, 3 above, 3 below")
    # counter-clockwise from +x: float angle only orders; exact: the first one is (1, 0, 0)
    inplane.sort(key=lambda r: math.atan2(float(r[1]), float(r[0])) % (2 * math.pi))
    check(list(inplane[0]) == [1, 0, 0], "sphere 2 must lie on +x")

    def triple(group):
        pos = [r for r in group if exact_sign(r[0]) > 0]
        neg = [r for r in group if exact_sign(r[0]) < 0]
        zer = [r for r in group if r[0] == 0]
        check(len(pos) == len(neg) == len(zer) == 1, "one neighbour each with x>0, x<0, x=0")
        return [pos[0], neg[0], zer[0]]

    rel_num = [None, sp.zeros(3, 1)] + inplane + triple(above) + triple(below)
    rel_num.append(cvec(rel_num[10] + A1))  # 14
    rel_num.append(cvec(rel_num[13] + A1))  # 15
    pos = [None] + [cvec(center + r) for r in rel_num[1:]]
    return pos


# ------------------------------------------------------------------------------------------------
# Contact network and elastic constants (sec. 3.2-3.3)
# ------------------------------------------------------------------------------------------------
CONTACTS = list(range(2, 14))  # contact order "1-2" ... "1-13"
VOIGT = [(0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1)]  # 11, 22, 33, 23, 13, 12


def normals(pos):
    # eqs. (59)-(61): n = l/|l| with l = x_j - x_1; |l| = 1 in units of l
    out = []
    for j in CONTACTS:
        lv = cvec(pos[j] - pos[1])
        check(dot(lv, lv) == 1, f"branch 1-{j} has length^2 {dot(lv, lv)}")
        out.append(lv)
    return out


def fabric_voigt(ns):
    # eq. (79): sum over the 12 contacts of n_i n_j n_k n_l, Voigt rows (ij) and columns (kl)
    F = sp.zeros(6, 6)
    for n in ns:
        for I, (i, j) in enumerate(VOIGT):
            for J, (k, l) in enumerate(VOIGT):
                F[I, J] += n[i] * n[j] * n[k] * n[l]
    return cmat(F)


E_SYM = sp.symbols("e1:7")  # Voigt strain, engineering shears e4 = 2 eps23, e5 = 2 eps13, e6 = 2 eps12
S_SYM = sp.symbols("s1:4")  # shift of the B sublattice relative to A (units l)


def strain_tensor(e):
    e = [sp.sympify(c) for c in e]  # exact halves, also for integer input
    return sp.Matrix([[e[0], e[5] / 2, e[4] / 2],
                      [e[5] / 2, e[1], e[3] / 2],
                      [e[4] / 2, e[3] / 2, e[2]]])


def cell_bonds(nA, nB):
    """The 12 nearest-neighbour bonds of one periodic cell, each once: (n, True when A->B).

    A-A: 1-2, 1-3, 1-4 of the A sphere (1-5..1-7 are the same bonds seen from the neighbouring
    cells); B-B: 1-2, 1-3, 1-4 of the B sphere; A-B: the six bonds 1-8 .. 1-13 of the A sphere."""
    for ns in (nA, nB):
        check(all(n[2] == 0 for n in ns[:6]), "contacts 1-2 .. 1-7 lie in the layer")
        for a, b in itertools.combinations(ns[:3], 2):
            check(not is_zero(dot(a, b) + 1), "opposite in-plane bonds in one cell")
    return [(n, False) for n in nA[:3] + nB[:3]] + [(n, True) for n in nA[6:]]


def bond_energy_hessian(x):
    """Hessian of g(b) = (1/2) (1 + x - |b|)^2 (units k l^2) w.r.t. the bond vector b, as a function
    of b: SymPy differentiates the exact bond length |b| = sqrt(b.b).  Rest length 2a = (1 + x) l."""
    b = sp.symbols("b1:4")
    g = Q(1, 2) * (1 + x - sqrt(b[0] ** 2 + b[1] ** 2 + b[2] ** 2)) ** 2
    H = sp.hessian(g, b)
    return lambda n: cmat(H.subs({b[0]: n[0], b[1]: n[1], b[2]: n[2]}))


def elastic_constants(nA, nB, x, V):
    """Affine and relaxed Voigt stiffness (units k/l) and the internal shift (3x6, units l) from the
    spring energy of the two-sphere basis to second order in the strain.

    Bond vector under strain: (I + eps) n (+ s for A->B bonds).  The energy is the exact
    (1/2) k (2a - |bond|)^2 summed over the 12 bonds of the cell; its second-order part in
    q = (e, s) is (1/2) q^T K q with K = sum_bonds J^T Hess_g(n) J (J = d bond/d q is constant, so
    this is the exact second derivative).  The shift is found by minimising over s."""
    hess_g = bond_energy_hessian(x)
    q = list(E_SYM) + list(S_SYM)
    eps = strain_tensor(E_SYM)
    energy2 = 0
    for n, ab in cell_bonds(nA, nB):
        w = eps * n + (sp.Matrix(S_SYM) if ab else sp.zeros(3, 1))  # bond change to first order
        J = w.jacobian(q)
        energy2 += Q(1, 2) * (sp.Matrix(q).T * (J.T * hess_g(n) * J) * sp.Matrix(q))[0, 0]
    energy2 = sp.expand(energy2)
    # the minimum over the shift: grad_s E = 0 (a linear system in s with e as parameters)
    sol = sp.solve([sp.diff(energy2, s) for s in S_SYM], S_SYM, dict=True)
    check(len(sol) == 1, "the internal shift must be unique")
    s_of_e = sp.Matrix([canon(sol[0][s]) for s in S_SYM])
    shift = cmat(s_of_e.jacobian(E_SYM))
    check(s_of_e.subs({e: 0 for e in E_SYM}) == sp.zeros(3, 1), "shift must vanish at zero strain")
    affine = cmat(sp.hessian(energy2.subs({s: 0 for s in S_SYM}), E_SYM) / V)
    relaxed_energy = sp.expand(energy2.subs({s: s_of_e[i] for i, s in enumerate(S_SYM)}))
    relaxed = cmat(sp.hessian(relaxed_energy, E_SYM) / V)
    # the relaxed state is a minimum over s: the s-block of K is positive definite
    Kss = sp.hessian(energy2, S_SYM)
    check(all(exact_sign(canon(Kss[:k, :k].det())) > 0 for k in (1, 2, 3)), "s-block not positive")
    return affine, relaxed, shift


def emt_formula_check(nA, nB, x, V, affine, relaxed, shift):
    """Cross-check of the energy route against the closed formulas of the brief (S_ijkl etc.)."""
    delta = sp.eye(3)
    C = sp.zeros(6, 6)
    M = sp.zeros(3, 3)
    Bv = sp.zeros(3, 6)
    for n, ab in cell_bonds(nA, nB):
        for I, (i, j) in enumerate(VOIGT):
            for J, (k, l) in enumerate(VOIGT):
                S = (delta[i, k] * n[j] * n[l] + delta[i, l] * n[j] * n[k]
                     + delta[j, k] * n[i] * n[l] + delta[j, l] * n[i] * n[k]) / 4
                nnnn = n[i] * n[j] * n[k] * n[l]
                C[I, J] += nnnn - x * (S - nnnn)
        if ab:
            H = n * n.T - x * (sp.eye(3) - n * n.T)
            M += H
            for J in range(6):
                e = [0] * 6
                e[J] = 1
                Bv[:, J] += H * (strain_tensor(e) * n)
    C = cmat(C / V)
    check(C == affine, "affine stiffness: energy route != closed formula")
    Minv = cmat(M.inv())
    check(cmat(-Minv * Bv) == shift, "internal shift: minimisation != -M^-1 B")
    check(cmat(C - Bv.T * Minv * Bv / V) == relaxed, "relaxed stiffness: energy route != formula")


# ------------------------------------------------------------------------------------------------
# Dirichlet (Voronoi) cell, dual branch vectors, contact volumes (sec. 5.3.3, eqs. 49, 51)
# ------------------------------------------------------------------------------------------------
def voronoi_cell(ns):
    """Intersection of the half-spaces x . n_j <= 1/2 (center at the origin).

    Returns (vertices, faces): faces[j] = the exact vertices of the face of contact j, ordered
    counter-clockwise seen from outside."""
    fn = [fl(n) for n in ns]
    vertices = []
    for a, b, c in itertools.combinations(range(12), 3):
        A = np.array([fn[a], fn[b], fn[c]])
        if abs(np.linalg.det(A)) < 1e-9:
            continue
        xf = np.linalg.solve(A, np.full(3, 0.5))
        if max(float(np.dot(f, xf)) for f in fn) > 0.5 + 1e-9:
            continue  # clearly outside (float selection; survivors are confirmed exactly)
        if any(np.linalg.norm(xf - fl(v)) < 1e-9 for v in vertices):
            continue
        X = solve3(sp.Matrix.vstack(ns[a].T, ns[b].T, ns[c].T), sp.Matrix([Q(1, 2)] * 3))
        for n in ns:
            check(exact_sign(dot(n, X) - Q(1, 2)) <= 0, "Voronoi vertex candidate outside the cell")
        vertices.append(X)
    faces = []
    for j, n in enumerate(ns):
        on = [v for v in vertices if is_zero(dot(n, v) - Q(1, 2))]
        check(len(on) >= 3, f"face {j} has {len(on)} vertices")
        cf = sum((fl(v) for v in on), np.zeros(3)) / len(on)
        nf = fn[j]
        u = fl(on[0]) - cf
        u /= np.linalg.norm(u)
        w = np.cross(nf, u)
        on.sort(key=lambda v: math.atan2(np.dot(fl(v) - cf, w), np.dot(fl(v) - cf, u)))
        faces.append(on)
    return vertices, faces


def polygon_area_vector(poly):
    # (1/2) sum v_i x v_{i+1}: the exact area vector of a planar polygon
    s = sp.zeros(3, 1)
    for i in range(len(poly)):
        s += poly[i].cross(poly[(i + 1) % len(poly)])
    return cvec(s / 2)


def voronoi_quantities(pos):
    ns = normals(pos)
    vertices, faces = voronoi_cell(ns)
    areas, dual, cvol = [], [], []
    for j, (n, face) in enumerate(zip(ns, faces)):
        av = polygon_area_vector(face)
        check(cross(av, n) == sp.zeros(3, 1), f"face {j} area vector not along its normal")
        S = dot(av, n)
        check(exact_sign(S) > 0, f"face {j} not counter-clockwise seen from outside")
        areas.append(S)
        dual.append(cvec(S * n))  # eq. (49): h = S n, n the outward normal of polyhedron 1
        lc = n  # l_c = x_j - x_1 (unit length)
        cvol.append(canon(dot(lc, dual[-1]) / 3))  # eq. (51): V_c = l_c . h_c / 3
    # cell volume by a fan of tetrahedra from vertex 0 (independent of the pyramid formula)
    v0 = vertices[0]
    vol = 0
    for face in faces:
        if any(v == v0 for v in face):
            continue
        for i in range(1, len(face) - 1):
            vol += sp.Matrix.hstack(face[0] - v0, face[i] - v0, face[i + 1] - v0).det() / 6
    vol = canon(vol)
    # pyramid formula: every face is at distance 1/2 from the center, so V = (1/3)(1/2) sum S
    check(is_zero(vol - sum(areas) / 6), "Voronoi volume: fan != (1/6) * surface")
    # divergence theorem: sum of outward area vectors of a closed surface vanishes
    check(cvec(sum((S * n for S, n in zip(areas, ns)), sp.zeros(3, 1))) == sp.zeros(3, 1),
          "Voronoi surface not closed")
    return dict(normals=ns, vertices=vertices, faces=faces, areas=areas, dual=dual,
                contact_volumes=cvol, volume=vol)


def face_shapes(faces):
    """'trapezoid' / 'rhombus' / 'square' / other for each face, from exact side lengths (report)."""
    out = []
    for face in faces:
        m = len(face)
        sides = [cvec(face[(i + 1) % m] - face[i]) for i in range(m)]
        lens2 = [dot(s, s) for s in sides]
        if m != 4:
            out.append(f"{m}-gon")
            continue
        par = [is_zero(cross(sides[i], sides[i + 2]).norm() ** 2) for i in range(2)]
        if all(is_zero(L - lens2[0]) for L in lens2):
            out.append("square" if is_zero(dot(sides[0], sides[1])) else "rhombus")
        elif par[0] != par[1]:
            out.append("trapezoid")
        else:
            out.append("quadrilateral")
    return out


# ------------------------------------------------------------------------------------------------
# Delaunay space cells and Bagi's complementary area vectors (sec. 2.2.1 eqs. 14-21, sec. 5.3.1)
# ------------------------------------------------------------------------------------------------
def delaunay_holes(sites):
    """Regular tetrahedral holes (4 mutually touching spheres) and octahedral holes (6 spheres at
    distance 1/sqrt2 from a center) of the patch, with the empty-sphere property checked."""
    F = np.array([s.f for s in sites])
    D2 = ((F[:, None, :] - F[None, :, :]) ** 2).sum(-1)
    N = len(sites)
    adj = [set() for _ in range(N)]
    for i in range(N):
        for j in range(i + 1, N):
            if abs(D2[i, j] - 1) < 1e-9:
                check(dot(sites[i].x - sites[j].x, sites[i].x - sites[j].x) == 1, "contact")
                adj[i].add(j)
                adj[j].add(i)
    tets = set()
    for i in range(N):
        for j in adj[i]:
            if j < i:
                continue
            common = sorted(adj[i] & adj[j])
            for k, l in itertools.combinations(common, 2):
                if l in adj[k]:
                    tets.add(frozenset((i, j, k, l)))
    octs = set()
    for i in range(N):
        for j in range(i + 1, N):
            if abs(D2[i, j] - 2) < 1e-9:
                m = (F[i] + F[j]) / 2
                ring = [k for k in range(N) if abs(((F[k] - m) ** 2).sum() - 0.5) < 1e-9]
                if len(ring) == 6:
                    octs.add(frozenset(ring))
    # exact confirmation and empty spheres
    for t in tets:
        idx = sorted(t)
        X = [sites[k].x for k in idx]
        A = sp.Matrix.vstack(*[2 * (X[k] - X[0]).T for k in (1, 2, 3)])
        rhs = sp.Matrix([dot(X[k], X[k]) - dot(X[0], X[0]) for k in (1, 2, 3)])
        cc = solve3(A, rhs)
        r2 = dot(X[0] - cc, X[0] - cc)
        check(r2 == Q(3, 8), f"tetrahedral hole circumradius^2 {r2}")
        _empty_sphere(sites, cc, r2, t)
    for o in octs:
        idx = sorted(o)
        X = [sites[k].x for k in idx]
        cc = cvec(sum(X, sp.zeros(3, 1)) / 6)
        for x in X:
            check(dot(x - cc, x - cc) == Q(1, 2), "octahedral hole vertices not co-spherical")
        _empty_sphere(sites, cc, Q(1, 2), o)
    return [tuple(sorted(t)) for t in tets], [Octahedron(sites, o) for o in octs]


def _empty_sphere(sites, cc, r2, members):
    fc, fr2 = fl(cc), float(r2)
    for k, s in enumerate(sites):
        d = float(np.dot(s.f - fc, s.f - fc))
        if d < fr2 + 1e-6:
            e = exact_sign(dot(s.x - cc, s.x - cc) - r2)
            check(e >= 0, "a site strictly inside a Delaunay circumsphere")
            check((e == 0) == (k in members), "a co-spherical site outside the hole")


class Octahedron:
    """An octahedral hole: its six sites, its three diagonals (each joins an A and a B site) and,
    for each diagonal, the equator around it as a 4-cycle of touching spheres."""

    def __init__(self, sites, members):
        self.members = tuple(sorted(members))
        self.diagonals = []
        for p, q in itertools.combinations(self.members, 2):
            v = cvec(sites[q].x - sites[p].x)
            if dot(v, v) == 2:
                check({sites[p].layer, sites[q].layer} == {"A", "B"}, "diagonal must join A and B")
                ring = [k for k in self.members if k not in (p, q)]
                cyc = [ring[0]]
                while len(cyc) < 4:
                    nxt = [k for k in ring if k not in cyc and
                           dot(sites[k].x - sites[cyc[-1]].x, sites[k].x - sites[cyc[-1]].x) == 1]
                    cyc.append(nxt[0])
                check(dot(sites[cyc[0]].x - sites[cyc[3]].x, sites[cyc[0]].x - sites[cyc[3]].x) == 1,
                      "octahedron equator is not a closed 4-cycle")
                self.diagonals.append((p, q, v, cyc))
        check(len(self.diagonals) == 3, "an octahedron has three diagonals")
        self.kind = octahedron_class(sites, self.members)

    def split(self, direction):
        """The 4 tetrahedra of the split along the diagonal parallel to `direction`."""
        fd = fl(direction)
        chosen = [dg for dg in self.diagonals
                  if np.linalg.norm(np.cross(fl(dg[2]), fd)) < 1e-9 and
                  cross(dg[2], direction) == sp.zeros(3, 1)]  # float selection, exact confirmation
        check(len(chosen) == 1, "exactly one diagonal must be parallel to the split direction")
        p, q, _, cyc = chosen[0]
        return [tuple(sorted((p, q, cyc[i], cyc[(i + 1) % 4]))) for i in range(4)]


def octahedron_class(sites, o):
    """'upper' (A triangle below, B above) or 'lower' (B below, A above)."""
    zs = sorted({sites[k].x[2] for k in o}, key=lambda z: float(z))
    check(len(zs) == 2, "an octahedral hole spans two layers")
    low = {sites[k].layer for k in o if sites[k].x[2] == zs[0]}
    check(len(low) == 1, "a triangle of an octahedral hole lies in one layer")
    return "upper" if low == {"A"} else "lower"


def space_cells(sites, tets, octs, upper_dir, lower_dir):
    cells = list(tets)
    for o in octs:
        cells += o.split(upper_dir if o.kind == "upper" else lower_dir)
    return cells


def a_vectors(X):
    """eq. (16): a^k = -b^k / 3, b^k the outward area vector of the face not containing node k."""
    out = []
    for k in range(4):
        f = [X[i] for i in range(4) if i != k]
        b = cvec((f[1] - f[0]).cross(f[2] - f[0]) / 2)
        if exact_sign(dot(b, X[k] - f[0])) > 0:  # must point away from node k
            b = -b
        out.append(cvec(-b / 3))
    check(cvec(sum(out, sp.zeros(3, 1))) == sp.zeros(3, 1), "tetrahedron not closed")
    return out


def tet_volume(X):
    return canon(exact_abs(sp.Matrix.hstack(X[1] - X[0], X[2] - X[0], X[3] - X[0]).det()) / 6)


class Tessellation:
    """The complete space-cell system of the patch for one subdivision of the octahedra."""

    def __init__(self, sites, tets, octs, upper_dir, lower_dir):
        self.sites = sites
        self.cells = space_cells(sites, tets, octs, upper_dir, lower_dir)
        self._a = {}
        self._by_edge = {}
        for c in self.cells:
            for p, q in itertools.combinations(c, 2):
                self._by_edge.setdefault(frozenset((p, q)), []).append(c)

    def a(self, cell):
        if cell not in self._a:
            X = [self.sites[k].x for k in cell]
            self._a[cell] = dict(zip(cell, a_vectors(X)))
        return self._a[cell]

    def complementary_area(self, m, n):
        # eq. (20), D = 3: d^{mn} = 1/(D+1) sum_t (a^{m(t)} - a^{n(t)}) over the cells with edge m-n
        cells = self._by_edge.get(frozenset((m, n)), [])
        check(len(cells) >= 3, f"edge {m}-{n} is not an edge of the tessellation")
        # the link of an interior edge is a closed cycle: every other node appears twice
        count = {}
        for c in cells:
            for k in c:
                if k not in (m, n):
                    count[k] = count.get(k, 0) + 1
        check(set(count.values()) == {2}, f"edge {m}-{n}: cells around it do not close (patch?)")
        d = sp.zeros(3, 1)
        for c in cells:
            a = self.a(c)
            d += a[m] - a[n]
        return cvec(d / 4)

    def edges(self):
        return list(self._by_edge)


def _key_vec(v):
    return tuple(round(float(c), 9) for c in v)


def edge_class(sites, p, q):
    """Translation class of edge p-q: the layer of an end and the vector to the other end."""
    a, b = sites[p], sites[q]
    return frozenset({(a.layer, _key_vec(b.f - a.f)), (b.layer, _key_vec(a.f - b.f))})


def cell_class(sites, cell):
    return frozenset((sites[p].layer, frozenset(_key_vec(sites[q].f - sites[p].f)
                                                for q in cell if q != p)) for p in cell)


def index_of(sites, x):
    hits = [k for k, s in enumerate(sites) if s.x == x]
    check(len(hits) == 1, f"site {list(x)} not (uniquely) in the patch")
    return hits[0]


EDGES_TABLE18 = ["1-2", "1-3", "1-4", "1-8", "1-9", "1-10", "1-14", "10-14", "8-10", "9-10",
                 "1-11", "1-12", "1-13", "1-15"]
CONTACT_EDGES = [e for e in EDGES_TABLE18 if e not in ("1-14", "1-15")]
UPPER_DIAGONALS = ["1-14", "2-10", "7-8"]  # the three diagonals of the upper octahedron 1,2,7,8,10,14
LOWER_DIAGONALS = ["1-15", "2-13", "7-11"]  # and of the lower one 1,2,7,11,13,15


def bagi(pos_A, sites, tets, octs, upper, lower):
    """Complementary area vectors of the 14 edges of one representative unit (12 contact edges plus
    the two chosen octahedron diagonals) and the sum of (x_m - x_n) (x) d^{mn} over them."""
    def vec(name):
        m, n = (int(t) for t in name.split("-"))
        return cvec(pos_A[n] - pos_A[m])

    tess = Tessellation(sites, tets, octs, vec(upper), vec(lower))
    names = CONTACT_EDGES + [upper, lower]
    d = {}
    total = sp.zeros(3, 3)
    for name in names:
        m, n = (int(t) for t in name.split("-"))
        im, i_n = index_of(sites, pos_A[m]), index_of(sites, pos_A[n])
        d[name] = tess.complementary_area(im, i_n)
        total += (pos_A[m] - pos_A[n]) * d[name].T
    # the 14 edges are one of each translation class, and there are 14 classes
    cls = [edge_class(sites, index_of(sites, pos_A[int(a)]), index_of(sites, pos_A[int(b)]))
           for a, b in (nm.split("-") for nm in names)]
    check(len(set(cls)) == 14, "the 14 representative edges are not 14 different classes")
    all_cls = {edge_class(sites, *tuple(e)) for e in tess.edges()}
    check(set(cls) <= all_cls and len(all_cls) == 14, f"{len(all_cls)} edge classes, not 14")
    return d, cmat(total), tess, cls


def periodic_route_check(tess, sites):
    """The 12 space-cell classes of one periodic cell (eq. 172) and their volumes (eq. 171)."""
    reps = {}
    for c in tess.cells:
        reps.setdefault(cell_class(sites, c), c)
    check(len(reps) == 12, f"{len(reps)} space cells per periodic cell, not 12 (eq. 172)")
    vols = [tet_volume([sites[k].x for k in c]) for c in reps.values()]
    check(all(v == sqrt(2) / 12 for v in vols), "space cell volumes are not all sqrt2/12")
    return reps, vols


# ------------------------------------------------------------------------------------------------
# Packings of sec. 4.2 (eqs. 120-141) and volume fractions (sec. 3.5, 5.2.1)
# ------------------------------------------------------------------------------------------------
A_RADIUS = Q(107, 100000)  # m
DELTA = Q(1, 1000000)  # m
L_BRANCH = 2 * A_RADIUS - DELTA  # eq. (120): spacing 2a - delta
WALL_SIZES = [(4, 2, 2), (6, 3, 3), (8, 4, 4), (10, 5, 5), (12, 6, 6), (14, 7, 7), (16, 8, 8),
              (20, 10, 10), (26, 13, 13), (30, 15, 15), (34, 17, 17)]  # Table 6
PERIODIC_SIZES = [(4, 2, 2), (6, 3, 3), (8, 4, 4), (10, 5, 5), (12, 6, 6), (14, 7, 7),
                  (16, 8, 8)]  # Table 8


class Surd:
    """r + s*sqrt(m) with Fractions (one fixed m per coordinate): exact, cheap, for 38 000 spheres."""

    __slots__ = ("r", "s")

    def __init__(self, r, s=0):
        self.r, self.s = Fraction(r), Fraction(s)

    def __add__(self, o):
        return Surd(self.r + o.r, self.s + o.s)

    def key(self):
        return (self.r, self.s)


def _fr(x):
    return Fraction(int(sp.numer(x)), int(sp.denom(x)))


def wall_positions(n, p, q):
    """Sphere centers of the wall-bounded packing, Appendix B.2 loops with eqs. (131)-(137).

    x in metres (rational); y = r + s*sqrt3; z = r + s*sqrt(2/3).  Eq. (132) is used with (i-1),
    where the thesis prints (n-1).  B layers: x 'the reverse' of A (odd B rows take the even-A x
    formula with n-1 spheres, even B rows the odd-A formula with n), y shifted by l/(2 sqrt3)."""
    a, d, l = _fr(A_RADIUS), _fr(DELTA), _fr(L_BRANCH)
    x_odd = lambda i: Surd(l * (i - 1) + a - d)  # eq. (131)
    x_even = lambda i: Surd(l * (i - 1) + l / 2 + a - d)  # eq. (132), (i-1)
    y_odd = lambda j: Surd(a - d, l * (j - 1))  # eq. (133): (1/2)sqrt3 l (j-1) 2
    y_even = lambda j: Surd(a - d, l * (j - 1) + l / 2)  # eq. (134)
    y_shift = Surd(0, l / 6)  # l/(2 sqrt3) = (l/6) sqrt3
    z_A = lambda k: Surd(a - d, 2 * l * (k - 1))  # eq. (136), in units of sqrt(2/3)
    z_B = lambda k: Surd(a - d, 2 * l * (k - 1) + l)  # eq. (137)
    out = []
    for k in range(1, q + 1):
        for j in range(1, p + 1):
            out += [("A", x_odd(i), y_odd(j), z_A(k)) for i in range(1, n + 1)]
            out += [("A", x_even(i), y_even(j), z_A(k)) for i in range(1, n)]
        for j in range(1, p):
            out += [("B", x_even(i), y_odd(j) + y_shift, z_B(k)) for i in range(1, n)]
            out += [("B", x_odd(i), y_even(j) + y_shift, z_B(k)) for i in range(1, n + 1)]
        # eq. (135): the last (odd) row of a B layer
        out += [("B", x_even(i), Surd(a - d, l * (p - 1) + l / 6), z_B(k)) for i in range(1, n)]
    return out


def wall_box(n, p, q):
    """Wall positions, eqs. (138)-(140) (left, front, bottom walls at 0)."""
    a, d, l = A_RADIUS, DELTA, L_BRANCH
    Lx = l * (n - 1) + 2 * a - 2 * d
    Ly = SQ3 / 2 * l * (p - 1) * 2 + SQ3 / 2 * l + 2 * a - 2 * d
    Lz = sqrt(Q(2, 3)) * l * (q - 1) * 2 + sqrt(Q(2, 3)) * l + 2 * a - 2 * d
    return Lx, Ly, Lz


def _float_xyz(pts):
    return np.array([[float(px.r), float(py.r) + float(py.s) * math.sqrt(3),
                      float(pz.r) + float(pz.s) * math.sqrt(2 / 3)] for _, px, py, pz in pts])


def wall_counts():
    out = []
    a = A_RADIUS
    for n, p, q in WALL_SIZES:
        pts = wall_positions(n, p, q)
        N = len({(px.key(), py.key(), pz.key()) for _, px, py, pz in pts})
        check(N == len(pts), f"wall ({n},{p},{q}): coinciding sphere centers")
        check(N == (4 * n * p - 2 * p - n) * q, f"wall ({n},{p},{q}): count != eq. (141)")
        Lx, Ly, Lz = wall_box(n, p, q)
        X = _float_xyz(pts)
        # every sphere inside the walls, pressing into them by at most delta (float check: the
        # margins are ~1e-3 m, the rounding ~1e-18 m)
        box = np.array([float(Lx), float(Ly), float(Lz)])
        lo = float(a - DELTA) - 1e-12
        check(bool((X >= lo).all() and (box[None, :] - X >= lo).all()), "sphere outside the walls")
        if N <= 1600:  # pairwise overlap check: no two centers closer than l
            D = np.sqrt(((X[:, None, :] - X[None, :, :]) ** 2).sum(-1)) + np.eye(N) * 1.0
            check(abs(D.min() - float(L_BRANCH)) < 1e-12, "wall packing: centers closer than l")
        vf = canon(N * Q(4, 3) * pi * a ** 3 / (Lx * Ly * Lz))
        out.append(dict(n=n, p=p, q=q, N=N, volume_fraction=vf, box=(canon(Lx), canon(Ly), canon(Lz)),
                        volume=canon(Lx * Ly * Lz)))
    return out


def periodic_counts():
    out = []
    a, l = A_RADIUS, L_BRANCH
    for n, p, q in PERIODIC_SIZES:
        # Appendix B.1 with eqs. (120)-(125): 4 rows types (odd/even rows of A/B layers), n each
        pts = set()
        for k in range(q):
            for j in range(p):
                for i in range(n):
                    for layer, xo, yo, zo in (("A", 0, 0, 0), ("A", Q(1, 2), 3, 0),
                                              ("B", Q(1, 2), 1, 1), ("B", 0, 4, 1)):
                        # x in l, y in l sqrt3/6, z in l sqrt(2/3) (offsets a/2 dropped: a shift)
                        pts.add((i + xo, 6 * j + yo, 2 * k + zo))
        N = len(pts)
        check(N == 4 * n * p * q, f"periodic ({n},{p},{q}): count != eq. (130)")
        Lx, Ly, Lz = l * n, SQ3 * l * p, 2 * sqrt(Q(2, 3)) * l * q  # eqs. (127)-(129), sqrt3 restored
        if N <= 600:  # minimum-image: every sphere touches exactly 12 others at distance l
            P = np.array([[float(x), float(y) * math.sqrt(3) / 6, float(z) * math.sqrt(2 / 3)]
                          for x, y, z in pts])
            box = np.array([n, math.sqrt(3) * p, 2 * math.sqrt(2 / 3) * q])
            dd = P[:, None, :] - P[None, :, :]
            dd -= box * np.round(dd / box)
            D = np.sqrt((dd ** 2).sum(-1)) + np.eye(N) * 9
            check(abs(D.min() - 1) < 1e-12, "periodic packing: nearest distance != l")
            check(bool(((np.abs(D - 1) < 1e-9).sum(1) == 12).all()), "periodic: not 12 contacts")
        vf = canon(N * Q(4, 3) * pi * a ** 3 / (Lx * Ly * Lz))
        out.append(dict(n=n, p=p, q=q, N=N, volume_fraction=vf, box=(canon(Lx), canon(Ly), canon(Lz)),
                        volume=canon(Lx * Ly * Lz)))
    return out


def spherical_cap_volume(radius, height):
    # volume of a cap of `height` cut from a sphere of `radius`: integral of pi (r^2 - z^2) dz
    z = sp.Symbol("z")
    return sp.integrate(pi * (radius ** 2 - z ** 2), (z, radius - height, radius))


def volume_fraction_overlap(contacts_per_cell):
    """Perfect periodic HCP at the thesis parameters: spheres of radius a on spacing l = 2a - delta."""
    a, d = A_RADIUS, DELTA
    l = L_BRANCH
    box = exact_abs(LATTICE.det()) * l ** 3  # per 2 spheres
    spheres = 2 * Q(4, 3) * pi * a ** 3
    h = d / 2  # each sphere's cap: a - l/2
    check(h == a - l / 2, "cap height")
    lens = 2 * spherical_cap_volume(a, h)
    # lenses are disjoint: the lens radius sqrt(a^2 - (a-h)^2) is far below the distance l/2
    # between neighbouring contact points on one sphere
    r_lens2 = a ** 2 - (a - h) ** 2
    check(4 * (r_lens2 + h ** 2) < (l / 2) ** 2, "lenses of neighbouring contacts would intersect")
    return dict(sphere_volume_over_box=canon(spheres / box),
                solid_fraction_lens_corrected=canon((spheres - contacts_per_cell * lens) / box),
                lens_volume=canon(lens))  # m^3


# ------------------------------------------------------------------------------------------------
# Assemble all keys
# ------------------------------------------------------------------------------------------------
def derive():
    sites = make_patch(3.3)
    pos = {"A": thesis_numbering("A", sites), "B": thesis_numbering("B", sites)}
    nA, nB = normals(pos["A"]), normals(pos["B"])
    # eq. (67): for a B sphere the y components of contacts 8..13 flip, 2..7 are unchanged
    for k, (a, b) in enumerate(zip(nA, nB)):
        flip = sp.Matrix([a[0], -a[1], a[2]]) if k >= 6 else a
        check(b == flip, f"eq. (67) does not hold for contact 1-{k + 2}")

    V = exact_abs(LATTICE.det())  # unit cell (one A, one B site)
    # contacts per periodic cell: 12 per sphere, each shared by two spheres
    contacts_per_cell = (len(nA) + len(nB)) // 2
    check(contacts_per_cell == 12, "12 contacts per cell")

    fabric = fabric_voigt(nA)
    check(fabric == fabric_voigt(nB), "eq. (81): the B sphere must give the same fabric")
    aff, rel, shift = elastic_constants(nA, nB, 0, V)
    check(aff == cmat(fabric / V), "harmonic affine stiffness != fabric / V")
    emt_formula_check(nA, nB, 0, V, aff, rel, shift)
    x_pre = canon(DELTA / L_BRANCH)
    aff_p, rel_p, shift_p = elastic_constants(nA, nB, x_pre, V)
    emt_formula_check(nA, nB, x_pre, V, aff_p, rel_p, shift_p)
    for M in (aff, rel, aff_p, rel_p):
        check(M == M.T, "stiffness not symmetric")

    vA, vB = voronoi_quantities(pos["A"]), voronoi_quantities(pos["B"])
    check(is_zero(vA["volume"] + vB["volume"] - V), "Voronoi cells of A and B do not fill the cell")
    check(is_zero(vA["volume"] - vB["volume"]), "A and B Voronoi cells differ in volume")
    check(len(vA["vertices"]) == 14, "trapezo-rhombic dodecahedron has 14 vertices")

    # Satake's identities over one periodic cell: each contact once = half of A's + half of B's
    l_outer_h = sp.zeros(3, 3)
    cv_sum = 0
    for v in (vA, vB):
        for n, h, c in zip(v["normals"], v["dual"], v["contact_volumes"]):
            l_outer_h += n * h.T / 2
            cv_sum += c / 2
    l_outer_h, cv_sum = cmat(l_outer_h), canon(cv_sum)

    tets, octs = delaunay_holes(sites)
    d_thesis, bagi_thesis, tess, cls = bagi(pos["A"], sites, tets, octs, "1-14", "1-15")
    reps, vols = periodic_route_check(tess, sites)
    _periodic_d_check(tess, reps, sites, pos["A"], d_thesis)
    space_cell_volume = vols[0]
    subdivisions = {}
    for up in UPPER_DIAGONALS:
        for lo in LOWER_DIAGONALS:
            _, tot, _, _ = bagi(pos["A"], sites, tets, octs, up, lo)
            check(tot == cmat(V * sp.eye(3)), f"Bagi identity fails for upper:{up},lower:{lo}")
            subdivisions[f"upper:{up},lower:{lo}"] = {"bagi_sum_l_outer_d": tot}
    check(bagi_thesis == cmat(V * sp.eye(3)), "Bagi identity (thesis subdivision)")
    check(cv_sum == V, "Satake: contact volumes of a cell do not sum to its volume")
    # Satake: each Voronoi face counted from both sides gives h (x) l, so sum l (x) h = V I
    check(l_outer_h == cmat(V * sp.eye(3)), "Satake identity sum l (x) h = V I")

    energy_coeff = canon(contacts_per_cell * Q(1, 2) / V)  # eqs. (91), (115): u = coeff k delta^2/l^3

    shapes = face_shapes(vA["faces"])
    check(shapes[:6] == ["trapezoid"] * 6 and shapes[6:] == ["rhombus"] * 6,
          f"trapezo-rhombic dodecahedron: in-plane faces trapezoids, the others rhombi ({shapes})")
    overlap = volume_fraction_overlap(contacts_per_cell)
    walls, periodic = wall_counts(), periodic_counts()
    # keys the C++ output may carry beside the required ones: compared where present
    optional = {
        "sphere_positions_A": {str(k): pos["A"][k] for k in range(1, 16)},
        "fabric_voigt_B": fabric_voigt(nB),
        "volume_fraction_overlap": {"lens_volume": overlap.pop("lens_volume")},
        "wall_counts": [{"box": list(w.pop("box")), "volume": w.pop("volume")} for w in walls],
        "periodic_counts": [{"box": list(w.pop("box")), "volume": w.pop("volume")} for w in periodic],
    }

    return {
        "normals_A": nA,
        "normals_B": nB,
        "fabric_voigt": fabric,
        "emt_affine_voigt": aff,
        "emt_relaxed_voigt": rel,
        "internal_shift": shift,
        "emt_prestressed": {"delta_over_l": x_pre, "affine_voigt": aff_p, "relaxed_voigt": rel_p,
                            "internal_shift": shift_p},
        "unit_cell_volume": V,
        "volume_fraction": canon(2 * Q(4, 3) * pi * Q(1, 2) ** 3 / V),  # eqs. (82)-(90)
        "volume_fraction_overlap": overlap,
        "energy_density_coefficient": energy_coeff,
        "voronoi_face_areas_A": vA["areas"],
        "voronoi_face_areas_B": vB["areas"],
        "voronoi_cell_volume": vA["volume"],
        "dual_branch_A": vA["dual"],
        "dual_branch_B": vB["dual"],
        "contact_volumes_A": vA["contact_volumes"],
        "complementary_area": {name: d_thesis[name] for name in EDGES_TABLE18},
        "space_cell_volume": space_cell_volume,
        "identities": {
            "bagi_sum_l_outer_d": bagi_thesis,
            "satake_sum_l_outer_h": l_outer_h,
            "satake_sum_contact_volumes": cv_sum,
            "space_cell_volume_sum": canon(sum(vols)),
        },
        "complementary_area_subdivisions": subdivisions,
        "wall_counts": walls,
        "periodic_counts": periodic,
    }, {"optional": optional, "face_shapes_A": shapes, "voronoi_vertices_A": vA["vertices"],
        "tetrahedral_holes_in_patch": len(tets), "octahedral_holes_in_patch": len(octs)}


def _periodic_d_check(tess, reps, sites, posA, d):
    """d^{mn} again, from the 12 space-cell classes of one periodic cell (eq. 20 summed per cell)."""
    for name, dv in d.items():
        m, n = (int(t) for t in name.split("-"))
        im, i_n = index_of(sites, posA[m]), index_of(sites, posA[n])
        lay_m, vec = sites[im].layer, _key_vec(sites[i_n].f - sites[im].f)
        acc = sp.zeros(3, 1)
        hits = 0
        for c in reps.values():
            a = tess.a(c)
            for p, q in itertools.permutations(c, 2):
                if sites[p].layer == lay_m and _key_vec(sites[q].f - sites[p].f) == vec:
                    check(lattice_translation(cvec(sites[p].x - sites[im].x)), "not a translate")
                    acc += a[p] - a[q]
                    hits += 1
        check(hits >= 3, f"edge {name}: too few cells in the periodic route")
        check(cvec(acc / 4) == dv, f"edge {name}: periodic route != patch route")


# ------------------------------------------------------------------------------------------------
# JSON output: every number as {"exact", "value", "decimal"}
# ------------------------------------------------------------------------------------------------
def number_object(e):
    e = canon(e)
    return {"exact": sp.sstr(e), "value": float(sp.N(e, 40)), "decimal": sp.sstr(sp.N(e, 30))}


def to_json(obj):
    if isinstance(obj, dict):
        return {k: to_json(v) for k, v in obj.items()}
    if isinstance(obj, sp.MatrixBase):
        if obj.shape[1] == 1:
            return [number_object(x) for x in obj]
        return [[number_object(obj[i, j]) for j in range(obj.shape[1])] for i in range(obj.shape[0])]
    if isinstance(obj, (list, tuple)):
        return [to_json(v) for v in obj]
    if isinstance(obj, int):
        return obj
    return number_object(obj)


def oracle_json():
    keys, _ = derive()
    return to_json(keys)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", action="store_true", help="print every key as JSON")
    args = ap.parse_args(argv)
    keys, extra = derive()
    if args.json:
        json.dump(to_json(keys), sys.stdout, indent=1)
        print()
        return 0
    print("unit cell volume", keys["unit_cell_volume"], " volume fraction", keys["volume_fraction"])
    print("fabric (Voigt)", keys["fabric_voigt"].tolist())
    print("relaxed EMT", keys["emt_relaxed_voigt"].tolist())
    print("internal shift", keys["internal_shift"].tolist())
    print("Voronoi face areas A", keys["voronoi_face_areas_A"], "shapes", extra["face_shapes_A"])
    print("Voronoi cell volume", keys["voronoi_cell_volume"])
    for k, v in keys["complementary_area"].items():
        print("d", k, list(v))
    print("wall", [(w["n"], w["N"], sp.N(w["volume_fraction"], 6)) for w in keys["wall_counts"]])
    return 0


if __name__ == "__main__":
    sys.exit(main())
