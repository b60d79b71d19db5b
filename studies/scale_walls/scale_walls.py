#!/usr/bin/python3
"""Scale study of sec. 5.2.4: the EMT columns C11, C22, C33 from the stress-strain slopes of wall packings of 900 ... 1e5 spheres.

    studies/scale_walls/scale_walls.py run    --grainproof BUILD/grainproof --work DIR [--axis x --axis y --axis z]  # the runs (minutes; nohup)
    studies/scale_walls/scale_walls.py static --grainproof BUILD/grainproof --work DIR  # the quasi-static limit (NumPy/SciPy; minutes)
    studies/scale_walls/scale_walls.py check  --grainproof BUILD/grainproof             # self-test (seconds; exit 1 on a failure)
The runs of 2026-12-13 (scene, summary.json with the series, timing.json per size and axis; static.json) are kept in
reports/data/scale-walls with the study's parameters (study.json); `grainproof report` writes reports/scale-walls.{md,tex}
from them (lib/report/scale_walls_page.cpp: the slopes, size fits and models). Sphere counts (eq. 141), walls
(eqs. 138-140), wall contacts and t_c (eq. 117) come from `grainproof theory --packing n,p,q --json`, the sphere
centers of the static solve from the .data file of a grainproof run of the packing.

Every packing is the thesis wall HCP (eqs. 131-141, N = (4np - 2p - n) q, Table 13 material), relaxed and then
compressed along one axis a = x, y or z by moving the a+ wall by eq. 119, the other five walls fixed (uniaxial
strain); the slope is sigma_aa against eps_aa = dL_a/L_a, the Voigt diagonal C_aa. The same scene for every size and
axis (only n, p, q and the [[load]] boundary change), so the sizes differ in nothing but N and the relaxation is the
same for the three axes. Standard library only for run and write (json, subprocess); /usr/bin/time -v gives the peak
memory.

Why these parameters (the biggest packing, n = 48, p = q = 24, decides; phi = 0.74, rho = 2000 kg/m^3):
  * quasi-static, x: L_x = (n - 1) l + 2a - 2 delta = 0.103 m (eq. 138); longitudinal wave speed c = sqrt(C11 / (rho phi))
    = 232 m/s with the relaxed C11 = 1.708 k/l (theory emt_prestressed); an elastic round trip 2 L_x / c = 0.88 ms. The
    loading half period is 15 ms = 17 round trips; the inertial correction of the volume-averaged stress is
    ~ (omega L/c)^2 / 12 = (2 pi 0.44 ms / 30 ms)^2 / 12 = 7e-4 relative.
  * quasi-static, y and z: L_y = (2p - 1) (sqrt3/2) l + 2a - 2 delta = 0.0892 m (eq. 139), L_z = (2q - 1) sqrt(2/3) l
    + 2a - 2 delta = 0.0842 m (eq. 140): both shorter than L_x. C22 = C11 (HCP is transversely isotropic about c = z),
    so c_y = 232 m/s: 2 L_y / c_y = 0.77 ms, 19.5 round trips, correction 5.4e-4. C33 = 1.885 k/l is stiffer,
    c_z = sqrt(C33 / (rho phi)) = 244 m/s: 2 L_z / c_z = 0.69 ms, 21.7 round trips, correction 4.4e-4. So the period of
    x (the longest, slowest axis) is quasi-static for y and z too and is kept: one scene but for the load boundary. The
    wall packings are softer than the lattice (the measured slopes), which slows the waves by sqrt(C_meas/C): the
    report recomputes the round trips with the measured slopes (>= 16 for every axis at n = 48).
  * relaxation: the thesis relaxes with the contact dashpot only (W_900: 0.16 s, 3.6e5 steps); the slow modes of a
    1e5 packing would need far longer. A background damping gamma_b = 2.05e-2 kg/s (beta = gamma_b/m = 2000/s)
    takes every mode's energy down by exp(-beta t) = exp(-15) in the 7.5 ms relaxation (the lowest longitudinal mode,
    pi c / L = 7100 rad/s along x, 8200 along y, 9100 along z, all > beta/2, stays underdamped). It stays on during the
    loading: its force -gamma_b v is proportional to the wall velocity, i.e. to sin(theta) with theta = 2 pi t / T, and the
    strain is (1 - cos theta)/2; sampled uniformly in theta over the half period, sin(theta) is symmetric about the mean
    strain, so it adds nothing to the least-squares slope (it only widens the residual).
  * cost: dt = t_c/50 = 4.5e-7 s; 7.5 ms + 16 ms = 5.2e4 steps; 1.08e5 spheres -> 5.6e9 particle-steps per axis.
  * static: the linear response of the same contact network (grainproof's packing of eqs. 131-140) to the wall displacement,
    solved without equations of motion: the quasi-static limit the DEM slopes must reach, and the split of each axis'
    deficit into the wall contacts' compliance (static with stiff walls) and the rest.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

SIZES = [(10, 5, 5), (16, 8, 8), (28, 14, 14), (48, 24, 24)]  # N = 900, 3840, 21168, 108288
STATIC_SIZES = SIZES + [(64, 32, 32)]   # N = 258,048: a size beyond the DEM runs, cheap for a linear solve
STIFF_WALL = 1e3                        # k_w / k: walls that do not yield, to split off the wall-contact compliance
AXES = ("x", "y", "z")  # the + wall of this axis moves; Voigt index 0, 1, 2
PERIOD = 0.03          # s, eq. 119
AMPLITUDE = 1e-5       # m, as the thesis (Table 13)
SAMPLES = 40           # output intervals over the half period
EVERY = PERIOD / 2 / SAMPLES
RELAX = 20 * EVERY     # 7.5 ms, a whole number of output intervals
GAMMA_B = 2.05e-2      # kg/s
RADIUS, OVERLAP, K, DENSITY, DASHPOT = 1.07e-3, 1e-6, 1e5, 2000.0, 4e-2
BRANCH = 2 * RADIUS - OVERLAP   # l, the lattice spacing of eqs. 131-140


_PACKINGS = {}


def packing(grainproof, n, p, q):
    """`grainproof theory --packing n,p,q --json`: N (eq. 141), the walls (eqs. 138-140), the spheres touching each wall,
    t_c and dt (eq. 117) of the thesis material, which is this study's (Table 13)."""
    if (n, p, q) not in _PACKINGS:
        out = subprocess.run([grainproof, "theory", "--packing", f"{n},{p},{q}", "--json"], stdout=subprocess.PIPE, check=True, text=True)
        _PACKINGS[(n, p, q)] = json.loads(out.stdout)
    return _PACKINGS[(n, p, q)]


