#!/usr/bin/python3
"""Independent SymPy oracle for the exact 2D lattices of grainproof: hex2d (triangular) and square2d.

Re-derived from the lattice alone (two primitive vectors), with SymPy's exact arithmetic; nothing is read from
the C++ side.  Units: lengths l (the branch length 2a - delta), areas l^2, elastic constants and stresses k (2D:
per unit area), energy density k delta^2 / l^2.  2D Voigt order 11, 22, 12 (tensor components, engineering shear
in the strain).  Disk 1 at the origin, its neighbours 2, 3, ... counter-clockwise from +x.

    /usr/bin/python3 tests/oracle/lattice2d_oracle.py --json hex2d      # the oracle's keys as JSON
    /usr/bin/python3 tests/oracle/lattice2d_oracle.py                   # a short summary of both lattices

How each key is derived (a different route from theory/lattice2d wherever one exists):
  normals             sites of a patch at the exact distance 1 (the minimum, checked), ordered by angle;
  fabric_*            sums of n n and n n n n over them;
  emt_affine_voigt    the Hessian in the Voigt strain of the exact spring energy (1/2)(1 - |(I + eps) n|)^2
                      of the cell's contacts, over the cell area |det(a1, a2)| (not the nnnn formula);
  emt_prestressed     the same energy with rest length 1 + x, x = delta/l; the Cauchy tangent by differentiating
                      the 2D stress (1/A(eps)) sum f(|b|) b (x) b / |b| of the strained cell, A(eps) = A det(I + eps);
  energy              contacts counted by minimum image in a periodic box of 4 x 4 cells, (1/2) k delta^2 each;
  area fraction       pi a^2 per cell;
  delaunay            triangles of a patch whose circumcircle holds no site (square: the cocircular squares split
                      by the chosen diagonal); b^k from the edge's outward normal, a^k = -b^k/2, d = sum(a^1 - a^j)/3;
  dual_branch         the Voronoi cell of disk 1 as the intersection of half-planes (not the circumcentres);
  kruyt_rothenburg    the smallest cycles of contacts beside each contact, searched among the sites (not walked);
  packings            the disk centres of the scene keys generated and their contacts counted pair by pair.
Every derivation ends in exact self-checks; a failed one raises OracleError.
"""
from __future__ import annotations

import argparse
import itertools
import json
import math
import sys

import sympy as sp
from sympy import Rational as Q
from sympy import pi, sqrt


class OracleError(AssertionError):
    """An exact self-check of the oracle failed: the oracle's derivation (not the C++ code) is wrong."""


def check(condition, what):
    if not condition:
        raise OracleError(what)


def canon(e):
    e = sp.expand(sp.sympify(e))
    if sp.fraction(sp.together(e))[1].has(sp.Pow):
        e = sp.expand(sp.radsimp(e))
    return e


def is_zero(e):
    return canon(e) == 0


A_RADIUS = Q(107, 100000)  # m, Table 15
DELTA = Q(1, 1000000)  # m, Table 15
L_BRANCH = 2 * A_RADIUS - DELTA
PACKING_SIZES = [(1, 1), (1, 3), (2, 1), (3, 4), (5, 4), (4, 5), (6, 6), (7, 3), (10, 8)]

LATTICES = {
    "hex2d": (sp.Matrix([1, 0]), sp.Matrix([Q(1, 2), sqrt(3) / 2])),
    "square2d": (sp.Matrix([1, 0]), sp.Matrix([0, 1])),
}


def angle(v):
    a = math.atan2(float(v[1]), float(v[0]))
    return a + 2 * math.pi if a < -1e-12 else a


def patch(lattice, extent):
    a1, a2 = LATTICES[lattice]
    return [i * a1 + j * a2 for i in range(-extent, extent + 1) for j in range(-extent, extent + 1)]


