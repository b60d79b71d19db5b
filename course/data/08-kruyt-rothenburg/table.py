"""Read `grainproof analyze ... --json` on stdin and print parts of it as small tables (lessons 08-14).

    python3 data/08-kruyt-rothenburg/table.py strains [NAME...]   the gradients e_ij = du_i/dx_j, n_used, area
    python3 data/08-kruyt-rothenburg/table.py box                 the box lengths and L_cur/L_ref - 1 (periodic)
    python3 data/08-kruyt-rothenburg/table.py cells NAME          how many cells of m vertices, total area
    python3 data/08-kruyt-rothenburg/table.py cellwise A B        A's and B's cells with the same vertices:
                                                                  the largest difference of their gradients
    python3 data/08-kruyt-rothenburg/table.py cell NAME ID,ID,..  the cell with these vertices (any rotation)
    python3 data/08-kruyt-rothenburg/table.py spread NAME         the smallest and largest e11 of NAME's cells
    python3 data/08-kruyt-rothenburg/table.py means NAME          NAME's cell gradients averaged: plain and area-weighted
    python3 data/08-kruyt-rothenburg/table.py compare OTHER.json  each definition in both: same or changed
    python3 data/08-kruyt-rothenburg/table.py groups              the definitions whose gradients agree (1e-12)
    python3 data/08-kruyt-rothenburg/table.py invariants          e11 + e22, (e12 + e21)/2, (e21 - e12)/2
    python3 data/08-kruyt-rothenburg/table.py exact A,B,C,D       each definition against the gradient [[A, B], [C, D]]
    python3 data/08-kruyt-rothenburg/table.py with NAME ID        the cells of NAME that have disk ID as a vertex
    python3 data/08-kruyt-rothenburg/table.py theory-kr           (on `grainproof theory --json --lattice L`) the
                                                                  exact g, h of each contact and sum l (x) h

Numbers are printed with 7 significant digits; an entry below 1e-12 of the largest entry of its table is
round-off (a sum of terms that cancel exactly in exact arithmetic) and is printed as 0. Standard library only."""
import json
import sys

ORDER = ["bestfit", "liao", "cambou", "cambou_delaunay", "bagi", "kruyt_rothenburg", "kuhn", "cambou_dedecker",
         "satake"]


def fmt(x, scale):
    return "0" if abs(x) <= 1e-12 * scale else f"{x:.6e}"


def area(v):
    return "none" if v is None else f"{v:.6e}"  # an open packing gives best-fit, Liao, Cambou no area


def flat(g):
    return [g[0][0], g[0][1], g[1][0], g[1][1]]


def strains(d, names):
    s = d["strain"]
    names = names or [n for n in ORDER if n in s]
    scale = max(abs(x) for n in names for x in flat(s[n]["gradient"])) or 1.0
    rows = [[n, str(s[n]["n_used"]), area(s[n].get("volume"))] + [fmt(x, scale) for x in flat(s[n]["gradient"])]
            for n in names]
    head = ["definition", "n_used", "area", "e11", "e12", "e21", "e22"]
    w = [max(len(r[k]) for r in rows + [head]) for k in range(len(head))]
    for r in [head] + rows:
        print("  ".join(c.rjust(w[k]) if k else c.ljust(w[k]) for k, c in enumerate(r)).rstrip())


def key(vertices):
    k = vertices.index(min(vertices))
    return tuple(vertices[k:] + vertices[:k])


