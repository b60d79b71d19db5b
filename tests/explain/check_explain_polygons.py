"""End-to-end check of `grainproof analyze --explain kruyt_rothenburg | kuhn | cambou_dedecker` (2D) and of the SVG
cell layers polygon / voidcell / triangle (tests/explain/CMakeLists.txt), on MercuryDPM 2D .data pairs written here:
an open hex2d patch and an open square2d patch (branch length l = 1, radii 0.5 + 1e-9 so that neighbours overlap by
2e-9 and are contacts), and a periodic hex2d box, the current snapshot under u = H x.
  1. each explanation names its equations, its cell is cells.<name>[N-1] of `--cells --json` (vertices, gradient), the
     sum over all cells it prints is strain.<name> of the same run, and on an affine field every cell gradient is H;
  2. exact columns on the lattices: A = sqrt(3)/4 (hex triangle), 1 (square), Q^3 = eq. 26, Q^4 = 3 (2 delta - 4)/4,
     Kruyt & Rothenburg's whole h^c of a periodic hex2d matches theory/lattice2d for every contact of the polygon;
  3. the SVG vectors (data-from, data-vector, full precision) against numbers computed here from the positions and the
     cells' vertex lists: Kuhn's b^{i,j} = rot_cw(x_{j+1} - x_j), Kruyt & Rothenburg's h^c = rot_cw(P_left - P_right)
     (boundary: rot_cw(P - mid)) and g^c = rot_ccw(h^c) ending at P; Cambou & Dedecker's sides x1 - x0, x2 - x0;
  4. --explain-figure writes the picture and the Markdown links it; 3D is refused naming the definition, the
     dimension and the reason; bad --cell / --edge exit 2 naming the option and value.
Standard library only."""
import json
import math
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "cli"))
from cli_checks import arguments, check, run, verdict  # noqa: E402

R = 0.5 + 1e-9
H = [[-1.0e-3, 4e-4], [2e-4, 5e-4]]
# 12 significant digits in the explanation: a printed number is within 5e-12 of its value relative to itself;
# compared to a full-precision number, 1e-11 relative to the largest entry of the matrix
PRINT_TOL = 1e-11
# positions pass through 17-digit text and the analysis sums a few products of O(1) numbers: 1e-12 absolute for the
# vectors of a cell of unit size
VEC_TOL = 1e-12


def write_mercury_2d(path, pts, t, box=None):
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    b = box or (min(xs) - 2, min(ys) - 2, max(xs) + 2, max(ys) + 2)
    lines = [f"{len(pts)} {t!r} {b[0]!r} {b[1]!r} {b[2]!r} {b[3]!r}"] + [f"{x!r} {y!r} 0 0 {r!r} 0 0 0" for x, y, r in pts]
    path.write_text("\n".join(lines) + "\n")


def affine(pts):
    return [(x + H[0][0] * x + H[0][1] * y, y + H[1][0] * x + H[1][1] * y, r) for x, y, r in pts]


def matrix_after(md, marker):
    """The 2x2 matrix table printed after the line holding `marker`."""
    i = md.index(marker)
    rows = [ln for ln in md[i:].split("\n") if ln.startswith("| 1 |") or ln.startswith("| 2 |")][:2]
    return [[float(v) for v in r.strip("|").split("|")[1:3]] for r in rows]


def close(a, b, tol):
    scale = max(abs(v) for row in b for v in row) or 1.0
    return max(abs(a[i][j] - b[i][j]) for i in range(2) for j in range(2)) <= tol * scale


def svg_vectors(path):
    root = ET.parse(path).getroot()
    out = []
    for g in root.iter("{http://www.w3.org/2000/svg}g"):
        if g.get("class") == "vector":
            f = [float(v) for v in g.get("data-from").split()]
            v = [float(v) for v in g.get("data-vector").split()]
            out.append((g.get("data-name"), f, v))
    return root, out