def neighbours(lattice):
    sites = [s for s in patch(lattice, 3) if not (s[0] == 0 and s[1] == 0)]
    d2 = [canon(s.dot(s)) for s in sites]
    dmin = min(d2, key=lambda e: float(e))
    check(dmin == 1, f"{lattice}: nearest distance^2 {dmin} is not 1")
    near = [s for s, d in zip(sites, d2) if d == 1]
    check(all(float(d) > 1 + 1e-9 for d in d2 if d != 1), "a site closer than a contact")
    return sorted(near, key=angle)


def voigt_strain(e):
    """Symmetric strain tensor of the Voigt vector (e11, e22, gamma12)."""
    return sp.Matrix([[e[0], e[2] / 2], [e[2] / 2, e[1]]])


def own(n):
    return n[1] > 0 or (n[1] == 0 and n[0] > 0)


def elasticity(lattice, x):
    """Affine C (Hessian of the energy per area) and the Cauchy tangent, rest length 1 + x."""
    a1, a2 = LATTICES[lattice]
    area = abs(canon(a1[0] * a2[1] - a1[1] * a2[0]))
    e = sp.symbols("e0:3")
    F = sp.eye(2) + voigt_strain(e)
    cell = [n for n in neighbours(lattice) if own(n)]
    check(2 * len(cell) == len(neighbours(lattice)), "own contacts are not half of the contacts")
    energy = 0
    stress = sp.zeros(2, 2)
    for n in cell:
        b = F * n
        length = sp.sqrt(b.dot(b))
        energy += Q(1, 2) * (1 + x - length) ** 2
        force = -(1 + x - length)  # U'(|b|), tension positive
        stress += force * (b * b.T) / length
    at0 = {s: 0 for s in e}
    C = sp.Matrix(3, 3, lambda I, J: canon(sp.diff(energy, e[I], e[J]).subs(at0) / area))
    stress = stress / (area * F.det())
    sigma0 = stress.subs(at0).applyfunc(canon)
    pairs = [(0, 0), (1, 1), (0, 1)]
    T = sp.Matrix(3, 3, lambda I, J: canon(sp.diff(stress[pairs[I]], e[J]).subs(at0)))
    return C, sigma0, T, area


def fabric(lattice):
    ns = neighbours(lattice)
    pairs = [(0, 0), (1, 1), (0, 1)]
    F2 = sp.zeros(2, 2)
    F4 = sp.zeros(3, 3)
    per = []
    for n in ns:
        F2 += n * n.T
        f = sp.Matrix(3, 3, lambda I, J: n[pairs[I][0]] * n[pairs[I][1]] * n[pairs[J][0]] * n[pairs[J][1]])
        per.append(f.applyfunc(canon))
        F4 += f
    return F2.applyfunc(canon), (F2 / len(ns)).applyfunc(canon), F4.applyfunc(canon), per


def energy_by_counting(lattice, cells=4):
    """Contacts of a periodic box of cells x cells primitive cells by minimum image, (1/2) each, per area."""
    a1, a2 = LATTICES[lattice]
    sites = [i * a1 + j * a2 for i in range(cells) for j in range(cells)]
    L1, L2 = cells * a1, cells * a2
    count = 0
    for p, q in itertools.combinations(range(len(sites)), 2):
        d = sites[q] - sites[p]
        for u, v in itertools.product((-1, 0, 1), repeat=2):
            dd = d + u * L1 + v * L2
            if canon(dd.dot(dd)) == 1:
                count += 1
    area = abs(canon(L1[0] * L2[1] - L1[1] * L2[0]))
    per_disk = Q(count, len(sites))
    check(per_disk == Q(len(neighbours(lattice)), 2), "contacts per disk is not Z/2")
    return canon(Q(count, 2) / area), per_disk


def circumcentre(p):
    x = sp.symbols("cx cy")
    c = sp.Matrix(x)
    sol = sp.solve([(c - p[0]).dot(c - p[0]) - (c - p[1]).dot(c - p[1]),
                    (c - p[0]).dot(c - p[0]) - (c - p[2]).dot(c - p[2])], x, dict=True)[0]
    return sp.Matrix([canon(sol[x[0]]), canon(sol[x[1]])])


