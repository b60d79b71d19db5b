#!/usr/bin/python3
"""Scale study of sec. 5.2.4: the EMT columns C11, C22, C33 from the stress-strain slopes of wall packings of 900 ... 1e5 spheres.

    reports/scale_walls.py run    --grainproof BUILD/grainproof --work DIR [--axis x --axis y --axis z]   # the runs (minutes; nohup)
    reports/scale_walls.py static --work DIR     # the quasi-static limit of the same networks (NumPy/SciPy; minutes)
    reports/scale_walls.py write  --work DIR [--out reports]                                          # scale-walls.{md,tex}
    reports/scale_walls.py check                 # self-test of the axis handling (seconds; exit 1 on a failure)
The runs of 2026-12-13 (scene, summary.json with the series, timing.json per size and axis; static.json) are kept in
reports/data/scale-walls: `reports/scale_walls.py write --work reports/data/scale-walls` regenerates the report.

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
  * static: the linear response of the same contact network (built here from eqs. 131-140) to the wall displacement,
    solved without equations of motion: the quasi-static limit the DEM slopes must reach, and the split of each axis'
    deficit into the wall contacts' compliance (static with stiff walls) and the rest.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time
from pathlib import Path

SIZES = [(10, 5, 5), (16, 8, 8), (28, 14, 14), (48, 24, 24)]  # N = 900, 3840, 21168, 108288
AXES = ("x", "y", "z")  # the + wall of this axis moves; Voigt index 0, 1, 2
PERIOD = 0.03          # s, eq. 119
AMPLITUDE = 1e-5       # m, as the thesis (Table 13)
SAMPLES = 40           # output intervals over the half period
EVERY = PERIOD / 2 / SAMPLES
RELAX = 20 * EVERY     # 7.5 ms, a whole number of output intervals
GAMMA_B = 2.05e-2      # kg/s
RADIUS, OVERLAP, K, DENSITY, DASHPOT = 1.07e-3, 1e-6, 1e5, 2000.0, 4e-2
BRANCH = 2 * RADIUS - OVERLAP   # l, the lattice spacing of eqs. 131-140


def n_spheres(n, p, q):
    return (4 * n * p - 2 * p - n) * q


def run_name(n, p, q, axis):
    return f"W_{n_spheres(n, p, q)}_{axis}"


def scene_text(n, p, q, axis="x"):
    if axis not in AXES:
        raise ValueError(f"scale_walls.py: axis = {axis!r}: must be one of {', '.join(AXES)}")
    return f"""description = "scale study (reports/scale_walls.py): wall HCP n = {n}, p = {p}, q = {q} (N = {n_spheres(n, p, q)}), relaxed with background damping, compressed along {axis} by eq. 119"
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
    axes = a.axis or ["x"]
    # sizes outer, axes inner: the small packings of every axis are done before the big ones start
    for (n, p, q), axis in ((size, ax) for size in SIZES for ax in axes):
        name = run_name(n, p, q, axis)
        d = work / name
        if (d / "summary.json").exists() and (d / "timing.json").exists():
            print(name, "done already", flush=True)
            continue
        d.mkdir(exist_ok=True)
        (d / "scene.toml").write_text(scene_text(n, p, q, axis))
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


def fit(x, y):
    m = len(x)
    xm, ym = sum(x) / m, sum(y) / m
    sxx = sum((u - xm) ** 2 for u in x)
    b = sum((u - xm) * (v - ym) for u, v in zip(x, y)) / sxx
    c = ym - b * xm
    ssr = sum((v - c - b * u) ** 2 for u, v in zip(x, y))
    return b, math.sqrt(ssr / (m - 2) / sxx)


def axis_comparison(rows, fits):
    """The axes side by side at each size that all measured axes have."""
    axes = [ax for ax in AXES if ax in rows]
    if len(axes) < 2:
        return ""
    ns = [r["n"] for r in rows[axes[0]] if all(any(s["n"] == r["n"] for s in rows[ax]) for ax in axes)]
    if not ns:
        return ""
    dev = {(r["axis"], r["n"]): r["dev"] for ax in axes for r in rows[ax]}
    lines = ["| n | " + " | ".join(f"dev {ax}" for ax in axes) + " | " + " | ".join(f"{ax}/x" for ax in axes if ax != "x") + " |",
             "|---|" + "---|" * (len(axes) + len([ax for ax in axes if ax != "x"]))]
    for n in ns:
        lines.append(f"| {n} | " + " | ".join(f"{100 * dev[(ax, n)]:+.2f} %" for ax in axes) + " | "
                     + " | ".join(f"{dev[(ax, n)] / dev[('x', n)]:.2f}" for ax in axes if ax != "x") + " |")
    return "Deviations side by side (and as a fraction of x's):\n\n" + "\n".join(lines) + "\n"


def analyse(d, axis, theory_caa):
    """The slope sigma_aa against eps_aa = dL_a/L_a of one run (a = axis), and its cost."""
    i = AXES.index(axis)
    s = json.loads((d / "summary.json").read_text())
    tm = json.loads((d / "timing.json").read_text())
    ser = s["series"]
    t0 = s["relaxed_at"]
    xs, ys = [], []
    L0 = None
    pre = None                     # the last output of the relaxation, before the wall has moved
    for t, box, st in zip(ser["time"], ser["box"], ser["stress"]):
        tau = t - t0
        if tau < -1e-12:
            pre = (t, st)
            continue
        if tau > PERIOD / 2 + 1e-9:
            continue
        L = box["high"][i] - box["low"][i]
        if L0 is None:
            L0 = L
        xs.append((L - L0) / L0)   # eps_aa (negative: compression); lateral walls fixed: uniaxial strain
        ys.append(st[i][i])        # sigma_aa, tension positive (eq. 11)
    caa, se = fit(xs, ys)
    l = BRANCH
    steps = s["steps"]
    N = s["N"]
    # E_kin at the end of the relaxation against the elastic work of the loading, sigma eps V / 2
    ek_relax = next(e for t, e in zip(ser["time"], ser["kinetic_energy"]) if t >= t0 - 1e-12)
    work = abs(caa * xs[-1] ** 2 / 2 * s["volume"])
    return {"axis": axis, "N": N, "n": tm["n"], "p": tm["p"], "q": tm["q"], "caa": caa, "caa_kl": caa * l / K, "se_kl": se * l / K,
            "dev": caa * l / K / theory_caa - 1, "samples": len(xs), "steps": steps, "wall_s": tm["wall_s"], "cpu_s": tm["cpu_s"],
            "rss_mb": tm["max_rss_kb"] / 1024, "pss": N * steps / tm["wall_s"], "pss_cpu": N * steps / tm["cpu_s"],
            "bytes_per_sphere": tm["max_rss_kb"] * 1024 / N, "load": tm["load_before"][0], "load_after": tm["load_after"][0],
            "ek_relax": ek_relax, "work": work, "pre": pre, "L": L0, "phi": s["volume_fraction"]}