def run_name(N, axis):
    return f"W_{N}_{axis}"


def study_parameters():
    """reports/data/scale-walls/study.json: what the page (lib/report/scale_walls_page.cpp) reads besides the runs."""
    return {"period": PERIOD, "amplitude": AMPLITUDE, "samples": SAMPLES, "radius": RADIUS, "overlap": OVERLAP, "stiffness": K,
            "density": DENSITY, "dashpot": DASHPOT, "background_damping": GAMMA_B, "stiff_wall": STIFF_WALL,
            "sizes": [list(s) for s in SIZES], "static_sizes": [list(s) for s in STATIC_SIZES]}


def scene_text(n, p, q, N, axis="x"):
    if axis not in AXES:
        raise ValueError(f"scale_walls.py: axis = {axis!r}: must be one of {', '.join(AXES)}")
    return f"""description = "scale study (studies/scale_walls/scale_walls.py): wall HCP n = {n}, p = {p}, q = {q} (N = {N}), relaxed with background damping, compressed along {axis} by eq. 119"
[packing]
lattice = "hcp"
boundary = "walls"
n = {n}
p = {p}
q = {q}
radius = {RADIUS}
overlap = {OVERLAP}
[material]
density = {DENSITY}
stiffness = {K}
dashpot = {DASHPOT}
background_damping = {GAMMA_B}
[run]
duration = {PERIOD / 2 + 2 * EVERY}
dt = "auto"
precision = "double"
[relax]
kinetic_energy_below = 1e-60
time_limit = {RELAX}
check_every = {EVERY}
[[load]]
boundary = "{axis}+"
amplitude = {AMPLITUDE}
period = {PERIOD}
[output]
every = {EVERY}
observables = ["energy", "stress", "box"]
"""


