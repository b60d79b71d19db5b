#!/usr/bin/python3
"""SymPy oracle of Satake's strain (eq. 56) on the thesis' centre selection of a periodic HCP (Table 23).

On a perfect HCP under u = E x + s [p in B] (affine field plus the B-sublattice shift) Satake's strain of a
selection, over the contacts with both spheres selected, is

    e_kk = E_kk (3/n) sum_c n_ck^2  +  (s_k / l) (3/n) sum_c (b_n - b_m) n_ck

if every power face has the same area (h_c = S n_c, V_c = l S / 3).  This oracle derives, with exact
arithmetic and from the lattice alone (tests/oracle/hcp_oracle.py's stacking rule; nothing read from the
C++ side):
  1. the 12 Dirichlet faces of an A and of a B sphere all have area sqrt2/4 (l = 1), so the formula holds;
  2. the 48 sites nearest the box centre of P_1000 (n = 10, p = 5, q = 5; radius 1.07e-3 m, overlap 1e-6 m,
     site 1 at a/2 from the low faces: eq. 120), a selection that needs no tie-break (the 48th and 49th
     distances differ);
  3. the identity (3/n) sum n_k^2 and the lever (3/n) sum (b_n - b_m) n_k of that selection, exactly.
It prints them and, with --check, fails unless the identities are 247/244, 719/732, 184/183 and the y lever
5 sqrt3/366 (what tests/validation/strain_levers_test.cpp asserts and verify/cases/table23_P_1000_*.toml use).

    /usr/bin/python3 tests/oracle/centre_selection_oracle.py [--check]
"""
from __future__ import annotations

import argparse
import math
import os
import sys

import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hcp_oracle as ho  # noqa: E402

Q = sp.Rational
SQ3 = sp.sqrt(3)
SQ2 = sp.sqrt(2)


def equal_faces():
    """Every face of the A and the B Dirichlet cell has area sqrt2/4 (exact)."""
    for layer in ("A", "B"):
        centre = ho.Site((0, 0, 0), layer)
        patch = ho.make_patch(2.5, center=tuple(centre.f))
        nb = ho.nearest_neighbours(patch, centre.x)
        ns = [ho.cvec(s.x - centre.x) for s in nb]
        _, faces = ho.voronoi_cell(ns)
        for n, face in zip(ns, faces):
            S = ho.dot(ho.polygon_area_vector(face), n)
            ho.check(ho.is_zero(S - SQ2 / 4), f"layer {layer}: a face of area {S}, not sqrt2/4")
    return SQ2 / 4


def periodic_sites(n, p, q):
    """The orthorhombic periodic HCP of eqs. 120-130 in units of l, site (0,0,0) at the origin:
    rows j = 0..2p-1 at y = j sqrt3/2 (odd rows shifted by 1/2), layers k = 0..2q-1 at z = k sqrt(2/3),
    B layers (odd k) shifted by (1/2, 1/(2 sqrt3)). Returns [(exact position, is_B)]."""
    h = sp.sqrt(Q(2, 3))
    out = []
    for k in range(2 * q):
        b = k % 2 == 1
        for j in range(2 * p):
            for i in range(n):
                x = i + Q(j % 2, 2) + (Q(1, 2) if b else 0)
                y = j * SQ3 / 2 + (SQ3 / 6 if b else 0)
                out.append((sp.Matrix([x, y, k * h]), b))
    return out, [sp.Integer(n), p * SQ3, 2 * q * h]


def min_image(d, L):
    out = []
    for k in range(3):
        v = d[k]
        m = round(float(v / L[k]))
        out.append(sp.expand(v - m * L[k]))
    return sp.Matrix(out)


def centre_selection(sites, L, origin, count):
    """The `count` sites nearest the box centre (minimum image). Distances are ordered in 40-digit floats
    and the gap between the last selected and the first left out is confirmed exactly nonzero."""
    c = sp.Matrix([L[k] / 2 - origin for k in range(3)])
    d2 = []
    for idx, (x, _) in enumerate(sites):
        d = min_image(x - c, L)
        e = sp.expand(d.dot(d))
        d2.append((sp.N(e, 40), e, idx))
    d2.sort(key=lambda t: (t[0], t[2]))
    gap = sp.N(d2[count][1] - d2[count - 1][1], 40)
    ho.check(gap > sp.Float("1e-30"), f"the {count}th and {count + 1}th distances tie: the selection needs the index order")
    return [t[2] for t in d2[:count]], float(gap)


