"""End-to-end check of `grainproof analyze` (tests/cli/CMakeLists.txt). Standard library only."""
import json
import math
import sys

from cli_checks import arguments, check, run, verdict


def main():
    a, g, work = arguments()
    rd = work / "run"
    run([g, "run", a.scene, "--out", str(rd), "-q"])

    # 1. every strain definition against the imposed strain
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--strain", "all", "--json"])
    out = json.loads(p.stdout)
    Lr, Lc = out["ref"]["box_length"], out["cur"]["box_length"]
    H = [Lc[k] / Lr[k] - 1 for k in range(3)]  # the box's own gradient: the imposed strain (x only)
    check(H[0] < -1e-5 and H[1] == 0 and H[2] == 0, f"imposed strain {H}: expected a compression along x only")
    for name in ["bestfit", "liao", "cambou", "cambou_delaunay", "bagi", "satake"]:
        s = out["strain"][name]
        check(set(s) == {"gradient", "symmetric", "volume", "n_used"}, f"strain.{name} fields {sorted(s)}")
        e = s["gradient"]
        # Bagi and Satake over the whole periodic system: the fluctuations cancel exactly (the b / h vectors
        # around every sphere close), so e = H up to round-off of displacements ~1e-6 m formed from positions
        # ~1e-2 m written with 17 digits: relative ~1e-16 * 1e-2 / 1e-6 ~ 1e-12; 1e-9 leaves margin.
        # The pair/fit definitions see the non-affine internal shift of the B layers (off-diagonal and e_yy
        # terms ~1e-5 |H|... up to 0.1 |H|), but their e_xx is the box strain within 1e-6 relative here.
        tol = 1e-9 if name in ("bagi", "satake") else 1e-6
        check(abs(e[0][0] - H[0]) <= tol * abs(H[0]), f"strain.{name} e_xx = {e[0][0]}, imposed {H[0]} (tol {tol} relative)")
        if name in ("bagi", "satake"):
            off = max(abs(e[i][j]) for i in range(3) for j in range(3) if (i, j) != (0, 0))
            check(off <= 1e-9 * abs(H[0]), f"strain.{name}: largest other component {off}")
            check(abs(s["volume"] - Lr[0] * Lr[1] * Lr[2]) <= 1e-12 * s["volume"], f"strain.{name} volume {s['volume']}")
    check(out["strain"]["bagi"]["n_used"] == out["strain"]["cambou_delaunay"]["n_used"], "bagi and cambou_delaunay use the same edges")

    # 2. only what is asked: best-fit alone builds no tessellation and no contact network
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--strain", "bestfit", "--json", "--log-stages"])
    out = json.loads(p.stdout)
    check(out["stages"] == ["read_ref", "read_cur", "displacements", "bestfit"], f"bestfit stages {out['stages']}")
    check("delaunay" not in p.stderr and "regular" not in p.stderr, "bestfit alone logged a tessellation stage")
    check(list(out["strain"]) == ["bestfit"], f"bestfit alone printed {list(out['strain'])}")
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--strain", "bagi", "--json"])
    st = json.loads(p.stdout)["stages"]
    check("delaunay" in st and "regular" not in st and "contacts_ref" not in st, f"bagi stages {st}")

    # 3. stress / emt / volume fraction / contacts when asked
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--stress", "--emt", "--contacts", "--stiffness", "1e5",
             "--volume-fraction", "0,0.006,0,0.007,0,0.006", "--json"])
    out = json.loads(p.stdout)
    summary = json.loads((rd / "summary.json").read_text())
    s, ref = out["stress"], summary["stress"]
    # the engine's summary is eq. (11) of the same final state: agreement to the 17-digit positions' round-off
    check(all(abs(s[i][i] - ref[i][i]) <= 1e-9 * abs(ref[i][i]) for i in range(3)), f"stress {s} vs summary {ref}")
    check(s[0][0] < 0, "a compressed packing has negative stress (tension positive)")
    check(out["emt"]["convention"] == "eq74", "emt convention")
    check(0 < out["volume_fraction"]["fraction"] <= 1, f"volume fraction {out['volume_fraction']}")
    check(out["contacts"]["count"] == 6 * 48, f"contacts {out['contacts']['count']}")

    # 3b. Table 14's sub-cells, the moving average (sec. 4.4.2) and the EMT density correction (sec. 5.2.4)
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--emt", "--stiffness", "1e5", "--select", "division:0",
             "--density-correction", "hcp", "--json"])
    out = json.loads(p.stdout)
    dc = out["emt"]["density_corrected"]
    ratio = dc["phi_reference"] / dc["phi_measured"]
    check(abs(dc["phi_reference"] - math.pi / (3 * math.sqrt(2))) < 1e-15, f"phi_reference {dc['phi_reference']}")
    check(0 < dc["phi_measured"] <= 1, f"phi_measured {dc['phi_measured']}")
    c, cc = out["emt"]["C"], dc["C"]
    check(all(abs(cc[i][j] - c[i][j] * ratio) <= 1e-15 * abs(c[0][0]) * ratio for i in range(6) for j in range(6)),
          "density-corrected C = C phi_ref / phi_measured")
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--emt", "--stiffness", "1e5", "--select", "division:1", "--json"])
    sub = json.loads(p.stdout)["emt"]
    check(0 < sub["n_spheres"] < out["emt"]["n_spheres"], f"division:1 uses {sub['n_spheres']} of {out['emt']['n_spheres']} spheres")
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--moving-average", "diagonal:5", "--json"])
    ma = json.loads(p.stdout)["moving_average"]
    check(ma["samples"] == 5 and len(ma["fractions"]) == 5, f"moving average samples {ma}")
    check(abs(ma["average"] - sum(ma["fractions"]) / 5) <= 1e-15, f"moving average mean {ma}")
    run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--select", "division:x", "--strain", "bestfit"], 2)
    run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--density-correction", "hcp", "--strain", "bestfit"], 2)

    # 3c. rotations (eqs. 42-43): the engine's frictionless spheres write zero angles -> none; a copy of its .data
    # with every sphere turned about z by th between the first and the last snapshot (e3 column) -> present and
    # used, and the rotational part is I - Rz(th) whatever the translations (Delta - Delta u = -(Q - I) l).
    p = run([g, "analyze", "--ref", f"{rd}:first", "--cur", f"{rd}:last", "--strain", "liao,cambou", "--json"])
    rot = json.loads(p.stdout)["rotations"]
    check(rot["present"] is False and rot["used"] is False, f"engine run rotations {rot}")
    data = next(rd.glob("*.data"))
    lines = data.read_text().split("\n")
    heads = [i for i, ln in enumerate(lines) if len(ln.split()) == 8]
    th = 0.01
    for k, h in enumerate(heads):
        n = int(lines[h].split()[0])
        for i in range(h + 1, h + 1 + n):
            t = lines[i].split()
            t[9] = repr(th * k / (len(heads) - 1))
            lines[i] = " ".join(t)
    (work / "rot.data").write_text("\n".join(lines))
    p = run([g, "analyze", "--ref", f"{work / 'rot.data'}:first", "--cur", f"{work / 'rot.data'}:last", "--strain", "liao,cambou",
             "--json"])
    out = json.loads(p.stdout)
    rot = out["rotations"]
    check(rot["present"] is True and rot["used"] is True, f"rotated copy: rotations {rot}")
    er = rot["rotational"]["gradient"]
    want = [[1 - math.cos(th), math.sin(th), 0], [-math.sin(th), 1 - math.cos(th), 0], [0, 0, 0]]
    # cos/sin of 17-digit angles and the fit over ~300 contacts: 1e-12 of th
    check(all(abs(er[i][j] - want[i][j]) <= 1e-12 * th for i in range(3) for j in range(3)), f"rotational part {er}")
    lg, cg = out["strain"]["liao"]["gradient"], out["strain"]["cambou"]["gradient"]
    check(all(abs(lg[i][j] - cg[i][j] - er[i][j]) <= 1e-15 for i in range(3) for j in range(3)), "liao = cambou + rotational")

    # 4. explain mode, human output
    p = run([g, "analyze", "--ref", f"{rd}:first", "--cur", f"{rd}:last", "--explain", "bagi", "--edge", "1-13", "--split", "thesis"])
    check("exact: d^{1-13}" in p.stdout and "T = 6 cells" in p.stdout, "explain bagi 1-13 (the thesis' 1-8 edge) printed no exact d")
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--explain", "satake", "--edge", "1-2"])
    check("dual branch vector" in p.stdout, "explain satake")
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--explain", "bestfit", "--sphere", "5"])
    check("residual" in p.stdout, "explain bestfit")

    # 5. bad usage and bad input: exit 2 with one line naming the problem
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd)], 2)
    check("nothing to do" in p.stderr, "no question: " + p.stderr)
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--strain", "bagy"], 2)
    check("bagy" in p.stderr, "bad strain name: " + p.stderr)
    p = run([g, "analyze", "--ref", str(work / "missing"), "--cur", str(rd), "--strain", "bestfit"], 2)
    check("missing" in p.stderr, "missing file: " + p.stderr)
    p = run([g, "analyze", "--ref", f"{rd}:#9", "--cur", str(rd), "--strain", "bestfit"], 2)
    check("#9" in p.stderr, "bad index: " + p.stderr)
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--stress"], 2)
    check("--stiffness" in p.stderr, "stress without stiffness: " + p.stderr)
    p = run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--strain", "bestfit", "--select", "box:1,2"], 2)
    p = run([g, "analyze", "--help"])
    check("eq. (11)" in p.stdout and "eqs. 12-21" in p.stdout, "--help names the equations")

    return verdict("all analyze checks passed")


if __name__ == "__main__":
    sys.exit(main())