def cmd_run(a):
    work = Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    (work / "study.json").write_text(json.dumps(study_parameters(), indent=1) + "\n")
    axes = a.axis or ["x"]
    # sizes outer, axes inner: the small packings of every axis are done before the big ones start
    for (n, p, q), axis in ((size, ax) for size in SIZES for ax in axes):
        N = packing(a.grainproof, n, p, q)["N"]
        name = run_name(N, axis)
        d = work / name
        if (d / "summary.json").exists() and (d / "timing.json").exists():
            print(name, "done already", flush=True)
            continue
        d.mkdir(exist_ok=True)
        (d / "scene.toml").write_text(scene_text(n, p, q, N, axis))
        load0 = os.getloadavg()
        t0 = time.time()
        pr = subprocess.run(["/usr/bin/time", "-v", a.grainproof, "run", str(d / "scene.toml"), "--out", str(d / "run"), "-q"],
                            capture_output=True, text=True)
        wall = time.time() - t0
        load1 = os.getloadavg()
        if pr.returncode != 0:
            print(name, "FAILED", pr.stderr[-2000:], flush=True)
            sys.exit(1)
        rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", pr.stderr).group(1))
        cpu = sum(float(re.search(rf"{w} time \(seconds\): ([\d.]+)", pr.stderr).group(1)) for w in ("User", "System"))
        (d / "summary.json").write_text((d / "run" / "summary.json").read_text())
        (d / "timing.json").write_text(json.dumps({"wall_s": wall, "cpu_s": cpu, "max_rss_kb": rss, "load_before": load0,
                                                   "load_after": load1, "n": n, "p": p, "q": q, "axis": axis}, indent=1))
        print(f"{name}: wall {wall:.1f} s, cpu {cpu:.1f} s, rss {rss / 1024:.1f} MB, load {load0[0]:.1f} -> {load1[0]:.1f}", flush=True)


# ---------------------------------------------------------------------------------------------------------------
# The quasi-static limit of the same contact network: the linear response of the wall HCP of eqs. 131-141 to a
# displacement u of one + wall, solved directly (no equations of motion). An independent check of the DEM slopes
# (the same packing as the engine's, taken from a grainproof run; the solve is independent of the engine) and the
# tool that splits the deficit of an axis into its causes (wall-contact stiffness, edges). NumPy/SciPy are imported
# only here.

def wall_hcp_positions(grainproof, n, p, q):
    """Sphere centers of the wall HCP (m, measured from the low walls) and the far wall positions: the .data file of a
    grainproof run of the packing that stops at t = 0 (eqs. 131-140 in lib/packing; 17 digits, a double round-trips)."""
    import numpy as np
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(tmp) / "scene.toml"
        scene.write_text(scene_text(n, p, q, 0).split("[run]")[0].split("\n", 1)[1]
                         + '[run]\nduration = 0\ndt = "auto"\n[output]\nevery = 1\nfiles = ["data"]\n')
        subprocess.run([grainproof, "run", str(scene), "--out", str(Path(tmp) / "run"), "-q"], check=True)
        data = sorted((Path(tmp) / "run").glob("*.data"))
        if not data:
            raise RuntimeError(f"wall HCP n={n} p={p} q={q}: grainproof run wrote no .data file")
        lines = data[0].read_text().split("\n")
    head = [float(v) for v in lines[0].split()]
    count, low, high = int(head[0]), np.array(head[2:5]), np.array(head[5:8])
    x = np.array([[float(v) for v in ln.split()[:3]] for ln in lines[1:1 + count]]) - low
    N = packing(grainproof, n, p, q)["N"]
    if len(x) != N:
        raise RuntimeError(f"wall HCP n={n} p={p} q={q}: {len(x)} spheres in the .data file, eq. 141 says {N}")
    return x, tuple(high - low)