def delaunay_at_origin(lattice, diagonal):
    """The Delaunay triangles with the origin as a node: empty circumcircles among a patch; for square2d the
    cocircular squares give all four triangles, and the diagonal rule keeps two of each square."""
    sites = patch(lattice, 3)
    near = [s for s in sites if float(s.dot(s)) < 2.5 and not (s[0] == 0 and s[1] == 0)]
    o = sp.Matrix([0, 0])
    tris = []
    for p, q in itertools.combinations(near, 2):
        twice = canon(p[0] * q[1] - p[1] * q[0])
        if twice == 0:
            continue
        c = circumcentre([o, p, q])
        r2 = canon(c.dot(c))
        inside = [s for s in sites if float((s - c).dot(s - c)) < float(r2) - 1e-9]
        if inside:
            continue
        edges = [p, q, q - p]
        if lattice == "square2d":
            bad = sp.Matrix([-1, 1]) if diagonal == "ne" else sp.Matrix([1, 1])
            if any(canon(e[0] * bad[1] - e[1] * bad[0]) == 0 for e in edges):
                continue
        tris.append((o, p, q))
    return tris


def triangle_vectors(tri):
    """b^k (outward normal of the edge opposite node k, times its length) and a^k = -b^k / 2 (eqs. 15-16)."""
    b = []
    for k in range(3):
        p, q = tri[(k + 1) % 3], tri[(k + 2) % 3]
        e = q - p
        nrm = sp.Matrix([e[1], -e[0]])
        if canon(nrm.dot(p - tri[k])) < 0:
            nrm = -nrm
        b.append(nrm)
    check(all(is_zero(x) for x in (b[0] + b[1] + b[2])), "b vectors do not close")
    return b, [-v / 2 for v in b]


def voronoi_cell(lattice):
    """Vertices of the Voronoi cell of the origin: intersections of the bisector lines x . s = |s|^2 / 2 that
    satisfy every half-plane."""
    sites = [s for s in patch(lattice, 2) if not (s[0] == 0 and s[1] == 0)]
    verts = []
    for s, t in itertools.combinations(sites, 2):
        M = sp.Matrix([[s[0], s[1]], [t[0], t[1]]])
        if canon(M.det()) == 0:
            continue
        v = (M.inv() * sp.Matrix([s.dot(s) / 2, t.dot(t) / 2])).applyfunc(canon)
        if all(canon(v.dot(u) - u.dot(u) / 2) <= 0 for u in sites):
            if not any(is_zero((v - w).dot(v - w)) for w in verts):
                verts.append(v)
    return verts, sites