def quasi_static(L, c_kl, phi):
    """Elastic transit of the loaded length L against the eq. 119 half period: wave speed c = sqrt(C/(rho phi)),
    round trips 2L/c in T/2, inertial correction (omega L/c)^2/12 of the volume-averaged stress."""
    l = BRANCH
    c = math.sqrt(c_kl * K / l / (DENSITY * phi))
    return c, PERIOD / 2 / (2 * L / c), (2 * math.pi / PERIOD * L / c) ** 2 / 12


def wall_contact_counts(n, p, q):
    """Spheres touching each wall, counted from eqs. 131-141: the x walls hold the odd A rows (p a layer) and the even
    B rows (p - 1); y- the first A rows (n), y+ the last A rows (even, n - 1), no B row (shifted l/(2 sqrt3) in y);
    z- the bottom A layer ((2n - 1) p), z+ the top B layer ((2n - 1)(p - 1) + n - 1)."""
    return {"x-": (2 * p - 1) * q, "x+": (2 * p - 1) * q, "y-": n * q, "y+": (n - 1) * q, "z-": (2 * n - 1) * p,
            "z+": (2 * n - 1) * (p - 1) + n - 1}


def wall_lengths(n, p, q):
    """L_x, L_y, L_z of the wall packing, eqs. 138-140."""
    l = BRANCH
    e2 = 2 * RADIUS - 2 * OVERLAP
    return ((n - 1) * l + e2, (2 * p - 1) * math.sqrt(3) / 2 * l + e2, (2 * q - 1) * math.sqrt(2 / 3) * l + e2)


def wall_series_model(n, p, q, axis, c_kl, wall_k_over_k=1.0):
    """1-D estimate of C_aa(walls)/C_aa - 1: the lattice (C_aa) between the outermost centre planes, L_a - 2(a - delta),
    in series with the wall contacts of the a- and a+ walls (N_w springs k_w over the wall area A each), over L_a.
    Load spreading from the contacts and the cut lattice at the side walls are left out."""
    l = BRANCH
    ia = AXES.index(axis)
    L = wall_lengths(n, p, q)
    area = L[(ia + 1) % 3] * L[(ia + 2) % 3]
    cnt = wall_contact_counts(n, p, q)
    kw = wall_k_over_k * K
    C = c_kl * K / l
    compliance = (L[ia] - 2 * (RADIUS - OVERLAP)) / C + area / (kw * cnt[axis + "-"]) + area / (kw * cnt[axis + "+"])
    return L[ia] / compliance / C - 1