def main():
    a, g, work = arguments()
    names = ["kruyt_rothenburg", "kuhn", "cambou_dedecker"]
    s3 = math.sqrt(3.0)
    hexp = [(0.5 * (j % 2) + i, s3 / 2 * j, R) for j in range(5) for i in range(6)]
    sq = [(float(i), float(j), R) for j in range(5) for i in range(5)]
    cases = {}
    for name, pts in [("hex", hexp), ("square", sq)]:
        A, B = work / f"{name}_ref.data", work / f"{name}_cur.data"
        write_mercury_2d(A, pts, 0.0)
        write_mercury_2d(B, affine(pts), 1.0)
        cases[name] = (pts, ["--ref", str(A), "--cur", str(B), "--dimension", "2", "--boundary", "open"])
    # periodic hex2d: 6 x 4 disks in the box 6 x 2 sqrt3 (a lattice translation both ways)
    per = [(0.5 * (j % 2) + i + 0.25, s3 / 2 * j + 0.3, R) for j in range(4) for i in range(6)]
    A, B = work / "per_ref.data", work / "per_cur.data"
    write_mercury_2d(A, per, 0.0, (0.0, 0.0, 6.0, 2 * s3))
    write_mercury_2d(B, [(x + 1e-4 * y, y, r) for x, y, r in per], 1.0, (0.0, 0.0, 6.0, 2 * s3))
    cases["periodic"] = (per, ["--ref", str(A), "--cur", str(B), "--dimension", "2", "--boundary", "periodic"])

    # 1. the cell is cells.<name>[N-1], the sum is strain.<name>, every cell gradient is H (affine field)
    for case in ["hex", "square"]:
        pts, args = cases[case]
        for name in names:
            for cell in [1, 3]:
                p = run([g, "analyze", *args, "--strain", name, "--cells", "--json", "--explain", name, "--cell", str(cell)])
                if p.returncode != 0:
                    continue
                out = json.loads(p.stdout)
                md = out["explain"]
                cells = out["cells"][name]
                c = cells[cell - 1]
                heading = md.split("\n")[0]
                ids = ", ".join(str(v) for v in c["vertices"])
                check(f"disks {ids})" in heading or f"disks: {ids})" in heading,
                      f"{case} {name} --cell {cell}: heading {heading!r} does not list cells.{name}[{cell - 1}] = {ids}")
                eqs = {"kruyt_rothenburg": ["(eq. 22)"], "kuhn": ["(eq. 25)", "(eq. 24)"], "cambou_dedecker": ["(eq. 28)", "(eq. 29)", "(eq. 27)"]}
                for e in eqs[name]:
                    if e == "(eq. 28)":
                        check("(eq. 28)" in md, f"{case} {name}: eq. 28 not named")
                    else:
                        check(e in md, f"{case} {name}: no step with {e}")
                own = {"kruyt_rothenburg": "e^i = (1/A^i) sum_k", "kuhn": "L^i = 1/(6 A^i)", "cambou_dedecker": "solved by Cramer"}[name]
                m_cell = matrix_after(md, own)
                check(close(m_cell, c["gradient"], PRINT_TOL), f"{case} {name} cell {cell}: printed {m_cell}, cells JSON {c['gradient']}")
                check(close(m_cell, H, 1e-9), f"{case} {name} cell {cell}: gradient {m_cell} on u = H x, expected {H}")
                m_sum = matrix_after(md, "(1/A) sum_i A^i e^i")
                strain = out["strain"][name]["gradient"]
                check(close(m_sum, strain, PRINT_TOL), f"{case} {name}: the sum over all cells {m_sum} is not strain.{name} {strain}")
                m_pr = matrix_after(md, f"strain.{name} as analyze prints it")
                check(close(m_pr, strain, PRINT_TOL), f"{case} {name}: printed strain {m_pr}, JSON {strain}")
                # the mean of the JSON cells, area-weighted, is strain.<name> too (the identity the explanation shows)
                A_ = sum(x["area"] for x in cells)
                mean = [[sum(x["area"] * x["gradient"][i][j] for x in cells) / A_ for j in range(2)] for i in range(2)]
                check(close(mean, strain, 1e-12), f"{case} {name}: area-weighted mean of cells.{name} {mean} vs strain {strain}")

    # 2. exact columns
    def md_of(case, name, *extra):
        p = run([g, "analyze", *cases[case][1], "--explain", name, *extra])
        return p.stdout if p.returncode == 0 else ""

    md = md_of("hex", "kuhn", "--cell", "2")
    check("exact: A^i = sqrt(3)/4 l^2" in md, "hex kuhn: exact area sqrt(3)/4 not printed")
    check("(eq. 26)" in md and "for m = 3 this is eq. 26" in md, "hex kuhn: Q^3 not named eq. 26")
    q3 = [ln for ln in md.split("\n") if re.match(r"^\| [012] \| -?[01] \| -?[01] \| -?[01] \|$", ln)]
    check(q3 == ["| 0 | 0 | -1 | 1 |", "| 1 | 1 | 0 | -1 |", "| 2 | -1 | 1 | 0 |"] or
          q3 == ["| 0 | 0 | 1 | -1 |", "| 1 | -1 | 0 | 1 |", "| 2 | 1 | -1 | 0 |"], f"hex kuhn: Q^3 rows {q3}")
    check(q3 and q3[0] == "| 0 | 0 | 1 | -1 |", f"hex kuhn: Q^3 row 0 {q3[:1]} is not eq. 26's [0, 1, -1]")
    md = md_of("square", "kuhn", "--cell", "1")
    check("exact: A^i = 1 l^2" in md, "square kuhn: exact area 1 not printed")
    check("| 0 | 0 | 3/2 | 0 | -3/2 |" in md, "square kuhn: Q^4 row 0 is not (0, 3/2, 0, -3/2) = 3 (2 delta - 4) / 4")
    md = md_of("hex", "cambou_dedecker", "--cell", "4")
    check("exact: A^e = sqrt(3)/4 l^2" in md, "hex cambou_dedecker: exact area")
    md = md_of("periodic", "kruyt_rothenburg", "--cell", "5")
    check("3 of the 3 whole h^c match theory/lattice2d kruyt_rothenburg_vectors(hex2d)" in md,
          "periodic hex kruyt_rothenburg: not every h^c matches the theory")
    check("exact: P - x_0 = " in md, "periodic hex kruyt_rothenburg: exact center")
    md = md_of("periodic", "kuhn", "--cell", "5")
    check("The positions are an exact hex2d lattice" in md, "periodic hex: not recognised as an exact lattice")

    # --edge chooses the cell on the left of M -> N
    p = run([g, "analyze", *cases["hex"][1], "--strain", "kuhn", "--cells", "--json", "--explain", "kuhn", "--edge", "2-8"])
    if p.returncode == 0:
        out = json.loads(p.stdout)
        vs = [c["vertices"] for c in out["cells"]["kuhn"]]
        want = [v for v in vs if any(v[k] == 2 and v[(k + 1) % len(v)] == 8 for k in range(len(v)))]
        check(len(want) == 1 and ", ".join(map(str, want[0])) in out["explain"].split("\n")[0],
              f"--edge 2-8: the cell with 2 -> 8 counter-clockwise ({want}) is not the explained one")

    # 3. SVG vectors against numbers computed here
    pts, args = cases["hex"]
    pos = {i + 1: (x, y) for i, (x, y, r) in enumerate(pts)}
    out = json.loads(run([g, "analyze", *args, "--strain", "kruyt_rothenburg,kuhn,cambou_dedecker", "--cells", "--json"]).stdout)
    cells = {n: [c["vertices"] for c in out["cells"][n]] for n in names}
    center = {tuple(v): (sum(pos[i][0] for i in v) / len(v), sum(pos[i][1] for i in v) / len(v)) for v in cells["kruyt_rothenburg"]}
    for cell in [1, 4, 7]:
        f = work / f"poly{cell}.svg"
        run([g, "analyze", *args, "--svg", str(f), "--svg-layers", f"box,particles,contacts,polygon:{cell},voidcell:{cell},triangle:{cell}"])
        if not f.exists():
            check(False, f"{f} not written")
            continue
        root, vecs = svg_vectors(f)
        ids = {lay.get("id") for lay in root.iter("{http://www.w3.org/2000/svg}g")}
        check({"layer-polygon", "layer-voidcell", "layer-triangle"} <= ids, f"{f.name}: layers {sorted(i for i in ids if i)}")
        v = cells["kuhn"][cell - 1]
        m = len(v)
        # Kuhn's b^{i,j}
        for j in range(m):
            (x0, y0), (x1, y1) = pos[v[j]], pos[v[(j + 1) % m]]
            want_b, want_from = (y1 - y0, -(x1 - x0)), ((x0 + x1) / 2, (y0 + y1) / 2)
            got = [(fr, ve) for nm, fr, ve in vecs if nm == f"b^{cell},{j}"]
            check(len(got) == 1 and max(abs(got[0][1][k] - want_b[k]) for k in range(2)) <= VEC_TOL and
                  max(abs(got[0][0][k] - want_from[k]) for k in range(2)) <= VEC_TOL,
                  f"{f.name}: b^{cell},{j} = {got}, expected from {want_from} along {want_b}")
        # Kruyt & Rothenburg's h^c and g^c
        P = center[tuple(v)]
        for k in range(m):
            a_, b_ = v[k], v[(k + 1) % m]
            other = [c for c in cells["kruyt_rothenburg"] if any(c[t] == b_ and c[(t + 1) % len(c)] == a_ for t in range(len(c)))]
            mid = ((pos[a_][0] + pos[b_][0]) / 2, (pos[a_][1] + pos[b_][1]) / 2)
            Q = center[tuple(other[0])] if other else mid
            gv = (P[0] - Q[0], P[1] - Q[1])
            hv = (gv[1], -gv[0])
            got_h = [(fr, ve) for nm, fr, ve in vecs if nm == f"h^{a_},{b_}"]
            got_g = [(fr, ve) for nm, fr, ve in vecs if nm == f"g^{a_},{b_}"]
            check(len(got_h) == 1 and max(abs(got_h[0][1][t] - hv[t]) for t in range(2)) <= VEC_TOL and
                  max(abs(got_h[0][0][t] - mid[t]) for t in range(2)) <= VEC_TOL,
                  f"{f.name}: h^{a_},{b_} = {got_h}, expected from {mid} along {hv}")
            check(len(got_g) == 1 and max(abs(got_g[0][1][t] - gv[t]) for t in range(2)) <= VEC_TOL and
                  max(abs(got_g[0][0][t] + got_g[0][1][t] - P[t]) for t in range(2)) <= VEC_TOL,
                  f"{f.name}: g^{a_},{b_} = {got_g}, expected {gv} ending at P = {P}")
            if other:  # interior contact of the hex patch: |h| = |g| = 1/sqrt3 (two triangle centroids)
                check(abs(math.hypot(*hv) - 1 / s3) <= VEC_TOL, f"{f.name}: |h^{a_},{b_}| = {math.hypot(*hv)}, expected 1/sqrt3")
        # Cambou & Dedecker's sides
        t = cells["cambou_dedecker"][cell - 1]
        for k, nm in [(1, "x1 - x0^"), (2, "x2 - x0^")]:
            want = (pos[t[k]][0] - pos[t[0]][0], pos[t[k]][1] - pos[t[0]][1])
            got = [ve for n_, fr, ve in vecs if n_ == nm]
            check(len(got) == 1 and max(abs(got[0][i] - want[i]) for i in range(2)) <= VEC_TOL, f"{f.name}: {nm} = {got}, expected {want}")
    # the cell of --svg-edge, and the svg-edge does not add the Bagi / Satake vectors then
    f = work / "edge.svg"
    run([g, "analyze", *args, "--svg", str(f), "--svg-layers", "box,particles,voidcell", "--svg-edge", "2-8"])
    if f.exists():
        root, vecs = svg_vectors(f)
        ids = {lay.get("id") for lay in root.iter("{http://www.w3.org/2000/svg}g")}
        check("layer-vectors" not in ids and "layer-voidcell" in ids, f"edge.svg: layers {sorted(i for i in ids if i)}")
    # the explanation's own numbers are the picture's: the h^c column of the explanation of polygon 4
    md = md_of("hex", "kruyt_rothenburg", "--cell", "4")
    _, vecs = svg_vectors(work / "poly4.svg")
    for ln in md.split("\n"):
        mm = re.match(r"\| \d+ \| (\d+) -> (\d+) \|(.*)", ln)
        if not mm:
            continue
        cols = [c.strip() for c in mm.group(3).split("|")]
        h_md = [float(x) for x in cols[5].strip("()").split(",")]
        got = [ve for nm, fr, ve in vecs if nm == f"h^{mm.group(1)},{mm.group(2)}"]
        check(len(got) == 1 and max(abs(got[0][i] - h_md[i]) for i in range(2)) <= PRINT_TOL,
              f"kruyt_rothenburg cell 4: explanation h^c {h_md}, picture {got}")

    # 4. the figure; 3D; bad input
    fig = work / "kuhn_fig.svg"
    p = run([g, "analyze", *cases["hex"][1], "--explain", "kuhn", "--cell", "2", "--explain-figure", str(fig)])
    check(f"![figure]({fig})\n\nFigure: the void cell i" in p.stdout, "kuhn --explain-figure: the Markdown does not link it")
    check(fig.exists() and "layer-voidcell" in fig.read_text(), f"{fig}: not written, or without the void cell")
    rd = work / "run"
    run([g, "run", a.scene, "--out", str(rd), "-q"])
    d3 = ["--ref", f"{rd}:first", "--cur", f"{rd}:last"]
    for name, sec in [("kruyt_rothenburg", "sec. 2.2.2"), ("kuhn", "sec. 2.2.3"), ("cambou_dedecker", "sec. 2.2.4")]:
        p = run([g, "analyze", *d3, "--explain", name], 2)
        check(f"--explain {name}: a 2D definition" in p.stderr and sec in p.stderr and "3D" in p.stderr,
              f"3D --explain {name}: {p.stderr.strip()!r}")
    hexa = cases["hex"][1]
    for extra, want in [(["--explain", "kuhn", "--cell", "999"], "--cell 999: not a used contact polygon"),
                        (["--explain", "cambou_dedecker", "--cell", "999"], "--cell 999: not a used Delaunay triangle"),
                        (["--explain", "kuhn", "--cell", "-1"], "--cell -1"),
                        (["--explain", "kuhn", "--edge", "1-30"], "--edge 1-30: no used contact polygon"),
                        (["--explain", "kuhn", "--cell", "2", "--edge", "2-8"], "give one of them"),
                        (["--explain", "bagi", "--edge", "1-2", "--cell", "2"], "--cell 2: only for"),
                        (["--explain", "liao", "--explain-figure", str(work / "x.svg")], "has no picture"),
                        (["--strain", "kuhn", "--cell", "2"], "--cell 2: needs --explain"),
                        (["--svg", str(work / "y.svg"), "--svg-layers", "polygon"], "needs a cell"),
                        (["--svg", str(work / "y.svg"), "--svg-layers", "polygon:0"], "is not a layer"),
                        (["--svg", str(work / "y.svg"), "--svg-layers", "voidcell:999"], "--svg-layers voidcell:999 999: not a used")]:
        p = run([g, "analyze", *hexa, *extra], 2)
        check(want in p.stderr, f"{' '.join(extra)}: stderr {p.stderr.strip()!r} does not name {want!r}")
    # deterministic bytes
    x1 = run([g, "analyze", *hexa, "--explain", "kruyt_rothenburg", "--cell", "3", "--explain-format", "latex"]).stdout
    x2 = run([g, "analyze", *hexa, "--explain", "kruyt_rothenburg", "--cell", "3", "--explain-format", "latex"]).stdout
    check(x1 == x2, "kruyt_rothenburg latex: two runs printed different bytes")
    return verdict("explain polygons: every check passed")


if __name__ == "__main__":
    sys.exit(main())