def cells(lattice, diagonal):
    tris = delaunay_at_origin(lattice, diagonal)
    a1, a2 = LATTICES[lattice]
    area = abs(canon(a1[0] * a2[1] - a1[1] * a2[0]))
    contacts = neighbours(lattice)
    others = []
    for t in tris:
        for p in t[1:]:
            if canon(p.dot(p)) != 1 and not any(p == w for w in others):
                others.append(p)
    others.sort(key=angle)
    nb = contacts + others
    verts, _ = voronoi_cell(lattice)
    # the Voronoi cell: its area by the shoelace formula must be the cell area
    vs = sorted(verts, key=angle)
    shoelace = canon(sum(vs[i][0] * vs[(i + 1) % len(vs)][1] - vs[(i + 1) % len(vs)][0] * vs[i][1]
                         for i in range(len(vs))) / 2)
    check(shoelace == area, f"{lattice}: Voronoi cell area {shoelace} != {area}")
    comp, dual, dual_len, carea = {}, {}, {}, {}
    bagi = sp.zeros(2, 2)
    satake = sp.zeros(2, 2)
    vsum = 0
    for j, x in enumerate(nb):
        label = f"1-{j + 2}"
        d = sp.zeros(2, 1)
        hits = 0
        for t in tris:
            idx = [k for k in range(3) if t[k] == x]
            if not idx:
                continue
            hits += 1
            _, a = triangle_vectors(t)
            d += a[0] - a[idx[0]]
        check(hits == 2, f"{lattice} {diagonal}: edge {label} in {hits} triangles")
        comp[label] = (d / 3).applyfunc(canon)
        on = [v for v in verts if canon(v.dot(x) - x.dot(x) / 2) == 0]
        S = 0
        for v, w in itertools.combinations(on, 2):
            S = max(S, canon(sp.sqrt(canon((v - w).dot(v - w)))), key=lambda e: float(e))
        S = canon(sp.sqrt(canon(S ** 2))) if S != 0 else sp.Integer(0)
        n = x / sp.sqrt(x.dot(x))
        h = (S * n).applyfunc(canon)
        dual[label] = h
        dual_len[label] = S
        carea[label] = canon(x.dot(h) / 2)
        if own(x):
            bagi += (-x) * comp[label].T
            satake += x * h.T
            vsum += carea[label]
    bagi = bagi.applyfunc(canon)
    satake = satake.applyfunc(canon)
    check(bagi == area * sp.eye(2), f"{lattice} {diagonal}: Bagi sum {bagi} != A I")
    check(satake == area * sp.eye(2), f"{lattice} {diagonal}: Satake sum {satake} != A I")
    # the two triangles of one primitive cell: those of the origin's triangles whose centroid lies in the cell
    cell_tris = []
    inv = sp.Matrix.hstack(a1, a2).inv()
    for t in tris:
        for shift in patch(lattice, 2):
            tt = tuple(p + shift for p in t)
            g = inv * ((tt[0] + tt[1] + tt[2]) / 3)
            g = g.applyfunc(canon)
            if all(0 < float(c) < 1 for c in g) and not any(all(any(p == q for q in u) for p in tt) for u in cell_tris):
                cell_tris.append(tt)
    check(len(cell_tris) == 2, f"{lattice}: {len(cell_tris)} triangles per cell")
    tri_area = canon(sum(abs(canon((t[1] - t[0])[0] * (t[2] - t[0])[1] - (t[1] - t[0])[1] * (t[2] - t[0])[0])) / 2
                         for t in cell_tris))
    check(tri_area == area, "the triangles do not tile the cell")
    return {
        "neighbours": {f"1-{j + 2}": x for j, x in enumerate(nb)},
        "complementary_area": comp,
        "dual_branch": dual,
        "dual_length": dual_len,
        "contact_areas": carea,
        "identities": {"bagi_sum_l_outer_d": bagi, "satake_sum_l_outer_h": satake,
                       "satake_sum_contact_areas": canon(vsum), "triangle_area_sum": tri_area},
    }