def det3(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def size_fits(rows):
    """dev against 1/n: two biggest -> dev = B + A/n; three biggest -> dev = B + A/n + C/n^2 (exactly determined)."""
    out = {}
    if len(rows) >= 2:
        r1, r2 = rows[-2], rows[-1]
        A = (r2["dev"] - r1["dev"]) / (1 / r2["n"] - 1 / r1["n"])
        out["two"] = (r2["dev"] - A / r2["n"], A)
    if len(rows) >= 3:
        pts = rows[-3:]
        M = [[1.0, 1.0 / r["n"], 1.0 / r["n"] ** 2] for r in pts]
        y = [r["dev"] for r in pts]
        D = det3(M)
        sol = []
        for c in range(3):
            Mc = [row[:] for row in M]
            for i in range(3):
                Mc[i][c] = y[i]
            sol.append(det3(Mc) / D)
        out["three"] = tuple(sol)
    return out


def collect(work, rel):
    """rows[axis] = the analysed runs of that axis, smallest first (the sizes not run yet are left out)."""
    rows = {}
    for i, axis in enumerate(AXES):
        for n, p, q in SIZES:
            d = work / run_name(n, p, q, axis)
            if (d / "timing.json").exists():
                rows.setdefault(axis, []).append(analyse(d, axis, rel[i][i]["value"]))
    return rows


def dem_hours(N, big):
    """One core's hours for the DEM study of N spheres at the CPU rate of the run `big`: steps ~ n ~ N^(1/3) (the loading
    half period stays a fixed number of elastic round trips), so particle-steps ~ N^(4/3)."""
    return N * big["steps"] * (N / big["N"]) ** (1 / 3) / big["pss_cpu"] / 3600


def load_static(work, rel):
    """static[(axis, n, k_w/k)] = the static solve of reports/scale_walls.py static, with dev against the theory."""
    f = work / "static.json"
    if not f.exists():
        return {}
    out = {}
    for r in json.loads(f.read_text()):
        i = AXES.index(r["axis"])
        r["dev"] = r["caa_kl"] / rel[i][i]["value"] - 1
        out[(r["axis"], r["n"], r["wall_k_over_k"])] = r
    return out


def cmd_write(a):
    work = Path(a.work)
    out = Path(a.out)
    th = json.loads((Path(__file__).resolve().parent / "theory.json").read_text())["emt_prestressed"]
    rel = th["stress_strain_relaxed_voigt"]
    aff = th["stress_strain_affine_voigt"]
    rows = collect(work, rel)
    if not rows:
        sys.exit("scale_walls.py write: no finished run under " + str(work))
    axes = [ax for ax in AXES if ax in rows]
    allrows = [r for ax in axes for r in rows[ax]]
    big = max(allrows, key=lambda r: (r["N"], r["pss_cpu"]))  # the biggest packing; of its runs the least disturbed
    vo = {ax: AXES.index(ax) for ax in AXES}
    cn = {ax: f"C{vo[ax] + 1}{vo[ax] + 1}" for ax in AXES}
    md = []
    md.append("# Scale study: the EMT columns C11, C22, C33 of wall packings from stress-strain slopes (sec. 5.2.4)\n")
    md.append("Generated by `reports/scale_walls.py write` from the runs of `reports/scale_walls.py run` "
              "(the scenes, the parameters and why they are quasi-static are in the script's docstring). Thesis "
              "wall HCP (eqs. 131-141, Table 13 material: a = 1.07e-3 m, delta = 1e-6 m, k = 1e5 N/m, gamma0 = 4e-2 kg/s, "
              "rho = 2000 kg/m^3), relaxed for 7.5 ms with background damping gamma_b = 2.05e-2 kg/s, then the + wall of one "
              f"axis a = x, y or z moved inward by eq. 119 (amplitude {AMPLITUDE} m, period {PERIOD} s), the other five walls "
              "fixed (uniaxial strain); C_aa = least-squares slope of sigma_aa (eq. 11) against eps_aa = dL_a/L_a over the "
              f"{SAMPLES + 1} outputs of the half period. grainproof double, one core, dt = t_c/50.\n")
    md.append("Reference: the relaxed Cauchy tangent of the pre-stressed HCP (theory emt_prestressed/stress_strain_relaxed_voigt, "
              "with the internal shift of the B layers) and the affine value (eq. 79, what the thesis compares with), in k/l:\n")
    md.append("| axis | column | relaxed (exact) | relaxed | affine (eq. 79) |")
    md.append("|---|---|---|---|---|")
    for ax in AXES:
        i = vo[ax]
        md.append(f"| {ax} | {cn[ax]} | {rel[i][i]['exact']} | {rel[i][i]['value']:.6f} | {aff[i][i]['value']:.6f} |")
    md.append("")
    iso = rel[0][0]["exact"] == rel[1][1]["exact"] and aff[0][0]["exact"] == aff[1][1]["exact"]
    md.append(("C22 = C11 exactly in the theory (HCP is transversely isotropic about c = z). " if iso else
               "C22 differs from C11 in theory.json: check the theory (HCP is transversely isotropic about c = z). ")
              + (f"C33 is {'stiffer' if rel[2][2]['value'] > rel[0][0]['value'] else 'softer'}"
                 + (", and its relaxed and affine values are equal: the internal shift of the B layers is in the basal plane "
                    "and a strain along c does not drive it.\n" if rel[2][2]["exact"] == aff[2][2]["exact"] else ".\n")))
    md.append("| axis | N | n p q | L_a (m) | C_aa l/k | std. err. | vs relaxed theory | E_kin after relax (J) | loading work (J) | steps | wall (s) | CPU (s) | particle-steps/s (wall) | particle-steps/s (CPU) | peak RSS (MB) | bytes/sphere | load avg |")
    md.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in allrows:
        md.append(f"| {r['axis']} | {r['N']} | {r['n']} {r['p']} {r['q']} | {r['L']:.4f} | {r['caa_kl']:.5f} | {r['se_kl']:.1e} | {100 * r['dev']:+.2f} % | "
                  f"{r['ek_relax']:.1e} | {r['work']:.1e} | {r['steps']} | {r['wall_s']:.0f} | {r['cpu_s']:.0f} | {r['pss']:.2e} | {r['pss_cpu']:.2e} | "
                  f"{r['rss_mb']:.0f} | {r['bytes_per_sphere']:.0f} | {r['load']:.1f} |")
    md.append("")
    # the same relaxation for every axis: the state before the wall moves must not depend on the axis
    same = []
    for n, p, q in SIZES:
        rs = [r for r in allrows if r["n"] == n and r["pre"] is not None]
        if len(rs) >= 2:
            t0, s0 = rs[0]["pre"]
            identical = all(r["pre"][0] == t0 and r["pre"][1] == s0 for r in rs[1:])
            scale = max(abs(s0[j][j]) for j in range(3))
            diff = max(abs(r["pre"][1][j][m] - s0[j][m]) for r in rs[1:] for j in range(3) for m in range(3)) / scale
            same.append(f"N = {rs[0]['N']} ({', '.join(r['axis'] for r in rs)}): "
                        + ("bitwise identical" if identical else f"{diff:.1e} relative"))
    if same:
        md.append("The relaxation does not depend on the axis (only the [[load]] boundary differs between the scenes): the "
                  "stress tensors of the last output before the wall moves, compared between the axes of one size: "
                  + "; ".join(same) + ".\n")
    # quasi-static check of the biggest size of each axis, with the theory's C_aa and with the measured slope (slower)
    md.append("Quasi-static check, the biggest packing of each axis (wave speed sqrt(C_aa/(rho phi)) with phi of the packing; "
              "the measured slope gives the slower, conservative speed):\n")
    md.append("| axis | N | L_a (m) | phi | c theory (m/s) | round trips in T/2 | inertial correction | c measured (m/s) | round trips | inertial correction |")
    md.append("|---|---|---|---|---|---|---|---|---|---|")
    for ax in axes:
        r = rows[ax][-1]
        ct, nt, et = quasi_static(r["L"], rel[vo[ax]][vo[ax]]["value"], r["phi"])
        cm, nm, em = quasi_static(r["L"], r["caa_kl"], r["phi"])
        md.append(f"| {ax} | {r['N']} | {r['L']:.4f} | {r['phi']:.4f} | {ct:.0f} | {nt:.1f} | {et:.1e} | {cm:.0f} | {nm:.1f} | {em:.1e} |")
    md.append("")
    # the quasi-static limit of the same network (reports/scale_walls.py static)
    static = load_static(work, rel)
    if static:
        md.append("## The quasi-static limit of the same contact network\n")
        md.append("`reports/scale_walls.py static` builds the wall HCP from eqs. 131-140 itself (not from the engine), takes "
                  "its contact network (every pair closer than 2a, every sphere closer than a to a wall; the counts agree "
                  "with the engine's .fstat at N = 900 and 3840, checked once, and `check` compares them with eq. 141's "
                  "bookkeeping and the walls with the engine's box) with the tangent stiffness of each frictionless linear "
                  "spring, k n n^T - (f/r)(I - n n^T) (the bond Hessian of theory emt_prestressed; a wall contact k e e^T), "
                  "moves one + wall by u with the other five fixed, and solves K U = F by conjugate gradients (relative "
                  "residual < 1e-12): C_aa = (dF_wall/A_a)/(u/L_a). No inertia, no damping, no relaxation history: if the DEM "
                  "slopes are quasi-static they must equal it to the inertial correction (~1e-3).\n")
        md.append("| axis | N | DEM C_aa l/k | static C_aa l/k | DEM/static - 1 | static vs relaxed theory | static, stiff walls (k_w = "
                  f"{STIFF_WALL:.0e} k) vs theory | wall-contact part |")
        md.append("|---|---|---|---|---|---|---|---|")
        for r in allrows:
            st = static.get((r["axis"], r["n"], 1.0))
            sw = static.get((r["axis"], r["n"], STIFF_WALL))
            if not st:
                continue
            stiff = f"{100 * sw['dev']:+.2f} %" if sw else "-"
            part = f"{100 * (st['dev'] - sw['dev']):+.2f} %" if sw else "-"
            md.append(f"| {r['axis']} | {r['N']} | {r['caa_kl']:.5f} | {st['caa_kl']:.5f} | {r['caa_kl'] / st['caa_kl'] - 1:+.1e} | "
                      f"{100 * st['dev']:+.2f} % | {stiff} | {part} |")
        md.append("")
        agree = [abs(r["caa_kl"] / static[(r["axis"], r["n"], 1.0)]["caa_kl"] - 1) for r in allrows if (r["axis"], r["n"], 1.0) in static]
        if agree:
            md.append(f"The DEM slopes equal the static response of their network to {max(agree):.1e} at worst (all {len(agree)} runs): "
                      "the deficit against the theory is a property of the wall packing's contact network, not of the "
                      "dynamics, the damping or the relaxation (the relaxation keeps every contact, checked once on the engine's "
                      ".fstat at N = 3840: the same 21,750 contacts before and after it, the smallest overlap after it 0.03 delta; "
                      "it changes the overlaps by O(delta), i.e. the stiffness by O(delta/l) = 5e-4).\n")
    # size fits per axis
    md.append("## Size dependence, per axis\n")
    md.append("A boundary layer of fixed thickness gives dev ~ A/n (+ C/n^2 from the edges), n spheres a row "
              "(the packings here have p = q = n/2, so n/L_a is the same for every size and axis).\n")
    md.append("| axis | data | dev at the biggest n | two biggest: dev = B + A/n | B (n -> infinity) | three biggest: B + A/n + C/n^2 (exact) | B |")
    md.append("|---|---|---|---|---|---|---|")
    fits = {}
    srows = {}
    for ax in AXES:
        srows[ax] = sorted((v for k, v in static.items() if k[0] == ax and k[2] == 1.0), key=lambda v: v["n"])
    for ax in axes:
        for label, rr in (("DEM", rows[ax]), ("static", srows[ax])):
            if not rr:
                continue
            f = size_fits(rr)
            if label == "DEM":
                fits[ax] = f
            r = rr[-1]
            two = f"{f['two'][0]:+.4f} {f['two'][1]:+.3f}/n" if "two" in f else "-"
            twoB = f"{100 * f['two'][0]:+.1f} %" if "two" in f else "-"
            three = f"{f['three'][0]:+.4f} {f['three'][1]:+.3f}/n {f['three'][2]:+.2f}/n^2" if "three" in f else "-"
            threeB = f"{100 * f['three'][0]:+.1f} %" if "three" in f else "-"
            md.append(f"| {ax} | {label} (n = {', '.join(str(v['n']) for v in rr)}) | {100 * r['dev']:+.2f} % (n = {r['n']}) | "
                      f"{two} | {twoB} | {three} | {threeB} |")
    md.append("")
    if "x" in fits and "two" in fits["x"]:
        B, A = fits["x"]["two"]
        md.append(f"By the two-point law of x, a packing of 50,000 spheres (n ~ 37, the thesis' wish) would still be "
                  f"{100 * (B + A / 37):+.0f} % off in C11."
                  + (f" The static solve reaches n = {srows['x'][-1]['n']} (N = {srows['x'][-1]['N']})"
                     + (f" in {srows['x'][-1]['size_cpu_s']:.0f} s of CPU for the three axes" if "size_cpu_s" in srows["x"][-1] else "")
                     + ", where the DEM runs would take "
                     f"{dem_hours(srows['x'][-1]['N'], big) * 60:.0f} min of one core per axis (last section)." if srows["x"] else "") + "\n")
    sf = {ax: size_fits(srows[ax]) for ax in AXES if len(srows[ax]) >= 3}
    if sf:
        md.append("Its limits n -> infinity, three-point (two-point): "
                  + ", ".join(f"{ax} {100 * f['three'][0]:+.2f} % ({100 * f['two'][0]:+.2f} %)" for ax, f in sf.items())
                  + f": the wall packings tend to the theory's C_aa, to within the "
                  f"{100 * max(abs(f['two'][0] - f['three'][0]) for f in sf.values()):.1f} % by which the two fits differ "
                  "(the C/n^2 term is not small at n ~ 50).")
        nd = SIZES[-1][0]
        sd = {ax: size_fits([v for v in srows[ax] if v["n"] <= nd]) for ax in sf}
        md[-1] += (f" Fitted at the DEM sizes only (n <= {nd}), the static values give "
                   + ", ".join(f"{ax} {100 * f['three'][0]:+.2f} %" for ax, f in sd.items() if "three" in f)
                   + " (three-point; the DEM runs: "
                   + ", ".join(f"{ax} {100 * fits[ax]['three'][0]:+.2f} % (n <= {rows[ax][-1]['n']})" for ax in axes if "three" in fits.get(ax, {}))
                   + "): the extrapolated limits move toward the theory as bigger packings "
                   "enter, as they do when the theory is the limit and the fits' higher orders are still at work.\n")
    # comparison of the axes, from the geometry of eqs. 131-141
    md.append("## Why the axes differ: which walls the layers touch (eqs. 131-141)\n")
    md.append("With l = 2a - delta, every sphere whose centre is a - delta from a wall touches it with the lattice overlap "
              "delta; one row spacing (or more) away, it does not touch it.\n")
    md.append("* x (eqs. 131, 132, 138): in every layer the rows alternate n and n - 1 spheres; the n-rows end a - delta from "
              "both x walls, the (n - 1)-rows half a spacing l/2 short of both. Half the rows of every layer, A and B, carry "
              "the x load into the walls; the other half end free.")
    md.append("* y (eqs. 133-135, 139): the A layers' first and last rows are a - delta from the y walls; the B layers are "
              "shifted l/(2 sqrt3) in y and have one row less, so their first row is l/(2 sqrt3) and their last row (eq. 135) "
              "l/sqrt3 short of the walls. Only the A layers, half the layers, touch the y walls: the same half-short "
              "boundary as along x, with layers instead of rows; the B layers hand their y load to the A layers through "
              "the layer contacts only.")
    md.append("* z (eqs. 136, 137, 140): the bottom A layer and the top B layer are complete and every sphere of them is "
              "a - delta from its wall. Nothing ends short; the boundary is softer because a sphere there has one wall "
              "contact (normal along z, stiffness k) where the lattice has three contacts to the next layer (z stiffness "
              "3 k n_z^2 = 2k, n_z^2 = 2/3), and because the x and y walls cut the lattice at the sides (the B spheres at "
              "the ends of their n-rows lack one of the three neighbours below and above them).\n")
    md.append(axis_comparison(rows, fits))
    # the wall interface as a spring in series with the lattice, per axis
    l = BRANCH
    md.append("A 1-D model for every axis: the lattice (C_aa of the theory) between the outermost centre planes, "
              "L_a - 2(a - delta), in series with the two walls' contacts, N_w springs k_w over the wall area A each; "
              "C_aa(walls)/C_aa = L_a / (L_a - 2(a - delta) + C_aa A (1/N_w- + 1/N_w+)/k_w). The wall is a thin soft "
              "layer whose extra thickness is set by the contacts per wall area (eqs. 131-141, counted per wall):\n")
    md.append("| axis | wall contacts per l^2 of wall (a-, a+), n = 48 | lattice C_aa l/k | extra thickness 2 C_aa/(k rho_w) - 2(a - delta), in l |")
    md.append("|---|---|---|---|")
    n48 = SIZES[-1]
    for ax in AXES:
        ia = AXES.index(ax)
        L = wall_lengths(*n48)
        area = L[(ia + 1) % 3] * L[(ia + 2) % 3]
        cnt = wall_contact_counts(*n48)
        rho = [cnt[ax + sd] * l * l / area for sd in "-+"]
        ck = rel[ia][ia]["value"]
        extra = ck * (1 / rho[0] + 1 / rho[1]) - 2 * (RADIUS - OVERLAP) / l
        md.append(f"| {ax} | {rho[0]:.3f}, {rho[1]:.3f} | {ck:.4f} | {extra:.2f} |")
    md.append("")
    mdev = {ax: wall_series_model(*SIZES[-1], ax, rel[AXES.index(ax)][AXES.index(ax)]["value"]) for ax in AXES}
    morder = sorted(AXES, key=lambda ax: mdev[ax])
    common = [n for n, _, _ in SIZES if all(any(r["n"] == n for r in rows.get(ax, [])) for ax in AXES)]
    if common:
        dd = {ax: next(r["dev"] for r in rows[ax] if r["n"] == common[-1]) for ax in AXES}
        dorder = sorted(AXES, key=lambda ax: dd[ax])
        verdict = (f"the model orders the deficits as the runs do ({', '.join(morder)} from the largest, n = {common[-1]})"
                   if morder == dorder else f"the model orders the deficits {', '.join(morder)}, the runs {', '.join(dorder)} "
                   f"(n = {common[-1]})")
    else:
        verdict = f"the model orders the deficits {', '.join(morder)} from the largest"
    md.append("The z walls hold every sphere of a layer, the x walls half the rows, the y walls the A layers only; with "
              f"the lengths L_x = n l, L_y ~ 0.87 n l, L_z ~ 0.82 n l {verdict}. The "
              "static solve with stiff walls (k_w = 1e3 k) takes the wall contacts' compliance out; the rest is the load "
              "spreading from the contacts into the lattice and the lattice cut by the side walls:\n")
    md.append("| axis | N | DEM dev | static | series model, k_w = k | static, stiff walls | series model, stiff walls | static - model (k_w = k) |")
    md.append("|---|---|---|---|---|---|---|---|")
    fmt = lambda v: f"{100 * v:+.2f} %"
    for r in allrows:
        st = static.get((r["axis"], r["n"], 1.0))
        sw = static.get((r["axis"], r["n"], STIFF_WALL))
        ia = AXES.index(r["axis"])
        m1 = wall_series_model(r["n"], r["p"], r["q"], r["axis"], rel[ia][ia]["value"])
        m2 = wall_series_model(r["n"], r["p"], r["q"], r["axis"], rel[ia][ia]["value"], STIFF_WALL)
        md.append(f"| {r['axis']} | {r['N']} | {fmt(r['dev'])} | {fmt(st['dev']) if st else '-'} | {fmt(m1)} | "
                  f"{fmt(sw['dev']) if sw else '-'} | {fmt(m2)} | {fmt(st['dev'] - m1) if st else '-'} |")
    md.append("")
    # how far one machine goes
    bps = big["bytes_per_sphere"]
    cpus = [r for r in allrows if r["N"] == big["N"]]
    md.append("## How far grainproof's own engine goes on one machine\n")
    md.append(f"Measured here (the biggest packing, N = {big['N']}, {len(cpus)} runs: "
              + ", ".join(f"{r['axis']} {r['cpu_s']:.0f} s CPU / {r['wall_s']:.0f} s wall at load {r['load']:.1f}-{r['load_after']:.1f}" for r in cpus)
              + f"): {min(r['pss_cpu'] for r in cpus):.2e}-{max(r['pss_cpu'] for r in cpus):.2e} particle-steps per CPU second on one core "
              f"(wall-clock rates {min(r['pss'] for r in cpus):.2e}-{max(r['pss'] for r in cpus):.2e}: the load from other work on this "
              f"2-core machine gave the process a fraction of a core), {bps:.0f} bytes per sphere "
              f"at peak (RSS {big['rss_mb']:.0f} MB, with the series of the summary). The bench (bench/README.md) gives 11-17e6 "
              "particle-steps/s for N = 1e3 ... 6.4e4 on a quieter machine, 322 MB for N = 1e6.\n")
    timed = sorted((v for k, v in static.items() if k[2] == 1.0 and "size_cpu_s" in v and k[0] == "x"), key=lambda v: v["N"])
    if timed:
        t = timed[-1]
        dem_h = dem_hours(t["N"], big)
        smaller = ", ".join(f"N = {v['N']}: {v['size_cpu_s']:.1f} s" for v in timed[:-1])
        md.append(f"The quasi-static modulus alone needs no time steps: the static solve of the same network (SciPy, "
                  f"conjugate gradients, one core) took {t['size_cpu_s']:.0f} s CPU for N = {t['N']} and all three axes "
                  f"({smaller}), where the DEM study "
                  f"would take ~{dem_h:.1f} h of one core per axis. It is what to run when only C_aa of a packing is "
                  "wanted; the DEM is needed for everything the static solve assumes away (inertia, damping, opening "
                  "contacts, friction).\n")
    md.append("Extrapolation for this study at the best measured CPU rate (the loading half period must stay ~17 elastic "
              "round trips, so the number of steps grows as n, i.e. N^(1/3), and the cost as N^(4/3)), per axis:\n")
    md.append("| N | steps (relax + load, scaled with n) | particle-steps | one core at the measured CPU rate | memory |")
    md.append("|---|---|---|---|---|")
    for N in [1e5, 1e6, 1e7, 1e8]:
        steps = big["steps"] * (N / big["N"]) ** (1 / 3)
        md.append(f"| {N:.0e} | {steps:.2e} | {N * steps:.1e} | {dem_hours(N, big):.2f} h | {N * bps / 1e9:.2f} GB |")
    md.append("")
    md.append("When to switch to LAMMPS under MPI: grainproof is single-threaded; per core it is 3.3-4.1x faster than serial "
              "LAMMPS gran/hooke on a quiet machine (bench/README.md) and 2.5x at load 4-5 (reports/lammps-crosscheck.md, "
              "same deck). LAMMPS' spatial decomposition typically scales close to linearly while every rank keeps >= ~1e4 "
              "spheres (not measured here: this machine has 2 cores, both busy: 2 MPI ranks ran 1.8x slower than one at load 3-5, 28x at load 15), "
              "so with P cores it overtakes grainproof at P >~ 4 for N >~ 4e4. On this 2-core machine grainproof is the "
              f"faster engine for every size; the 1e5 study costs minutes of one core per axis ({sum(r['cpu_s'] for r in allrows) / 60:.0f} "
              f"min CPU for all {len(allrows)} runs here). Switch when a run would take more than about a day on one core "
              "(here: N >~ 5e6 for this quasi-static study) or needs more memory than one machine has (N >~ 1e8 at "
              f"{bps:.0f} B/sphere), with `grainproof export lammps` and `grainproof import lammps` for the round trip.\n")
    out.mkdir(parents=True, exist_ok=True)
    (out / "scale-walls.md").write_text("\n".join(md) + "\n")
    # LaTeX
    tex = [r"\documentclass{article}", r"\usepackage[margin=2cm]{geometry}", r"\begin{document}",
           r"\section*{Scale study: $C_{11}$, $C_{22}$, $C_{33}$ of wall packings from stress--strain slopes (sec.~5.2.4)}",
           "Thesis wall HCP (eqs.~131--141, Table~13 material), relaxed 7.5~ms with background damping "
           r"$\gamma_b = 2.05\times10^{-2}$~kg/s, compressed along axis $a = x, y, z$ by moving its $+$ wall by eq.~119 "
           f"(amplitude {AMPLITUDE}~m, period {PERIOD}~s); $C_{{aa}}$ is the least-squares slope of $\\sigma_{{aa}}$ (eq.~11) "
           r"against $\varepsilon_{aa} = \Delta L_a/L_a$. Reference: the relaxed tangent $C_{11} = C_{22} = " + f"{rel[0][0]['value']:.6f}"
           + r"\,k/l$, $C_{33} = " + f"{rel[2][2]['value']:.6f}" + r"\,k/l$ (affine, eq.~79: $C_{11} = " + f"{aff[0][0]['value']:.6f}"
           + r"\,k/l$, $C_{33} = " + f"{aff[2][2]['value']:.6f}" + r"\,k/l$).", "",
           r"\noindent{\small\begin{tabular}{crrrrrrrrr}", r"axis & $N$ & $C_{aa}l/k$ & std.\ err. & vs.\ theory & static $C_{aa}l/k$ & steps & CPU (s) & "
           r"part.-steps/CPU s & B/sphere \\ \hline"]
    for r in allrows:
        st = static.get((r["axis"], r["n"], 1.0))
        stc = f"{st['caa_kl']:.5f}" if st else "--"
        tex.append(f"${r['axis']}$ & {r['N']} & {r['caa_kl']:.5f} & {r['se_kl']:.1e} & {100 * r['dev']:+.2f}\\% & {stc} & "
                   f"{r['steps']} & {r['cpu_s']:.0f} & {r['pss_cpu']:.2e} & {r['bytes_per_sphere']:.0f} \\\\")
    tex += [r"\end{tabular}}", ""]
    agree = [abs(r["caa_kl"] / static[(r["axis"], r["n"], 1.0)]["caa_kl"] - 1) for r in allrows if (r["axis"], r["n"], 1.0) in static]
    if agree:
        line = (f"The DEM slopes equal the quasi-static response of the same contact network (a linear solve, column "
                f"static) to {max(agree):.1e}: the deficit is the walls'.")
        common = [n for n, _, _ in SIZES if all(any(r["n"] == n for r in rows.get(ax, [])) for ax in AXES)]
        dev = {(r["axis"], r["n"]): r["dev"] for r in allrows}
        if common and all(dev[("y", n)] < dev[("x", n)] < dev[("z", n)] for n in common):
            line += (" The $z$ walls hold every sphere of a layer, the $x$ walls half the rows, the $y$ walls the A layers "
                     "only (eqs.~131--141), which orders the deficits $y > x > z$ at every size.")
        tex += [line, ""]
    fit_lines = []
    for ax in axes:
        f = fits[ax]
        if "two" in f:
            ln = f"${ax}$: two biggest $\\mathrm{{dev}} = {f['two'][0]:+.4f} {f['two'][1]:+.3f}/n$"
            if "three" in f:
                ln += f", three biggest ${f['three'][0]:+.4f} {f['three'][1]:+.3f}/n {f['three'][2]:+.2f}/n^2$"
            fit_lines.append(ln + ".")
    if fit_lines:
        tex += ["Size fits ($n$ spheres a row): " + " ".join(fit_lines), ""]
    tex += ["See scale-walls.md for the quasi-static check, why the axes differ, the extrapolation and when to switch to "
            "LAMMPS under MPI.", r"\end{document}"]
    (out / "scale-walls.tex").write_text("\n".join(tex) + "\n")
    print("wrote", out / "scale-walls.md", out / "scale-walls.tex")



# ---------------------------------------------------------------------------------------------------------------
# The quasi-static limit of the same contact network: the linear response of the wall HCP of eqs. 131-141 to a
# displacement u of one + wall, solved directly (no equations of motion). An independent check of the DEM slopes
# (built from the thesis equations here, not from the engine's packing) and the tool that splits the deficit of an
# axis into its causes (wall-contact stiffness, edges). NumPy/SciPy are imported only here.

def wall_hcp_positions(n, p, q):
    """Sphere centres of the wall HCP (m) and the far wall positions, eqs. 131-140."""
    import numpy as np
    l = BRANCH
    h = math.sqrt(3) / 2 * l           # row spacing
    s = math.sqrt(2 / 3) * l           # layer spacing
    e = RADIUS - OVERLAP               # a - delta: a sphere touching a wall
    pts = []
    for k in range(1, q + 1):
        zA = 2 * (k - 1) * s + e                                   # eq. 136
        zB = zA + s                                                # eq. 137
        for j in range(1, p + 1):
            yo = 2 * (j - 1) * h + e                               # eq. 133
            pts += [((i - 1) * l + e, yo, zA) for i in range(1, n + 1)]            # eq. 131: odd A rows, n spheres
            pts += [((i - 1) * l + l / 2 + e, yo + h, zA) for i in range(1, n)]    # eqs. 132, 134: even A rows, n - 1
            # (eq. 132 is printed with (n - 1) where (i - 1) is meant: as printed every sphere of the row has the same x)
        for j in range(1, p):
            yo = 2 * (j - 1) * h + l / (2 * math.sqrt(3)) + e        # B layers shifted l/(2 sqrt3) in y, one row less
            pts += [((i - 1) * l + l / 2 + e, yo, zB) for i in range(1, n)]        # odd B rows: n - 1 (reversed)
            pts += [((i - 1) * l + e, yo + h, zB) for i in range(1, n + 1)]        # even B rows: n
        yl = 2 * (p - 1) * h + l / (2 * math.sqrt(3)) + e                          # eq. 135: the last B row (odd)
        pts += [((i - 1) * l + l / 2 + e, yl, zB) for i in range(1, n)]
    far = wall_lengths(n, p, q)                                    # eqs. 138-140
    x = np.array(pts)
    if len(x) != n_spheres(n, p, q):
        raise RuntimeError(f"wall HCP n={n} p={p} q={q}: {len(x)} spheres, eq. 141 says {n_spheres(n, p, q)}")
    return x, far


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


def static_caa(n, p, q, axes=AXES, wall_k=K):
    """C_aa l/k of the wall packing in the quasi-static limit, for each axis a: move the a+ wall inward by u, all other
    walls fixed, solve K U = F, and take sigma_aa = -dF/A_a (the force on the moved wall over its area) against
    eps_aa = -u/L_a. In static equilibrium the eq. 11 average over all contacts, wall contacts included, equals that
    wall traction, so this is the quantity the DEM slope measures."""
    import numpy as np
    x, far = wall_hcp_positions(n, p, q)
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


STATIC_SIZES = SIZES + [(64, 32, 32)]   # N = 258,048: a size beyond the DEM runs, cheap for a linear solve
STIFF_WALL = 1e3                        # k_w / k: walls that do not yield, to split off the wall-contact compliance


def cmd_static(a):
    work = Path(a.work)
    res = []
    for sizes, kw in ((STATIC_SIZES, K), (SIZES, STIFF_WALL * K)):
        for n, p, q in sizes:
            t0, c0 = time.time(), time.process_time()
            rs = static_caa(n, p, q, wall_k=kw)
            wall, cpu = time.time() - t0, time.process_time() - c0
            for r in rs:                      # the three axes share the assembly: the cost is per size
                r.update({"size_wall_s": wall, "size_cpu_s": cpu})
            res += rs
            print(f"static n = {n}, k_w/k = {kw / K:g}: {wall:.0f} s wall, {cpu:.0f} s CPU", flush=True)
    (work / "static.json").write_text(json.dumps(res, indent=1) + "\n")
    print("wrote", work / "static.json")


def cmd_check(a):
    """Self-test of the axis handling and the static network (seconds). Exit 1 with the failed checks listed, 77 (ctest:
    skipped) without NumPy/SciPy."""
    import importlib.util
    import tempfile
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

    # 1. the scenes differ between the axes only in the description and the [[load]] boundary
    base = scene_text(10, 5, 5, "x").splitlines()
    for axis in AXES:
        t = scene_text(10, 5, 5, axis).splitlines()
        diff = [(u, v) for u, v in zip(base, t) if u != v]
        expect(len(t) == len(base) and f'boundary = "{axis}+"' in t and all(u.startswith("description") or u.startswith("boundary")
               for u, _ in diff), f"scene for axis {axis}: moves the {axis}+ wall, otherwise the x scene")
    try:
        scene_text(10, 5, 5, "w")
        expect(False, "axis = 'w' is refused")
    except ValueError as e:
        expect("axis" in str(e) and "'w'" in str(e) and "x, y, z" in str(e), f"axis = 'w' is refused: {e}")
    # 2. analyse takes box[i] and stress[i][i] of its axis: a synthetic run where every axis has its own slope.
    #    Exact linear data: the least-squares slope is exact up to rounding (1e-9 relative leaves 1e5 ulps of room).
    slopes = {"x": -3.0e7, "y": -5.0e7, "z": -7.0e7}    # per axis; the loaded axis decides which one the fit must see
    with tempfile.TemporaryDirectory() as tmp:
        for axis in AXES:
            i = AXES.index(axis)
            d = Path(tmp) / axis
            d.mkdir()
            L0 = [0.02, 0.018, 0.017]
            ts, boxes, stresses = [], [], []
            for m in range(SAMPLES + 1):
                eps = -1e-4 * m / SAMPLES
                L = [L0[j] * (1 + (eps if j == i else 0.0)) for j in range(3)]
                # every diagonal entry follows its own axis' slope with the strain of the loaded axis: a wrong index finds a wrong slope
                st = [[(slopes[AXES[j]] * eps - 4e4 if j == k else 0.0) for k in range(3)] for j in range(3)]
                ts.append(RELAX + m * EVERY)
                boxes.append({"low": [0.0, 0.0, 0.0], "high": L})
                stresses.append(st)
            summary = {"N": 900, "steps": 1000, "relaxed_at": RELAX, "volume": 6e-6, "volume_fraction": 0.64,
                       "series": {"time": ts, "box": boxes, "stress": stresses, "kinetic_energy": [0.0] * len(ts)}}
            (d / "summary.json").write_text(json.dumps(summary))
            (d / "timing.json").write_text(json.dumps({"wall_s": 1.0, "cpu_s": 1.0, "max_rss_kb": 1000, "load_before": [0, 0, 0],
                                                       "load_after": [0, 0, 0], "n": 10, "p": 5, "q": 5, "axis": axis}))
            r = analyse(d, axis, 1.0)
            expect(abs(r["caa"] / slopes[axis] - 1) < 1e-9 and abs(r["L"] - L0[i]) < 1e-15,
                   f"analyse, axis {axis}: slope {r['caa']:.6e} (expected {slopes[axis]:.6e}), L_a {r['L']} (expected {L0[i]})")
    # 3. the static network built from the coordinates (eqs. 131-140) against the counts of wall_contact_counts (eq. 141's
    #    bookkeeping of rows and layers) and the wall positions of eqs. 138-140.
    for n, p, q in [(10, 5, 5), (7, 4, 3)]:
        x, far = wall_hcp_positions(n, p, q)
        _, walls, counts = stiffness(x, far)
        want = wall_contact_counts(n, p, q)
        got = {w: counts[w] for w in want}
        expect(got == want and len(x) == n_spheres(n, p, q), f"wall HCP n={n} p={p} q={q}: wall contacts {got} (eqs. 131-141: {want})")

    #    The walls of eqs. 138-140 against the engine's box in the kept runs (the walls rest during the relaxation; 1e-12
    #    relative: both are a few double operations on the same numbers, the orders may differ).
    kept = Path(__file__).resolve().parent / "data" / "scale-walls"
    for n, p, q in SIZES:
        for axis in AXES:
            d = kept / run_name(n, p, q, axis)
            if (d / "summary.json").exists():
                box = json.loads((d / "summary.json").read_text())["series"]["box"][0]
                L = [hi - lo for hi, lo in zip(box["high"], box["low"])]
                expect(all(abs(u / v - 1) < 1e-12 for u, v in zip(L, wall_lengths(n, p, q))),
                       f"{d.name}: engine box {L} against eqs. 138-140 {list(wall_lengths(n, p, q))}")
    # 4. the DEM slopes of the kept N = 900 runs against the static solve of the same network. Tolerance 3e-3: the
    #    static solve is linearised about the lattice overlaps delta (the relaxed ones reach 2 delta: O(delta/l) = 5e-4
    #    times a few), the finite amplitude adds O(u/L_a) = 5e-4, the inertia <= 7e-4; the axes differ by 10-25 %.
    th = json.loads((Path(__file__).resolve().parent / "theory.json").read_text())["emt_prestressed"]["stress_strain_relaxed_voigt"]
    st = {r["axis"]: r for r in static_caa(10, 5, 5)}
    for axis in AXES:
        d = kept / run_name(10, 5, 5, axis)
        if not (d / "timing.json").exists():
            expect(False, f"kept run {d} exists")
            continue
        r = analyse(d, axis, th[AXES.index(axis)][AXES.index(axis)]["value"])
        rel = r["caa_kl"] / st[axis]["caa_kl"] - 1
        expect(abs(rel) < 3e-3, f"N = 900, axis {axis}: DEM {r['caa_kl']:.5f} k/l against static {st[axis]['caa_kl']:.5f} k/l ({rel:+.1e})")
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
    w = sp.add_parser("write")
    w.add_argument("--work", required=True)
    w.add_argument("--out", default=str(Path(__file__).resolve().parent))
    st = sp.add_parser("static")
    st.add_argument("--work", required=True)
    sp.add_parser("check")
    a = ap.parse_args()
    {"run": cmd_run, "write": cmd_write, "static": cmd_static, "check": cmd_check}[a.cmd](a)


if __name__ == "__main__":
    main()