def main():
    what, args = sys.argv[1], sys.argv[2:]
    d = json.load(sys.stdin)
    if what == "strains":
        strains(d, args)
    elif what == "box":
        for k, axis in enumerate("xy"):
            r, c = d["ref"]["box_length"][k], d["cur"]["box_length"][k]
            print(f"L{axis}: ref {r:.10e}  cur {c:.10e}  L_cur/L_ref - 1 = {c / r - 1:.6e}")
    elif what == "cells":
        cells = d["cells"][args[0]]
        by_m = {}
        for c in cells:
            by_m[len(c["vertices"])] = by_m.get(len(c["vertices"]), 0) + 1
        print(f"{args[0]}: {len(cells)} cells, total area {sum(c['area'] for c in cells):.6e}")
        for m in sorted(by_m):
            print(f"  {m} vertices: {by_m[m]}")
    elif what == "cellwise":
        a = {key(c["vertices"]): c for c in d["cells"][args[0]]}
        b = {key(c["vertices"]): c for c in d["cells"][args[1]]}
        common = sorted(set(a) & set(b))
        scale = max(abs(x) for c in a.values() for x in flat(c["gradient"]))
        diff = max((abs(x - y) for k in common for x, y in zip(flat(a[k]["gradient"]), flat(b[k]["gradient"]))), default=0)
        print(f"{args[0]}: {len(a)} cells, {args[1]}: {len(b)} cells, {len(common)} with the same vertices")
        if not common:
            print("no cell in common: nothing to compare cell by cell")
            return
        verdict = "below 1e-12 of the largest entry (round-off)" if diff <= 1e-12 * scale else f"{diff:.3e}"
        print(f"largest |difference| of their gradients: {verdict}")
    elif what == "cell":
        want = key([int(v) for v in args[1].split(",")])
        for c in d["cells"][args[0]]:
            if key(c["vertices"]) == want:
                g = c["gradient"]
                print(f"vertices {c['vertices']}  area {c['area']:.6e}")
                scale = max(abs(x) for x in flat(g))
                print(f"  gradient [[{fmt(g[0][0], scale)}, {fmt(g[0][1], scale)}], [{fmt(g[1][0], scale)}, {fmt(g[1][1], scale)}]]")
                return
        sys.exit(f"no cell with vertices {args[1]}")
    elif what == "spread":
        e = [c["gradient"][0][0] for c in d["cells"][args[0]]]
        print(f"{args[0]}: e11 of the cells from {min(e):.6e} to {max(e):.6e}")
    elif what == "means":
        cells = d["cells"][args[0]]
        total = sum(c["area"] for c in cells)
        plain = [sum(flat(c["gradient"])[k] for c in cells) / len(cells) for k in range(4)]
        weighted = [sum(c["area"] * flat(c["gradient"])[k] for c in cells) / total for k in range(4)]
        scale = max(abs(x) for x in plain + weighted)
        print(f"{args[0]}: the mean of the gradients of its {len(cells)} cells, e11 e12 e21 e22")
        print("  plain mean          " + "  ".join(fmt(x, scale) for x in plain))
        print("  weighted by area    " + "  ".join(fmt(x, scale) for x in weighted))
    elif what == "compare":
        other = json.load(open(args[0]))["strain"]
        for n in [n for n in ORDER if n in d["strain"] and n in other]:
            a, b = flat(d["strain"][n]["gradient"]), flat(other[n]["gradient"])
            scale = max(abs(x) for x in a + b) or 1.0
            diff = max(abs(x - y) for x, y in zip(a, b))
            va, vb = d["strain"][n].get("volume"), other[n].get("volume")
            same = va == vb or (va is not None and vb is not None and abs(va - vb) <= 1e-12 * abs(va))
            area = "same area" if same else "other area"
            verdict = "same" if diff <= 1e-12 * scale else f"changed by up to {diff:.3e}"
            print(f"{n:16s} {verdict} ({area}, n_used {d['strain'][n]['n_used']} -> {other[n]['n_used']})")
    elif what == "groups":
        s = d["strain"]
        names = [n for n in ORDER if n in s]
        scale = max(abs(x) for n in names for x in flat(s[n]["gradient"])) or 1.0
        groups = []
        for n in names:
            for g in groups:
                if max(abs(x - y) for x, y in zip(flat(s[n]["gradient"]), flat(s[g[0]]["gradient"]))) <= 1e-12 * scale:
                    g.append(n)
                    break
            else:
                groups.append([n])
        for g in groups:
            print(" = ".join(g))
    elif what == "invariants":
        s = d["strain"]
        names = [n for n in ORDER if n in s]
        print(f"{'definition':16s}  {'e11 + e22':>13s}  {'(e12 + e21)/2':>13s}  {'(e21 - e12)/2':>13s}")
        for n in names:
            g = s[n]["gradient"]
            print(f"{n:16s}  {g[0][0] + g[1][1]:13.6e}  {(g[0][1] + g[1][0]) / 2:13.6e}  {(g[1][0] - g[0][1]) / 2:13.6e}")
    elif what == "exact":
        H = [float(v) for v in args[0].split(",")]
        scale = max(abs(x) for x in H)
        for n in [n for n in ORDER if n in d["strain"]]:
            diff = max(abs(x - y) for x, y in zip(flat(d["strain"][n]["gradient"]), H))
            verdict = "= H to 1e-12 of its largest entry" if diff <= 1e-12 * scale else f"differs from H by up to {diff:.3e}"
            print(f"{n:16s} {verdict}")
    elif what == "with":
        cells = [c["vertices"] for c in d["cells"][args[0]] if int(args[1]) in c["vertices"]]
        print(f"{args[0]}: {len(cells)} cells with disk {args[1]}" + (":" if cells else ""))
        for v in cells:
            print(f"  {v}")
    elif what == "theory-kr":
        k = d["kruyt_rothenburg"]
        ex = lambda v: "(" + ", ".join(x["exact"] for x in v) + ")"
        for c in k["g"]:
            print(f"contact {c}: g = {ex(k['g'][c])}, h = {ex(k['h'][c])}")
        print("sum over the contacts of one disk, halved: l (x) h = [" + ", ".join(ex(r) for r in k["sum_l_outer_h"]) + "]")
        print(f"cell area (per disk) = {d['cell_area']['exact']}")
    else:
        sys.exit(f"unknown table {what!r}")


if __name__ == "__main__":
    main()