def kruyt_rothenburg(lattice):
    """Eqs. 22-23: for each contact 0 -> x the smallest cycle of contacts through it on its left and on its right
    (searched among the sites, not walked), their vertex means, g = c_right - c_left, h = -e g = (-g2, g1)."""
    ns = neighbours(lattice)
    sites = [s for s in patch(lattice, 2) if float(s.dot(s)) < 4.5]
    o = sp.Matrix([0, 0])

    def touch(a, b):
        return canon((a - b).dot(a - b)) == 1

    def side(x, y):
        return canon(x[0] * y[1] - x[1] * y[0])

    def cycle(x, sign):
        for k in (3, 4, 5, 6):
            found = []
            for rest in itertools.permutations([s for s in sites if sign * side(x, s) > 0], k - 2):
                path = [o, x, *rest]
                if all(touch(path[i], path[i + 1]) for i in range(k - 1)) and touch(path[-1], o):
                    found.append(path)
            if found:
                check(len(found) == 1, f"{lattice}: {len(found)} smallest polygons beside {list(x)}")
                return found[0]
        raise OracleError(f"{lattice}: no contact polygon beside {list(x)}")

    g, h, left, right = {}, {}, {}, {}
    total = sp.zeros(2, 2)
    a1, a2 = LATTICES[lattice]
    area = abs(canon(a1[0] * a2[1] - a1[1] * a2[0]))
    for j, x in enumerate(ns):
        label = f"1-{j + 2}"
        L = cycle(x, +1)  # counter-clockwise from disk 1
        R = cycle(x, -1)
        R = [R[0]] + R[1:][::-1]  # clockwise found, listed counter-clockwise from disk 1
        cl = sum(L, sp.zeros(2, 1)) / len(L)
        cr = sum(R, sp.zeros(2, 1)) / len(R)
        gv = (cr - cl).applyfunc(canon)
        hv = sp.Matrix([-gv[1], gv[0]])
        g[label], h[label], left[label], right[label] = gv, hv, L, R
        if own(x):
            total += x * hv.T
    total = total.applyfunc(canon)
    check(total == area * sp.eye(2), f"{lattice}: Kruyt-Rothenburg sum l h = {total} != A I")
    return {"g": g, "h": h, "polygon_left": left, "polygon_right": right, "sum_l_outer_h": total}


def packing(lattice, n, p, periodic, a=A_RADIUS, delta=DELTA):
    """Centres of the scene keys in metres: n a row at spacing l, p rows h l apart, hex2d odd rows + l/2."""
    l = 2 * a - delta
    h = sqrt(3) / 2 if lattice == "hex2d" else sp.Integer(1)
    pts = [sp.Matrix([l * (i + (Q(1, 2) if lattice == "hex2d" and j % 2 else 0)), l * h * j])
           for j in range(p) for i in range(n)]
    out = {"N": n * p}
    if periodic:
        Lx, Ly = l * n, l * h * p
    else:
        g = a - delta
        xs = [float(q[0]) for q in pts]
        xmax = max(pts, key=lambda q: float(q[0]))[0]
        ymax = max(pts, key=lambda q: float(q[1]))[1]
        lo = (-g, -g)
        hi = (canon(xmax + g), canon(ymax + g))
        Lx, Ly = canon(hi[0] - lo[0]), canon(hi[1] - lo[1])
        del xs
    pairs = 0
    for i, j in itertools.combinations(range(len(pts)), 2):
        d = pts[j] - pts[i]
        cands = [d] if not periodic else [d + sp.Matrix([u * Lx, v * Ly]) for u in (-1, 0, 1) for v in (-1, 0, 1)]
        hits = sum(1 for c in cands if canon(c.dot(c) - l * l) == 0)
        check(hits <= 1, "a disk touches another twice through the boundary")
        pairs += hits
    out["pair_contacts"] = pairs
    total = pairs
    if not periodic:
        g = a - delta
        walls = {"x-": sum(1 for q in pts if canon(q[0] - (-g) - g) == 0),
                 "x+": sum(1 for q in pts if canon(hi[0] - q[0] - g) == 0),
                 "y-": sum(1 for q in pts if canon(q[1] - (-g) - g) == 0),
                 "y+": sum(1 for q in pts if canon(hi[1] - q[1] - g) == 0)}
        out["wall_contacts"] = walls
        total += sum(walls.values())
    area = canon(Lx * Ly)
    out["box"] = [canon(Lx), canon(Ly)]
    out["area"] = area
    out["area_fraction"] = canon(n * p * pi * a ** 2 / area)
    out["energy_density_coefficient"] = canon(Q(total, 2) / area)
    return out


def periodic_sizes_ok(lattice, n, p):
    return n >= 3 and (p >= 4 and p % 2 == 0 if lattice == "hex2d" else p >= 3)


