#!/usr/bin/python3
"""Scale study of sec. 5.2.4: the EMT column C11 from the stress-strain slope of wall packings of 900 ... 1e5 spheres.

    reports/scale_walls.py run   --grainproof BUILD/grainproof --work DIR      # the runs (minutes; use nohup)
    reports/scale_walls.py write --work DIR [--out reports]                   # reports/scale-walls.{md,tex}
The runs of 2026-12-13 (scene, summary.json with the series, timing.json per size) are kept in
reports/data/scale-walls: `reports/scale_walls.py write --work reports/data/scale-walls` regenerates the report.

Every packing is the thesis wall HCP (eqs. 131-141, N = (4np - 2p - n) q, Table 13 material), relaxed and then
compressed along x by eq. 119. The same scene for every size (only n, p, q change), so the sizes differ in
nothing but N. Standard library only (json, subprocess); /usr/bin/time -v gives the peak memory.

Why these parameters (the biggest packing, n = 48, decides):
  * quasi-static: L_x = n l = 0.103 m; longitudinal wave speed c = sqrt(C11 / (rho phi)) = 232 m/s with the relaxed
    C11 = 1.708 k/l (theory emt_prestressed) and phi = 0.74: an elastic round trip 2 L_x / c = 0.89 ms. The loading
    half period is 15 ms = 17 round trips; the inertial correction of the volume-averaged stress is
    ~ (omega L/c)^2 / 12 = (2 pi 0.44 ms / 30 ms)^2 / 12 = 7e-4 relative.
  * relaxation: the thesis relaxes with the contact dashpot only (W_900: 0.16 s, 3.6e5 steps); the slow modes of a
    1e5 packing would need far longer. A background damping gamma_b = 2.05e-2 kg/s (beta = gamma_b/m = 2000/s)
    takes every mode's energy down by exp(-beta t) = exp(-15) in the 7.5 ms relaxation (the lowest mode,
    pi c / L = 7100 rad/s > beta/2, stays underdamped). It stays on during the loading: its force -gamma_b v is
    proportional to the wall velocity, i.e. to sin(theta) with theta = 2 pi t / T, and the strain is
    (1 - cos theta)/2; sampled uniformly in theta over the half period, sin(theta) is symmetric about the mean
    strain, so it adds nothing to the least-squares slope (it only widens the residual).
  * cost: dt = t_c/50 = 4.5e-7 s; 7.5 ms + 16 ms = 5.2e4 steps; 1.08e5 spheres -> 5.6e9 particle-steps.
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
PERIOD = 0.03          # s, eq. 119
AMPLITUDE = 1e-5       # m, as the thesis (Table 13)
SAMPLES = 40           # output intervals over the half period
EVERY = PERIOD / 2 / SAMPLES
RELAX = 20 * EVERY     # 7.5 ms, a whole number of output intervals
GAMMA_B = 2.05e-2      # kg/s
RADIUS, OVERLAP, K, DENSITY, DASHPOT = 1.07e-3, 1e-6, 1e5, 2000.0, 4e-2


def n_spheres(n, p, q):
    return (4 * n * p - 2 * p - n) * q


def scene_text(n, p, q):
    return f"""description = "scale study (reports/scale_walls.py): wall HCP n = {n}, p = {p}, q = {q} (N = {n_spheres(n, p, q)}), relaxed with background damping, compressed along x by eq. 119"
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
boundary = "x+"
amplitude = {AMPLITUDE}
period = {PERIOD}
[output]
every = {EVERY}
observables = ["energy", "stress", "box"]
"""


def cmd_run(a):
    work = Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    for n, p, q in SIZES:
        name = f"W_{n_spheres(n, p, q)}_x"
        d = work / name
        if (d / "summary.json").exists() and (d / "timing.json").exists():
            print(name, "done already", flush=True)
            continue
        d.mkdir(exist_ok=True)
        (d / "scene.toml").write_text(scene_text(n, p, q))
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
                                                   "load_after": load1, "n": n, "p": p, "q": q}, indent=1))
        print(f"{name}: wall {wall:.1f} s, cpu {cpu:.1f} s, rss {rss / 1024:.1f} MB, load {load0[0]:.1f} -> {load1[0]:.1f}", flush=True)


def fit(x, y):
    m = len(x)
    xm, ym = sum(x) / m, sum(y) / m
    sxx = sum((u - xm) ** 2 for u in x)
    b = sum((u - xm) * (v - ym) for u, v in zip(x, y)) / sxx
    c = ym - b * xm
    ssr = sum((v - c - b * u) ** 2 for u, v in zip(x, y))
    return b, math.sqrt(ssr / (m - 2) / sxx)


def analyse(d, theory_c11):
    s = json.loads((d / "summary.json").read_text())
    tm = json.loads((d / "timing.json").read_text())
    ser = s["series"]
    t0 = s["relaxed_at"]
    xs, ys = [], []
    L0 = None
    for t, box, st in zip(ser["time"], ser["box"], ser["stress"]):
        tau = t - t0
        if tau < -1e-12 or tau > PERIOD / 2 + 1e-9:
            continue
        L = box["high"][0] - box["low"][0]
        if L0 is None:
            L0 = L
        xs.append((L - L0) / L0)   # eps_xx (negative: compression); lateral walls fixed: uniaxial strain
        ys.append(st[0][0])        # sigma_xx, tension positive (eq. 11)
    c11, se = fit(xs, ys)
    l = 2 * RADIUS - OVERLAP
    steps = s["steps"]
    N = s["N"]
    # E_kin at the end of the relaxation against the elastic work of the loading, sigma eps V / 2
    ek_relax = next(e for t, e in zip(ser["time"], ser["kinetic_energy"]) if t >= t0 - 1e-12)
    work = abs(c11 * xs[-1] ** 2 / 2 * s["volume"])
    return {"N": N, "n": tm["n"], "c11": c11, "c11_kl": c11 * l / K, "se_kl": se * l / K, "dev": c11 * l / K / theory_c11 - 1,
            "samples": len(xs), "steps": steps, "wall_s": tm["wall_s"], "cpu_s": tm["cpu_s"], "rss_mb": tm["max_rss_kb"] / 1024,
            "pss": N * steps / tm["wall_s"], "pss_cpu": N * steps / tm["cpu_s"], "bytes_per_sphere": tm["max_rss_kb"] * 1024 / N,
            "load": tm["load_before"][0], "load_after": tm["load_after"][0], "ek_relax": ek_relax, "work": work,
            "sigma0": ys[0], "Lx": L0}


def cmd_write(a):
    work = Path(a.work)
    out = Path(a.out)
    th = json.loads((Path(__file__).resolve().parent / "theory.json").read_text())["emt_prestressed"]
    rel = th["stress_strain_relaxed_voigt"][0][0]
    aff = th["stress_strain_affine_voigt"][0][0]
    rows = []
    for n, p, q in SIZES:
        d = work / f"W_{n_spheres(n, p, q)}_x"
        if (d / "timing.json").exists():
            rows.append(analyse(d, rel["value"]))
    if not rows:
        sys.exit("scale_walls.py write: no finished run under " + str(work))
    big = rows[-1]
    md = []
    md.append("# Scale study: the EMT column C11 of wall packings from stress-strain slopes (sec. 5.2.4)\n")
    md.append("Generated by `reports/scale_walls.py write` from the runs of `reports/scale_walls.py run` "
              "(the scenes, the parameters and why they are quasi-static are in the script's docstring). Thesis "
              "wall HCP (eqs. 131-141, Table 13 material: a = 1.07e-3 m, delta = 1e-6 m, k = 1e5 N/m, gamma0 = 4e-2 kg/s, "
              "rho = 2000 kg/m^3), relaxed for 7.5 ms with background damping gamma_b = 2.05e-2 kg/s, then the x+ wall moved "
              f"inward by eq. 119 (amplitude {AMPLITUDE} m, period {PERIOD} s); C11 = least-squares slope of sigma_xx (eq. 11) "
              f"against eps_xx = dL_x/L_x over the {SAMPLES + 1} outputs of the half period. grainproof double, one core, dt = t_c/50.\n")
    md.append(f"Reference: the relaxed Cauchy tangent of the pre-stressed HCP, C11 = {rel['exact']} k/l = {rel['value']:.6f} k/l "
              f"(theory emt_prestressed/stress_strain_relaxed_voigt, with the internal shift of the B layers); the affine "
              f"value (eq. 79, what the thesis compares with) is {aff['value']:.6f} k/l.\n")
    md.append("| N | n p q | L_x (m) | C11 l/k | std. err. | vs relaxed theory | E_kin after relax (J) | loading work (J) | steps | wall (s) | CPU (s) | particle-steps/s (wall) | particle-steps/s (CPU) | peak RSS (MB) | bytes/sphere | load avg |")
    md.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        md.append(f"| {r['N']} | {r['n']} {r['n'] // 2} {r['n'] // 2} | {r['Lx']:.4f} | {r['c11_kl']:.5f} | {r['se_kl']:.1e} | {100 * r['dev']:+.2f} % | "
                  f"{r['ek_relax']:.1e} | {r['work']:.1e} | {r['steps']} | {r['wall_s']:.0f} | {r['cpu_s']:.0f} | {r['pss']:.2e} | {r['pss_cpu']:.2e} | "
                  f"{r['rss_mb']:.0f} | {r['bytes_per_sphere']:.0f} | {r['load']:.1f} |")
    md.append("")
    # the deviation against 1/n: a wall layer of fixed thickness gives dev ~ A/n (+ C/n^2 from the edges)
    md.append("The deviation is the walls': half of the rows along x end half a spacing short of a wall (eqs. 131-141), "
              "so the layers next to the walls carry the load through fewer contacts and relax away from the lattice "
              "(Fig. 30's 23.5 % energy drop); their weight falls as 1/n.\n")
    if len(rows) >= 2:
        r1, r2 = rows[-2], rows[-1]
        A = (r2["dev"] - r1["dev"]) / (1 / r2["n"] - 1 / r1["n"])
        B = r2["dev"] - A / r2["n"]
        md.append(f"Size dependence: the two biggest packings fit dev = {B:+.4f} {A:+.3f}/n (n spheres a row).")
    if len(rows) >= 3:
        # least squares dev = B + A/n + C/n^2 over the three biggest (exactly determined with three)
        pts = rows[-3:]
        M = [[1.0, 1.0 / r["n"], 1.0 / r["n"] ** 2] for r in pts]
        y = [r["dev"] for r in pts]
        det = lambda m: (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                         + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
        D = det(M)
        sol = []
        for c in range(3):
            Mc = [row[:] for row in M]
            for i in range(3):
                Mc[i][c] = y[i]
            sol.append(det(Mc) / D)
        md[-1] += (f" The three biggest fit dev = {sol[0]:+.4f} {sol[1]:+.3f}/n {sol[2]:+.2f}/n^2 exactly; at n -> infinity "
                  f"{100 * sol[0]:+.1f} % (two-point 1/n: {100 * B:+.1f} %). By the two-point law a packing of "
                  f"50,000 spheres (n ~ 37, the thesis' wish) would still be {100 * (B + A / 37):+.0f} % off. Whether "
                  "the limit is the theory itself or a few tenths of a percent below it needs n >~ 100 (N ~ 1e6: two hours "
                  "of one core, table below).\n")
    else:
        md.append("")
    # how far one machine goes
    pss = big["pss_cpu"]
    bps = big["bytes_per_sphere"]
    md.append("## How far grainproof's own engine goes on one machine\n")
    md.append(f"Measured here (the biggest run, N = {big['N']}): {pss:.2e} particle-steps per CPU second on one core "
              f"({big['pss']:.2e} per wall-clock second: load average {big['load']:.1f}-{big['load_after']:.1f} from other work on this "
              f"2-core machine, so the process got a fraction of a core), {bps:.0f} bytes per sphere "
              f"at peak (RSS {big['rss_mb']:.0f} MB, with the series of the summary). The bench (bench/README.md) gives 11-17e6 "
              "particle-steps/s for N = 1e3 ... 6.4e4 on a quieter machine, 322 MB for N = 1e6.\n")
    md.append("Extrapolation for this study (the loading half period must stay ~17 elastic round trips, so the number of "
              "steps grows as n, i.e. N^(1/3), and the cost as N^(4/3)):\n")
    md.append("| N | steps (relax + load, scaled with n) | particle-steps | one core at the measured CPU rate | memory |")
    md.append("|---|---|---|---|---|")
    for N in [1e5, 1e6, 1e7, 1e8]:
        steps = big["steps"] * (N / big["N"]) ** (1 / 3)
        ps = N * steps
        t = ps / pss
        md.append(f"| {N:.0e} | {steps:.2e} | {ps:.1e} | {t / 3600:.2f} h | {N * bps / 1e9:.2f} GB |")
    md.append("")
    md.append("When to switch to LAMMPS under MPI: grainproof is single-threaded; per core it is 3.3-4.1x faster than serial "
              "LAMMPS gran/hooke on a quiet machine (bench/README.md) and 2.5x at load 4-5 (reports/lammps-crosscheck.md, "
              "same deck). LAMMPS' spatial decomposition typically scales close to linearly while every rank keeps >= ~1e4 "
              "spheres (not measured here: this machine has 2 cores, both busy: 2 MPI ranks ran 1.8x slower than one at load 3-5, 28x at load 15), "
              "so with P cores it overtakes grainproof at P >~ 4 for N >~ 4e4. On this 2-core machine grainproof is the "
              "faster engine for every size; the 1e5 study costs minutes of one core. Switch when a run would take more "
              "than about a day on one core "
              "(here: N >~ 5e6 for this quasi-static study) or needs more memory than one machine has (N >~ 1e8 at "
              f"{bps:.0f} B/sphere), with `grainproof export lammps` and `grainproof import lammps` for the round trip.\n")
    out.mkdir(parents=True, exist_ok=True)
    (out / "scale-walls.md").write_text("\n".join(md) + "\n")
    # LaTeX
    tex = [r"\documentclass{article}", r"\usepackage[margin=2cm]{geometry}", r"\begin{document}",
           r"\section*{Scale study: $C_{11}$ of wall packings from stress--strain slopes (sec.~5.2.4)}",
           "Thesis wall HCP (eqs.~131--141, Table~13 material), relaxed 7.5~ms with background damping "
           r"$\gamma_b = 2.05\times10^{-2}$~kg/s, compressed along $x$ by eq.~119 "
           f"(amplitude {AMPLITUDE}~m, period {PERIOD}~s); $C_{{11}}$ is the least-squares slope of $\\sigma_{{xx}}$ (eq.~11) "
           r"against $\varepsilon_{xx}$. Reference: the relaxed tangent $C_{11} = " + f"{rel['value']:.6f}" + r"\,k/l$ "
           r"(affine, eq.~79: $" + f"{aff['value']:.6f}" + r"\,k/l$).", "",
           r"\begin{tabular}{rrrrrrrr}", r"$N$ & $C_{11}l/k$ & std.\ err. & vs.\ theory & steps & wall (s) & part.-steps/s & B/sphere \\ \hline"]
    for r in rows:
        tex.append(f"{r['N']} & {r['c11_kl']:.5f} & {r['se_kl']:.1e} & {100 * r['dev']:+.2f}\\% & {r['steps']} & {r['wall_s']:.0f} & "
                   f"{r['pss']:.2e} & {r['bytes_per_sphere']:.0f} \\\\")
    tex += [r"\end{tabular}", "", "See scale-walls.md for the extrapolation and when to switch to LAMMPS under MPI.", r"\end{document}"]
    (out / "scale-walls.tex").write_text("\n".join(tex) + "\n")
    print("wrote", out / "scale-walls.md", out / "scale-walls.tex")


def main():
    ap = argparse.ArgumentParser()
    sp = ap.add_subparsers(dest="cmd", required=True)
    r = sp.add_parser("run")
    r.add_argument("--grainproof", required=True)
    r.add_argument("--work", required=True)
    w = sp.add_parser("write")
    w.add_argument("--work", required=True)
    w.add_argument("--out", default=str(Path(__file__).resolve().parent))
    a = ap.parse_args()
    cmd_run(a) if a.cmd == "run" else cmd_write(a)


if __name__ == "__main__":
    main()
