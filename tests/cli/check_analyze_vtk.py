"""End-to-end check of `grainproof analyze --vtk FILE.vtu` (per-particle strain for ParaView). Standard library only:
the .vtu is parsed back with xml.etree, a parser independent of the writer."""
import json
import sys
import xml.etree.ElementTree as ET

from cli_checks import arguments, check, run, verdict


def arrays(path):
    piece = ET.parse(path).getroot().find("UnstructuredGrid/Piece")
    out = {}
    for a in piece.find("PointData").findall("DataArray"):
        out[a.get("Name")] = (int(a.get("NumberOfComponents")), [float(t) for t in a.text.split()])
    return int(piece.get("NumberOfPoints")), out


def main():
    a, g, work = arguments()
    rd = work / "run"
    run([g, "run", a.scene, "--out", str(rd), "-q"])

    # 1. the whole system: every sphere computable; bagi per sphere = the global Bagi strain
    vtu = work / "all.vtu"
    out = json.loads(run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--strain", "bagi", "--vtk", str(vtu), "--json"]).stdout)
    n, arr = arrays(vtu)
    check(out["vtk"]["spheres"] == n and out["vtk"]["bagi_valid"] == n and out["vtk"]["bestfit_valid"] == n, f"vtk summary {out['vtk']}")
    check(sorted(arr) == ["bagi_strain", "bagi_valid", "bestfit_strain", "bestfit_valid", "displacement", "id", "radius"],
          f"arrays {sorted(arr)}")
    E = out["strain"]["bagi"]["symmetric"]
    eps = E[0][0]
    check(eps < -1e-5, f"global bagi e_11 = {eps}: expected the x compression")
    comp, e = arr["bagi_strain"]
    check(comp == 9 and len(e) == 9 * n, f"bagi_strain: {comp} components, {len(e)} values for {n} spheres")
    # The compression's non-affine part is the HCP's B-layer shift, which the per-sphere Bagi mean does not see
    # (tests/analysis/particle_strain_test.cpp), so every sphere has the global strain to round-off: displacements
    # ~1e-6 m from positions ~1e-2 m (17 digits in the .data file) over branches ~2e-3 m: ~1e-15 per term;
    # 1e-14 absolute (~1e-10 |eps|). A wrong component order, sign or image would be off by ~|eps|.
    worst = max(abs(e[9 * p + k] - E[k // 3][k % 3]) for p in range(n) for k in range(9))
    check(worst < 1e-14, f"bagi_strain vs the global Bagi strain: worst {worst:.3e} (bound 1e-14)")
    comp, f = arr["bestfit_strain"]
    # bestfit sees the B-layer shift through the unbalanced Delaunay neighbours: near eps, not equal to it
    worst_f = max(abs(f[9 * p + k] - E[k // 3][k % 3]) for p in range(n) for k in range(9))
    check(worst_f < abs(eps), f"bestfit_strain vs the global strain: worst {worst_f:.3e}, should be below |eps| = {abs(eps):.3e}")
    check(all(v == 1 for v in arr["bagi_valid"][1] + arr["bestfit_valid"][1]), "valid flags: all 1 expected")

    # 2. a box selection: spheres outside the used cells are not computable -- flag 0 and zeros, never NaN
    ref = json.loads(run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--strain", "bagi", "--json"]).stdout)["ref"]
    lo, L = ref["box_low"], ref["box_length"]
    box = f"box:{lo[0]},{lo[0] + 0.6 * L[0]},{lo[1]},{lo[1] + L[1]},{lo[2]},{lo[2] + L[2]}"
    sel = work / "sel.vtu"
    out = json.loads(run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--select", box, "--vtk", str(sel), "--json"]).stdout)
    n, arr = arrays(sel)
    for name in ["bagi", "bestfit"]:
        valid = arr[name + "_valid"][1]
        vals = arr[name + "_strain"][1]
        check(0 < sum(valid) < n and sum(valid) == out["vtk"][name + "_valid"], f"{name}: {sum(valid)} of {n} valid with {box}")
        check(all(x == x for x in vals), f"{name}: a NaN in the file")
        check(all(vals[9 * p + k] == 0.0 for p in range(n) if not valid[p] for k in range(9)), f"{name}: non-zero values at invalid spheres")

    # 3. --vtk alone is something to do; a directory that does not exist is an input error (exit 2)
    run([g, "analyze", "--ref", str(rd), "--cur", str(rd), "--vtk", str(work / "no_such_dir" / "x.vtu")], expect_rc=2)

    return verdict("analyze --vtk: all checks passed")


if __name__ == "__main__":
    sys.exit(main())