def stiffness(x, far, wall_k=K):
    """Tangent stiffness of the frictionless linear-spring network (sparse 3N x 3N) and the wall contacts per wall.
    Sphere pair with branch r n, compressive force f = k (2a - r): block k n n^T - (f/r)(I - n n^T) (the bond
    Hessian of theory emt_prestressed); a sphere at distance d < a from a plane wall: k_w e e^T."""
    import numpy as np
    from scipy.spatial import cKDTree
    from scipy.sparse import coo_matrix
    N = len(x)
    pairs = cKDTree(x).query_pairs(2 * RADIUS, output_type="ndarray")
    i, j = pairs[:, 0].astype(np.int32), pairs[:, 1].astype(np.int32)   # int32: half the memory at N ~ 3e5
    d = x[i] - x[j]
    r = np.linalg.norm(d, axis=1)
    nv = d / r[:, None]
    f = K * (2 * RADIUS - r)
    nn = nv[:, :, None] * nv[:, None, :]
    B = K * nn - (f / r)[:, None, None] * (np.eye(3)[None] - nn)
    rows, cols, vals = [], [], []
    for a_, b_, sgn in ((i, i, 1), (j, j, 1), (i, j, -1), (j, i, -1)):
        for u in range(3):
            for v in range(3):
                rows.append(3 * a_ + u)
                cols.append(3 * b_ + v)
                vals.append(sgn * B[:, u, v])
    walls = {}
    for ax in range(3):
        for side, dist in (("-", x[:, ax]), ("+", far[ax] - x[:, ax])):
            idx = np.nonzero(dist < RADIUS)[0].astype(np.int32)
            walls[AXES[ax] + side] = idx
            rows.append(3 * idx + ax)
            cols.append(3 * idx + ax)
            vals.append(np.full(len(idx), float(wall_k)))
    Kmat = coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(3 * N, 3 * N)).tocsr()
    return Kmat, walls, {"sphere_pairs": int(len(i)), "in_plane": int(np.sum(np.abs(nv[:, 2]) < 0.1)),
                         **{w: int(len(v)) for w, v in walls.items()}}


def solve_static(Kmat, F):
    """K U = F by conjugate gradients (Jacobi preconditioned; K is symmetric positive definite: the walls hold every
    rigid motion). Relative residual 1e-12: C is a sum over the wall contacts of U, so its relative error is of that order."""
    import numpy as np
    from scipy.sparse import diags
    from scipy.sparse.linalg import cg
    U, info = cg(Kmat, F, tol=1e-12, atol=0.0, M=diags(1.0 / Kmat.diagonal()), maxiter=200000)
    if info != 0:
        raise RuntimeError(f"scale_walls.py static: conjugate gradients did not converge (info = {info})")
    return U, float(np.linalg.norm(Kmat @ U - F) / np.linalg.norm(F))


