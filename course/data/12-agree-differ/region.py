"""Bagi's triangles inside Kruyt & Rothenburg's polygons: python3 region.py RUN.data < cells.json, the JSON of
`grainproof analyze --strain bagi,kruyt_rothenburg --cells --json` on a bounded packing (walls or open) whose
reference snapshot is the first one of RUN.data. A Delaunay triangle belongs to the polygon that holds its
centroid. Prints, per polygon, how Kruyt & Rothenburg's gradient compares with the area-weighted mean of Bagi's
triangles inside it, and the same for the totals: Bagi over only the triangles inside the polygons against
Kruyt & Rothenburg's strain. Standard library only."""
import json
import sys

lines = open(sys.argv[1]).read().split("\n")
n = int(lines[0].split()[0])
X = [tuple(map(float, l.split()[:2])) for l in lines[1:1 + n]]
d = json.load(sys.stdin)
kr, bagi = d["cells"]["kruyt_rothenburg"], d["cells"]["bagi"]


def inside(p, poly):
    """Point p in the polygon of vertex ids poly (even-odd rule)."""
    c = False
    for k in range(len(poly)):
        (x1, y1), (x2, y2) = X[poly[k] - 1], X[poly[(k + 1) % len(poly)] - 1]
        if (y1 > p[1]) != (y2 > p[1]) and p[0] < x1 + (p[1] - y1) * (x2 - x1) / (y2 - y1):
            c = not c
    return c


flat = lambda g: [g[0][0], g[0][1], g[1][0], g[1][1]]
owner = {}
for t, tri in enumerate(bagi):
    cx = sum(X[v - 1][0] for v in tri["vertices"]) / 3
    cy = sum(X[v - 1][1] for v in tri["vertices"]) / 3
    for k, poly in enumerate(kr):
        if inside((cx, cy), poly["vertices"]):
            owner[t] = k
            break
scale = max(abs(x) for c in kr for x in flat(c["gradient"]))
worst, area_ok = 0.0, True
for k, poly in enumerate(kr):
    tris = [bagi[t] for t, o in owner.items() if o == k]
    A = sum(t["area"] for t in tris)
    mean = [sum(t["area"] * flat(t["gradient"])[i] for t in tris) / A for i in range(4)]
    worst = max(worst, max(abs(a - b) for a, b in zip(mean, flat(poly["gradient"]))))
    area_ok &= abs(A - poly["area"]) <= 1e-12 * poly["area"]
outside = [t for t in range(len(bagi)) if t not in owner]
print(f"{len(kr)} polygons hold {len(owner)} of Bagi's {len(bagi)} triangles; {len(outside)} triangles lie outside "
      f"them, area {sum(bagi[t]['area'] for t in outside):.6e}")
print("each polygon's area is that of its triangles:", "yes" if area_ok else "no")
print("each polygon's gradient = the area-weighted mean of its triangles':",
      "yes, to round-off (below 1e-12 of the largest entry)" if worst <= 1e-12 * scale else f"no, up to {worst:.3e}")
A = sum(bagi[t]["area"] for t in owner)
inner = [sum(bagi[t]["area"] * flat(bagi[t]["gradient"])[i] for t in owner) / A for i in range(4)]
print("Bagi over the triangles inside the polygons: " + "  ".join(f"{v:.6e}" for v in inner))
print("Kruyt & Rothenburg:                          " + "  ".join(f"{v:.6e}" for v in flat(d["strain"]["kruyt_rothenburg"]["gradient"])))
print("Bagi over all its triangles:                 " + "  ".join(f"{v:.6e}" for v in flat(d["strain"]["bagi"]["gradient"])))
