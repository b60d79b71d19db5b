"""The triangles in which Bagi's Delaunay triangulation and Satake's regular triangulation differ, from
`grainproof analyze --strain satake,bagi --cells --json` on standard input."""
import json
import sys

cells = json.load(sys.stdin)["cells"]
tri = {n: {tuple(sorted(t["vertices"])) for t in cells[n]} for n in ("bagi", "satake")}
print("Delaunay only:", sorted(tri["bagi"] - tri["satake"]))
print("regular only: ", sorted(tri["satake"] - tri["bagi"]))