def static_caa(grainproof, n, p, q, axes=AXES, wall_k=K):
    """C_aa l/k of the wall packing in the quasi-static limit, for each axis a: move the a+ wall inward by u, all other
    walls fixed, solve K U = F, and take sigma_aa = -dF/A_a (the force on the moved wall over its area) against
    eps_aa = -u/L_a. In static equilibrium the eq. 11 average over all contacts, wall contacts included, equals that
    wall traction, so this is the quantity the DEM slope measures."""
    import numpy as np
    x, far = wall_hcp_positions(grainproof, n, p, q)
    Kmat, walls, counts = stiffness(x, far, wall_k)
    l = BRANCH
    out = []
    for axis in axes:
        ia = AXES.index(axis)
        idx = walls[axis + "+"]
        u = 1.0                                     # linear: any u; the wall moves -u along a
        F = np.zeros(3 * len(x))
        F[3 * idx + ia] = -wall_k * u               # the overlap with the moved wall grows by u
        U, resid = solve_static(Kmat, F)
        dF = wall_k * float(np.sum(u + U[3 * idx + ia]))   # force on the a+ wall along +a
        area = far[(ia + 1) % 3] * far[(ia + 2) % 3]
        out.append({"n": n, "p": p, "q": q, "N": len(x), "axis": axis, "wall_k_over_k": wall_k / K,
                    "caa_kl": dF / area / (u / far[ia]) * l / K, "L": far[ia], "residual": resid, "contacts": counts})
    return out




def cmd_static(a):
    work = Path(a.work)
    res = []
    for sizes, kw in ((STATIC_SIZES, K), (SIZES, STIFF_WALL * K)):
        for n, p, q in sizes:
            t0, c0 = time.time(), time.process_time()
            rs = static_caa(a.grainproof, n, p, q, wall_k=kw)
            wall, cpu = time.time() - t0, time.process_time() - c0
            for r in rs:                      # the three axes share the assembly: the cost is per size
                r.update({"size_wall_s": wall, "size_cpu_s": cpu})
            res += rs
            print(f"static n = {n}, k_w/k = {kw / K:g}: {wall:.0f} s wall, {cpu:.0f} s CPU", flush=True)
    (work / "static.json").write_text(json.dumps(res, indent=1) + "\n")
    print("wrote", work / "static.json")


def dem_slope(d, axis):
    """C_aa l/k of a kept run, for the check against the static solve: the slope of sigma_aa against eps_aa over the
    loading half period (NumPy's least squares; the page's own fit is math::fit_line in lib/report/scale_walls_model.cpp)."""
    import numpy as np
    i = AXES.index(axis)
    s = json.loads((d / "summary.json").read_text())
    ser, t0 = s["series"], s["relaxed_at"]
    pts = [(b["high"][i] - b["low"][i], st[i][i]) for t, b, st in zip(ser["time"], ser["box"], ser["stress"])
           if -1e-12 <= t - t0 <= PERIOD / 2 + 1e-9]
    L0 = pts[0][0]
    slope = np.polyfit([(L - L0) / L0 for L, _ in pts], [y for _, y in pts], 1)[0]
    return float(slope) * BRANCH / K