def weighted_identity(sites, L, sel, area):
    """(sum l (x) h)_kk / V over the selected contacts with face areas area(d) (d the branch vector): the
    tessellation's identity from first principles, for --self-test's planted face areas."""
    num = [sp.Integer(0)] * 3
    vol = sp.Integer(0)
    for a in range(len(sel)):
        for b in range(a + 1, len(sel)):
            d = min_image(sites[sel[b]][0] - sites[sel[a]][0], L)
            if float(d.norm()) > 1.2:
                continue
            S = area(d)
            vol += S / 3
            for k in range(3):
                num[k] += S * d[k] ** 2
    return [sp.nsimplify(sp.radsimp(sp.expand(v / vol))) for v in num]


def identity_and_lever(sites, L, sel):
    ids = [sp.Integer(0)] * 3
    lev = [sp.Integer(0)] * 3
    pairs = 0
    for a in range(len(sel)):
        for b in range(a + 1, len(sel)):
            (xm, bm), (xn, bn) = sites[sel[a]], sites[sel[b]]
            d = min_image(xn - xm, L)
            if float(d.norm()) > 1.2:
                continue
            ho.check(ho.is_zero(sp.expand(d.dot(d)) - 1), "a selected pair closer than sqrt2 that is not a contact")
            pairs += 1
            for k in range(3):
                ids[k] += d[k] ** 2
                lev[k] += (int(bn) - int(bm)) * d[k]
    return [sp.nsimplify(sp.expand(3 * v / pairs)) for v in ids], [sp.radsimp(sp.expand(3 * v / pairs)) for v in lev], pairs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--self-test", action="store_true",
                    help="plant the thesis' Table 22 face areas (squares of 3/8 on the out-of-plane faces): the counting "
                         "identity must then no longer be the tessellation's")
    args = ap.parse_args()
    S = equal_faces()
    a, delta = Q(107, 100000), Q(1, 1000000)  # Table 15: a = 1.07e-3 m, delta = 1e-6 m
    l = 2 * a - delta
    origin = (a / 2) / l  # eq. 120: site 1 at a/2 from the low faces, in units of l
    sites, L = periodic_sites(10, 5, 5)
    sel, gap = centre_selection(sites, L, origin, 48)
    ids, lev, pairs = identity_and_lever(sites, L, sel)
    print(f"face area (l = 1): {S}; P_1000 centre 48: {pairs} contacts (gap to the 49th: {gap:.3g} l^2)")
    for k, name in enumerate(("11", "22", "33")):
        print(f"  satake_count_identity_{name}_center = {ids[k]} = {float(ids[k]):.17g}; "
              f"satake_count_lever_{name}_center = {lev[k]} = {float(lev[k]):.17g}")
    true_area = weighted_identity(sites, L, sel, lambda d: S)
    ho.check(true_area == ids, f"equal faces sqrt2/4 give {true_area}, the count {ids}")
    if args.self_test:
        planted = weighted_identity(sites, L, sel, lambda d: Q(3, 8) if d[2] != 0 else S)
        ho.check(planted != ids, "the planted face areas were not detected")
        print(f"self-test: planted areas 3/8 out of plane give identities {planted}, not {ids}: detected")
    if args.check:
        ho.check(ids[0] == Q(247, 244), f"identity_11 = {ids[0]}, not 247/244")
        ho.check(ids[2] == Q(184, 183), f"identity_33 = {ids[2]}, not 184/183")
        ho.check(ids[1] == Q(719, 732), f"identity_22 = {ids[1]}, not 719/732")
        ho.check(sp.simplify(ids[0] + ids[1] + ids[2] - 3) == 0, "identities do not add up to 3")
        ho.check(sp.simplify(lev[1] - 5 * SQ3 / 366) == 0, f"lever_22 = {lev[1]}, not 5 sqrt3/366")
        print("centre_selection_oracle: OK")


if __name__ == "__main__":
    main()