def derive(lattice):
    ns = neighbours(lattice)
    F2, Fmean, F4, per = fabric(lattice)
    C, sigma0, T0, area = elasticity(lattice, 0)
    check(T0 == C, "without pre-stress the Cauchy tangent must be C")
    check(all(is_zero(s) for s in sigma0), "stress at rest without pre-stress")
    x = DELTA / L_BRANCH
    Cx, sx, Tx, _ = elasticity(lattice, x)
    C1, _, _, _ = elasticity(lattice, 1)
    coefficient, per_disk = energy_by_counting(lattice)
    keys = {
        "primitive_vectors": list(LATTICES[lattice]),
        "cell_area": area,
        "coordination_number": len(ns),
        "normals": ns,
        "fabric_sum": F2,
        "fabric_tensor": Fmean,
        "fabric_voigt": F4,
        "fabric_voigt_per_contact": per,
        "emt_affine_voigt": C,
        "emt_prestressed": {"delta_over_l": x, "affine_voigt": Cx, "affine_voigt_d_dx": (C1 - C).applyfunc(canon),
                            "prestress": sx, "stress_strain_affine_voigt": Tx},
        "energy": {"contacts_per_cell": per_disk, "cell_total": per_disk / 2, "from_contact_count": per_disk / 2,
                   "per_contact": Q(1, 2)},
        "energy_density_coefficient": coefficient,
        "area_fraction": canon(pi * Q(1, 4) / area),
        "periodic_area_fraction": canon(pi * A_RADIUS ** 2 / (area * L_BRANCH ** 2)),
        "parameters": {"radius": A_RADIUS, "overlap": DELTA, "branch_length": L_BRANCH,
                       "energy_density_per_k": canon(coefficient * DELTA ** 2 / L_BRANCH ** 2)},
        "emt_isotropy": {"c11_minus_c22": canon(C[0, 0] - C[1, 1]),
                         "c66_minus_half_c11_minus_c12": canon(C[2, 2] - (C[0, 0] - C[0, 1]) / 2),
                         "c16": C[0, 2], "c26": C[1, 2]},
        "delaunay": cells(lattice, "ne"),
        "kruyt_rothenburg": kruyt_rothenburg(lattice),
    }
    if C[0, 1] != 0:
        keys["emt_isotropy"]["c11_over_c12"] = canon(C[0, 0] / C[0, 1])
        keys["emt_isotropy"]["c66_over_c12"] = canon(C[2, 2] / C[0, 1])
    if lattice == "square2d":
        keys["delaunay_nw"] = cells(lattice, "nw")
    else:  # all polygons triangles: Kruyt-Rothenburg equals Bagi (sec. 2.2.2), h^{1j} = -d^{1j}
        for label, hv in keys["kruyt_rothenburg"]["h"].items():
            check(hv == -keys["delaunay"]["complementary_area"][label], f"hex2d {label}: Kruyt-Rothenburg h != -Bagi d")
    # cross-checks of the energy route against the nnnn formula of eq. 74 (each contact once = half the sum)
    check(C == (F4 / (2 * area)).applyfunc(canon), f"{lattice}: energy Hessian != fabric / 2A")
    return keys


def derive_packings(lattice):
    out = []
    for n, p in PACKING_SIZES:
        out.append(("walls", n, p, packing(lattice, n, p, False)))
        if periodic_sizes_ok(lattice, n, p):
            out.append(("periodic", n, p, packing(lattice, n, p, True)))
    return out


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


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", metavar="LATTICE", choices=sorted(LATTICES), help="print the keys of one lattice as JSON")
    args = ap.parse_args(argv)
    if args.json:
        json.dump(to_json(derive(args.json)), sys.stdout, indent=1)
        print()
        return 0
    for lattice in LATTICES:
        k = derive(lattice)
        print(lattice, "Z", k["coordination_number"], "A", k["cell_area"], "C", k["emt_affine_voigt"].tolist(),
              "u", k["energy_density_coefficient"], "eta", k["area_fraction"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