def cmd_check(a):
    """Self-test of the scenes and the static network (seconds). Exit 1 with the failed checks listed, 77 (ctest:
    skipped) without NumPy/SciPy."""
    import importlib.util
    missing = [m for m in ("numpy", "scipy") if importlib.util.find_spec(m) is None]
    if missing:                                   # the static network solve needs them
        print(f"SKIPPED: no {', '.join(missing)} for {sys.executable} (NumPy and SciPy are under /usr/bin/python3: "
              "apt-get install python3-numpy python3-scipy)")
        sys.exit(77)
    fails = []

    def expect(ok, what):
        print(("ok   " if ok else "FAIL ") + what, flush=True)
        if not ok:
            fails.append(what)

    g = a.grainproof
    # 1. the scenes differ between the axes only in the description and the [[load]] boundary
    base = scene_text(10, 5, 5, 900, "x").splitlines()
    for axis in AXES:
        t = scene_text(10, 5, 5, 900, axis).splitlines()
        diff = [(u, v) for u, v in zip(base, t) if u != v]
        expect(len(t) == len(base) and f'boundary = "{axis}+"' in t and all(u.startswith("description") or u.startswith("boundary")
               for u, _ in diff), f"scene for axis {axis}: moves the {axis}+ wall, otherwise the x scene")
    try:
        scene_text(10, 5, 5, 900, "w")
        expect(False, "axis = 'w' is refused")
    except ValueError as e:
        expect("axis" in str(e) and "'w'" in str(e) and "x, y, z" in str(e), f"axis = 'w' is refused: {e}")
    # 2. the kept runs' directories are named by eq. 141's N and their timing.json by their size
    kept = Path(__file__).resolve().parents[2] / "reports" / "data" / "scale-walls"
    study = json.loads((kept / "study.json").read_text())
    expect(study == json.loads(json.dumps(study_parameters())), "reports/data/scale-walls/study.json holds this script's parameters")
    # 3. the static network of grainproof's packing against the wall contacts of `grainproof theory --packing` (eqs.
    #    131-141, counted per wall) and N of eq. 141
    for n, p, q in [(10, 5, 5), (7, 4, 3)]:
        x, far = wall_hcp_positions(g, n, p, q)
        _, walls, counts = stiffness(x, far)
        want = packing(g, n, p, q)["wall_contacts"]
        got = {w: counts[w] for w in want}
        expect(got == want, f"wall HCP n={n} p={p} q={q}: wall contacts {got} (grainproof theory --packing: {want})")
        box = [v["value"] for v in packing(g, n, p, q)["box"]]
        expect(all(abs(u / v - 1) < 1e-12 for u, v in zip(far, box)), f"wall HCP n={n} p={p} q={q}: .data box {list(far)} against eqs. 138-140 {box}")
    #    The walls of eqs. 138-140 against the engine's box in the kept runs (the walls rest during the relaxation; 1e-12
    #    relative: the exact lengths rounded once against a few double operations of the engine).
    for n, p, q in SIZES:
        P = packing(g, n, p, q)
        for axis in AXES:
            d = kept / run_name(P["N"], axis)
            if (d / "summary.json").exists():
                b = json.loads((d / "summary.json").read_text())["series"]["box"][0]
                L = [hi - lo for hi, lo in zip(b["high"], b["low"])]
                want = [v["value"] for v in P["box"]]
                expect(all(abs(u / v - 1) < 1e-12 for u, v in zip(L, want)), f"{d.name}: engine box {L} against eqs. 138-140 {want}")
    # 4. the DEM slopes of the kept N = 900 runs against the static solve of the same network. Tolerance 3e-3: the
    #    static solve is linearised about the lattice overlaps delta (the relaxed ones reach 2 delta: O(delta/l) = 5e-4
    #    times a few), the finite amplitude adds O(u/L_a) = 5e-4, the inertia <= 7e-4; the axes differ by 10-25 %.
    st = {r["axis"]: r for r in static_caa(g, 10, 5, 5)}
    for axis in AXES:
        d = kept / run_name(900, axis)
        if not (d / "timing.json").exists():
            expect(False, f"kept run {d} exists")
            continue
        dem = dem_slope(d, axis)
        rel = dem / st[axis]["caa_kl"] - 1
        expect(abs(rel) < 3e-3, f"N = 900, axis {axis}: DEM {dem:.5f} k/l against static {st[axis]['caa_kl']:.5f} k/l ({rel:+.1e})")
    if fails:
        sys.exit(f"scale_walls.py check: {len(fails)} failed")
    print("scale_walls.py check: all passed")


def main():
    ap = argparse.ArgumentParser()
    sp = ap.add_subparsers(dest="cmd", required=True)
    r = sp.add_parser("run")
    r.add_argument("--grainproof", required=True)
    r.add_argument("--work", required=True)
    r.add_argument("--axis", action="append", choices=AXES, help="axis whose + wall moves (repeatable; default x)")
    st = sp.add_parser("static")
    st.add_argument("--grainproof", required=True)
    st.add_argument("--work", required=True)
    c = sp.add_parser("check")
    c.add_argument("--grainproof", required=True)
    a = ap.parse_args()
    {"run": cmd_run, "static": cmd_static, "check": cmd_check}[a.cmd](a)


if __name__ == "__main__":
    main()
