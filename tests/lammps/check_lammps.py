"""LAMMPS round trip (tests/lammps/CMakeLists.txt): export a scene with `grainproof export lammps`, run it with
`mpirun -np 2 lmp`, import the dump and compare with grainproof's own run and the exact theory.
Standard library only. Exit 77 (ctest: skipped) with the reason when lmp or mpirun is missing.

  check_lammps.py pair  --grainproof G --work W --scenes DIR      # one pair and one wall contact against k delta + gamma0 d(delta)/dt
  check_lammps.py round --grainproof G --work W --scene S --theory reports/theory.json [--np 2] [--report JSON]
  check_lammps.py walls --grainproof G --work W --scene S [--set section.key=value ...] [--np 2] [--report JSON]
                                                               # a wall compression: walls, stress, strains
  check_lammps.py particles --grainproof G --work W [--count 400] [--boundary periodic|walls] [--np 2] [--report JSON]
                                                               # a random polydisperse packing, undamped, 1000 steps
  check_lammps.py lattice2d --grainproof G --work W --scene S [--set section.key=value ...] [--np 1]
                                                               # a static 2D lattice: LAMMPS' E_pot and masses = grainproof's
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

failures = []


def check(cond, what):
    print(("ok:   " if cond else "FAIL: ") + what, flush=True)
    if not cond:
        failures.append(what)


def run(cmd, cwd=None, env=None):
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, cwd=cwd, env=env)
    if p.returncode != 0:
        print(f"command failed ({p.returncode}): {' '.join(map(str, cmd))}\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
        sys.exit(1)
    return p


def need_lammps(np_):
    lmp = shutil.which(os.environ.get("LMP", "lmp"))
    if not lmp:
        print("SKIP: lmp not found (Debian: apt-get install lammps; script/bootstrap does it with GRAINPROOF_WITH_LAMMPS=1)")
        sys.exit(77)
    if np_ > 1 and not shutil.which("mpirun"):
        print("SKIP: mpirun not found (Debian: apt-get install openmpi-bin; script/bootstrap with GRAINPROOF_WITH_LAMMPS=1)")
        sys.exit(77)
    return lmp


def mpi_cmd(lmp, np_, deck):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    if np_ <= 1:
        return [lmp, "-in", deck, "-log", "log.lammps"], env
    cmd = ["mpirun", "-np", str(np_), "--oversubscribe"]
    if os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return cmd + [lmp, "-in", deck, "-log", "log.lammps"], env


def read_dump(path):
    """The last snapshot of a dump custom file: {column: [values by id]}."""
    lines = Path(path).read_text().split("\n")
    k = max(i for i, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP"))
    n = int(lines[k + 3])
    cols = lines[k + 8].split()[2:]
    rows = sorted((list(map(float, l.split())) for l in lines[k + 9:k + 9 + n]), key=lambda r: r[cols.index("id")])
    return {c: [r[i] for r in rows] for i, c in enumerate(cols)}


# ---------------------------------------------------------------------------------------------------- pair
def cmd_pair(a):
    lmp = need_lammps(1)
    work = Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    # The mapping under test is the exporter's: take its pair_style and fix wall/gran lines from real scenes.
    run([a.grainproof, "export", "lammps", Path(a.scenes) / "table23" / "P_1000_x.toml", "--out", work / "P", "-q"])
    run([a.grainproof, "export", "lammps", Path(a.scenes) / "table23" / "W_900_x.toml", "--out", work / "W", "-q"])
    deck_p = (work / "P" / "in.grainproof").read_text()
    deck_w = (work / "W" / "in.grainproof").read_text()
    pair_line = next(l for l in deck_p.splitlines() if l.startswith("pair_style"))
    wall_line = next(l for l in deck_w.splitlines() if l.startswith("fix wall_y"))
    # the scene's material (Table 15): k = 1e5 N/m, gamma0 = 4e-2 kg/s, a = 1.07e-3 m, rho = 2000 kg/m^3
    k, g0, a, rho = 1e5, 4e-2, 1.07e-3, 2000.0
    m = rho * 4 / 3 * math.pi * a ** 3
    # two spheres along a general direction, overlapping by delta and approaching with rate ddot
    nvec = [0.48, -0.6, 0.64]  # unit: 0.2304 + 0.36 + 0.4096 = 1
    delta, ddot = 1e-6, 3e-3
    c = [0.05, 0.05, 0.05]
    r = 2 * a - delta
    x1 = [c[i] - r / 2 * nvec[i] for i in range(3)]
    x2 = [c[i] + r / 2 * nvec[i] for i in range(3)]
    v1 = [ddot / 2 * nvec[i] for i in range(3)]   # towards 2: d(delta)/dt = (v1 - v2).n = ddot
    v2 = [-ddot / 2 * nvec[i] for i in range(3)]
    # one sphere below the y- wall of W_900 (the wall line names its position) at overlap delta, moving into it
    ywall = float(re.search(r"yplane (\S+) ", wall_line).group(1))
    x3 = [0.01, ywall + a - delta, 0.01]
    v3 = [0.0, -ddot, 0.0]
    data = ["pair check", "", "3 atoms", "1 atom types", "", "-0.1 0.2 xlo xhi", f"{ywall - 0.1} 0.2 ylo yhi", "-0.1 0.2 zlo zhi", "",
            "Atoms # sphere", ""]
    for i, x in enumerate([x1, x2, x3]):
        data.append(f"{i + 1} 1 {2 * a!r} {rho!r} {x[0]!r} {x[1]!r} {x[2]!r}")
    data += ["", "Velocities", ""]
    for i, v in enumerate([v1, v2, v3]):
        data.append(f"{i + 1} {v[0]!r} {v[1]!r} {v[2]!r} 0 0 0")
    (work / "pair.data").write_text("\n".join(data) + "\n")
    deck = ["units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes", "read_data pair.data",
            pair_line, "pair_coeff * *", "neighbor 2e-4 bin", wall_line, "fix nve all nve/sphere", "timestep 1e-9",
            "dump f all custom 1 pair.dump id x y z vx vy vz fx fy fz", "dump_modify f format float %.17g", "run 0"]
    (work / "in.pair").write_text("\n".join(deck) + "\n")
    cmd, env = mpi_cmd(lmp, 1, "in.pair")
    run(cmd, cwd=work, env=env)
    d = read_dump(work / "pair.dump")
    # expected: sphere 1 is pushed along -n by k delta + gamma0 ddot (the pair's m_eff = m/2 cancels in gamma_n m_eff)
    fp = k * delta + g0 * ddot
    f1 = [d["fx"][0], d["fy"][0], d["fz"][0]]
    f2 = [d["fx"][1], d["fy"][1], d["fz"][1]]
    # 1e-9 relative: the overlap is formed by LAMMPS from positions ~5e-2 m written with 17 digits:
    # eps 5e-2 / 1e-6 ~ 1e-11 relative in delta, plus the 1e-16 of the arithmetic; 1e-9 leaves margin.
    tol = 1e-9
    for i in range(3):
        check(abs(f1[i] + fp * nvec[i]) <= tol * fp, f"pair force on sphere 1, component {i}: {f1[i]:.12e} vs -(k delta + gamma0 ddot) n = {-fp * nvec[i]:.12e}")
        check(abs(f1[i] + f2[i]) <= tol * fp, f"pair forces opposite, component {i}")
    # spring alone, no dashpot term: the elastic part is k delta (kn = k, no Hertz factor) -- the velocity part
    # is gamma0 ddot = 1.2e-4 N against k delta = 0.1 N, so a wrong m_eff (m instead of m/2) would be off by 6e-5 N >> tol
    fw = k * delta + g0 * ddot
    check(abs(d["fy"][2] - fw) <= tol * fw, f"wall force {d['fy'][2]:.12e} vs k delta + gamma0 ddot = {fw:.12e} (m_eff = m)")
    check(abs(d["fx"][2]) <= 1e-15 and abs(d["fz"][2]) <= 1e-15, "wall force normal to the wall (xmu = 0: no friction)")
    return 0


# ---------------------------------------------------------------------------------------------------- round trip
def analyze_json(g, ref, cur, *args):
    return json.loads(run([g, "analyze", "--ref", ref, "--cur", cur, "--json", *args]).stdout)


def slope(x, y):
    n = len(x)
    xm, ym = sum(x) / n, sum(y) / n
    sxx = sum((u - xm) ** 2 for u in x)
    b = sum((u - xm) * (v - ym) for u, v in zip(x, y)) / sxx
    res = [v - ym - b * (u - xm) for u, v in zip(x, y)]
    se = math.sqrt(sum(r * r for r in res) / (n - 2) / sxx)
    return b, se


def engine_series(g, source, count, k_stiff, t_of):
    """Stress (eq. 11, elastic forces k delta: the same formula for both engines) and box strain per snapshot."""
    eps, sig, times = [], [], []
    L0 = None
    for i in range(count):
        out = analyze_json(g, f"{source}:#{i}", f"{source}:#{i}", "--stress", "--stiffness", str(k_stiff))
        L = out["cur"]["box_length"]
        if L0 is None:
            L0 = L
        eps.append(L[0] / L0[0] - 1)
        sig.append(out["stress"])
        times.append(t_of(out, i))
    return times, eps, sig


def cmd_round(a):
    lmp = need_lammps(a.np)
    g = a.grainproof
    work = Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    if a.time_scale != 1.0:
        # the same scene on a shorter clock: period, duration and output interval times time_scale, amplitude
        # kept (the same strain). Still quasi-static for what is checked: the half period stays >= 200 periods of
        # the internal (B-against-A) mode (verify/cases/emt_slopes_P1000_x.toml: 2000 at scale 1), so the shift
        # follows to (1/200)^2 ~ 2.5e-5, and the periodic box is deformed affinely (remap x), exciting no wave.
        text = Path(a.scene).read_text()
        for key in ("duration", "period", "every"):
            text = re.sub(rf"^({key}\s*=\s*)([\d.eE+-]+)", lambda m: f"{m.group(1)}{float(m.group(2)) * a.time_scale!r}", text, flags=re.M)
        scaled = work / "scene.toml"
        scaled.write_text(text)
        a.scene = str(scaled)
    # 1. grainproof's own run
    t0 = time.time()
    load0 = os.getloadavg()[0]
    run([g, "run", a.scene, "--out", work / "own", "-q"])
    own_wall = time.time() - t0
    own = json.loads((work / "own" / "summary.json").read_text())
    # 2. export, LAMMPS under MPI, import
    run([g, "export", "lammps", a.scene, "--out", work / "lmp", "-q"])
    cmd, env = mpi_cmd(lmp, a.np, "in.grainproof")
    t0 = time.time()
    run(cmd, cwd=work / "lmp", env=env)
    lmp_wall = time.time() - t0
    load1 = os.getloadavg()[0]
    log = (work / "lmp" / "log.lammps").read_text()
    loop = sum(float(x) for x in re.findall(r"^Loop time of ([\d.eE+-]+)", log, re.M))
    dump = work / "lmp" / "grainproof.dump"
    run([g, "import", "lammps", dump, "--data", work / "lmp" / "grainproof.data", "--dt", repr(own["dt"]), "--out", work / "imp", "-q"])
    imp = json.loads((work / "imp" / "summary.json").read_text())
    N = own["N"]
    check(imp["N"] == N, f"imported N = {imp['N']} (grainproof {N})")
    n_own = len(own["series"]["time"]) if "series" in own else 0
    # snapshots: grainproof's .data and the imported one hold the same output times
    n_imp = imp["source"]["snapshots"]
    check(n_imp == n_own, f"LAMMPS gave {n_imp} snapshots, grainproof {n_own} (same output times: every = round(every/dt) steps + the final state)")

    th = json.loads(Path(a.theory).read_text())["emt_prestressed"]
    sc = open(a.scene).read()
    kk = float(re.search(r"^stiffness\s*=\s*([\d.eE+-]+)", sc, re.M).group(1))
    rad = float(re.search(r"^radius\s*=\s*([\d.eE+-]+)", sc, re.M).group(1))
    ovl = float(re.search(r"^overlap\s*=\s*([\d.eE+-]+)", sc, re.M).group(1))
    period = float(re.search(r"^period\s*=\s*([\d.eE+-]+)", sc, re.M).group(1))
    l = 2 * rad - ovl
    unit = kk / l
    # 3. the final stress (eq. 11 over all contacts, elastic forces, the same analyze code for both)
    so = analyze_json(g, f"{work / 'own'}:last", f"{work / 'own'}:last", "--stress", "--stiffness", str(kk))["stress"]
    sl = analyze_json(g, f"{work / 'imp'}:last", f"{work / 'imp'}:last", "--stress", "--stiffness", str(kk))["stress"]
    sd = analyze_json(g, f"{dump}:last", f"{dump}:last", "--stress", "--stiffness", str(kk))["stress"]
    check(all(sd[i][j] == sl[i][j] for i in range(3) for j in range(3)), "the dump read directly and the imported run give the same stress")
    # The engines integrate the same discrete map (velocity Verlet, same dt, same spring) and differ only where
    # the dashpot reads the velocity (LAMMPS: half step; ours: predicted v(t+dt)) and where the box moves (LAMMPS
    # at the end of the step, symmetric about the center: a rigid shift). Both act on the dynamic part of the
    # state only, the residual oscillation of the internal B-layer mode, itself (T_opt/T_load)^2 ~ 1e-4 (time
    # scale 1; 2.5e-5 at 0.1) of the static stress; the dashpot force differs by gamma0 dt a/2 against
    # k delta, ~1e-3 of that oscillation: ~1e-7 at most. Measured (2026-12-13, LAMMPS 29Sep2021, quick variant):
    # 1.4e-10 (time scale 1: 9e-14). 1e-8 relative to sigma_xx; a wrong kn, dt or eq. 119 law shows at 1e-3 and more.
    tol_s = 1e-8
    for i in range(3):
        check(abs(sl[i][i] - so[i][i]) <= tol_s * abs(so[0][0]), f"final sigma_{'xyz'[i]}{'xyz'[i]}: LAMMPS {sl[i][i]:.8e} Pa, grainproof {so[i][i]:.8e} Pa "
              f"(rel. diff {abs(sl[i][i] - so[i][i]) / abs(so[0][0]):.2e}, tol {tol_s})")
    # 4. the EMT column from the stress-strain slopes over the loading half period
    dt = own["dt"]
    t_own, e_own, s_own = engine_series(g, work / "own", n_own, kk, lambda o, i: own["series"]["time"][i])
    t_imp, e_imp, s_imp = engine_series(g, work / "imp", n_imp, kk, lambda o, i: t_own[i] if i < len(t_own) else None)
    load = [i for i, t in enumerate(t_own) if t <= period / 2 + 1e-12]
    cols = {}
    rel = th["stress_strain_relaxed_voigt"]
    for name, e, s in (("grainproof", e_own, s_own), ("LAMMPS", e_imp, s_imp)):
        cols[name] = [slope([e[i] for i in load], [s[i][c][c] for i in load]) for c in range(3)]
    for c in range(3):
        ref = rel[c][0]["value"]
        for name in cols:
            b, se = cols[name][c]
            # finite amplitude (strain 4.7e-4 bends the curve by O(strain)) and dynamics ((T_opt/T_load)^2 ~ 1e-4):
            # 2e-3 as verify/cases/emt_slopes_P1000_x.toml
            check(abs(b / unit / ref - 1) <= 2e-3, f"{name} slope C{c + 1}1 = {b / unit:.6f} k/l, relaxed theory {ref:.6f} k/l "
                  f"(rel. {b / unit / ref - 1:+.2e}, tol 2e-3)")
        bo, bl = cols["grainproof"][c][0], cols["LAMMPS"][c][0]
        # the same samples of the same curve: only the dynamics differ, as for the final stress, now during the
        # loading, plus LAMMPS' one-step box lag (strain off by dt/(T/2) ~ 1e-4 relative at mid-loading, the same
        # for every sample up to the sin^2 profile, so the slope sees a fraction of it). Measured 1.3e-7 of C11
        # (time scale 1, 2026-12-13) and 1e-8 (quick variant); 1e-6 of C11.
        check(abs(bl - bo) <= 1e-6 * abs(cols["grainproof"][0][0]), f"slope C{c + 1}1: LAMMPS - grainproof = {(bl - bo) / unit:+.2e} k/l (tol 1e-6 C11)")
    # 5. strains over the whole run (first -> last): Bagi, best-fit, Satake against the imposed box strain
    strains = {}
    for name, src in (("grainproof", work / "own"), ("LAMMPS", work / "imp")):
        out = analyze_json(g, f"{src}:first", f"{src}:last", "--strain", "bagi,bestfit,satake")
        Lr, Lc = out["ref"]["box_length"], out["cur"]["box_length"]
        H = [Lc[i] / Lr[i] - 1 for i in range(3)]
        strains[name] = (H, out["strain"])
        # exact theory: over the whole periodic system Bagi's and Satake's strain are the box gradient exactly
        # (the cell vectors close); the round-off of 17-digit positions ~1e-2 m against displacements ~1e-5 m is
        # ~1e-16 * 1e-2 / 1e-5 = 1e-13 relative: 1e-9 as tests/cli/check_analyze.py. Best-fit sees the non-affine
        # shift of the B layers in the other components; its e_xx is the box strain within 1e-6 relative.
        for sname, tol in (("bagi", 1e-9), ("satake", 1e-9), ("bestfit", 1e-6)):
            e = out["strain"][sname]["gradient"]
            check(abs(e[0][0] - H[0]) <= tol * abs(H[0]), f"{name} {sname} e_xx = {e[0][0]:.12e}, imposed {H[0]:.12e} (tol {tol} rel.)")
    Ho, Hl = strains["grainproof"][0][0], strains["LAMMPS"][0][0]
    # the box lengths: LAMMPS sets lo/hi = start -/+ dL/2, ours L0 - A; the same to round-off of 1e-2 m numbers
    check(abs(Hl - Ho) <= 1e-9 * abs(Ho), f"imposed strain: LAMMPS {Hl:.15e}, grainproof {Ho:.15e}")
    for sname in ("bagi", "satake", "bestfit"):
        eo = strains["grainproof"][1][sname]["gradient"][0][0]
        el = strains["LAMMPS"][1][sname]["gradient"][0][0]
        tol = 1e-9 if sname != "bestfit" else 1e-5
        check(abs(el - eo) <= tol * abs(eo), f"{sname} e_xx: LAMMPS {el:.12e}, grainproof {eo:.12e} (tol {tol} rel.)")
    if a.report:
        rep = {"scene": a.scene, "time_scale": a.time_scale, "N": N, "dt": dt, "steps": own["steps"], "np": a.np, "load_before": load0, "load_after": load1,
               "grainproof": {"wall_s": own_wall, "engine_wall_s": own["wall_seconds"], "stress": so, "slopes_kl": [b / unit for b, _ in cols["grainproof"]],
                              "slopes_se_kl": [se / unit for _, se in cols["grainproof"]],
                              "strain_xx": {s: strains["grainproof"][1][s]["gradient"][0][0] for s in ("bagi", "bestfit", "satake")},
                              "imposed_xx": Ho},
               "lammps": {"wall_s": lmp_wall, "loop_s": loop, "stress": sl, "slopes_kl": [b / unit for b, _ in cols["LAMMPS"]],
                          "slopes_se_kl": [se / unit for _, se in cols["LAMMPS"]],
                          "strain_xx": {s: strains["LAMMPS"][1][s]["gradient"][0][0] for s in ("bagi", "bestfit", "satake")},
                          "imposed_xx": Hl, "version": (re.search(r"LAMMPS \(([^)]*)\)", log) or re.search("(.*)", "?")).group(1)},
               "theory_relaxed_kl": [rel[c][0]["value"] for c in range(3)],
               "theory_affine_kl": [th["stress_strain_affine_voigt"][c][0]["value"] for c in range(3)]}
        Path(a.report).write_text(json.dumps(rep, indent=1))
    return 0


# ---------------------------------------------------------------------------------------------------- walls
def set_scene_keys(text, assignments):
    """The scene text with `key = value` replaced inside [section] / [[section]] for each "section.key=value"."""
    for a in assignments:
        path, value = a.split("=", 1)
        section, key = path.rsplit(".", 1)
        lines, cur, done = text.split("\n"), None, False
        for i, l in enumerate(lines):
            m = re.match(r"^\s*\[\[?([A-Za-z_.]+)\]\]?", l)
            if m:
                cur = m.group(1)
            elif cur == section and re.match(rf"^\s*{re.escape(key)}\s*=", l):
                lines[i] = f"{key} = {value}"
                done = True
        if not done:
            sys.exit(f"--set {a}: no key {key} in section [{section}] of the scene")
        text = "\n".join(lines)
    return text


def data_boxes(path):
    """(time, [xmin ymin zmin xmax ymax zmax]) of every snapshot of a MercuryDPM .data file."""
    lines = Path(path).read_text().split("\n")
    out, k = [], 0
    while k < len(lines) and lines[k].strip():
        h = lines[k].split()
        n = int(h[0])
        out.append((float(h[1]), [float(x) for x in h[2:8]]))
        k += n + 1
    return out


def dump_timesteps(path):
    lines = Path(path).read_text().split("\n")
    return [int(lines[i + 1]) for i, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP")]


def cmd_walls(a):
    lmp = need_lammps(a.np)
    g = a.grainproof
    work = Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    scene = work / "scene.toml"
    scene.write_text(set_scene_keys(Path(a.scene).read_text(), a.set or []))
    # 1. grainproof's own run; 2. export, LAMMPS, import (the wall file found beside the dump)
    t0 = time.time()
    run([g, "run", scene, "--out", work / "own", "-q"])
    own_wall = time.time() - t0
    own = json.loads((work / "own" / "summary.json").read_text())
    run([g, "export", "lammps", scene, "--out", work / "lmp", "-q"])
    cmd, env = mpi_cmd(lmp, a.np, "in.grainproof")
    t0 = time.time()
    run(cmd, cwd=work / "lmp", env=env)
    lmp_wall = time.time() - t0
    log = (work / "lmp" / "log.lammps").read_text()
    dump, wallf = work / "lmp" / "grainproof.dump", work / "lmp" / "grainproof.walls"
    run([g, "import", "lammps", dump, "--data", work / "lmp" / "grainproof.data", "--dt", repr(own["dt"]), "--out", work / "imp", "-q"])
    imp = json.loads((work / "imp" / "summary.json").read_text())
    dt = own["dt"]
    # the wall file: one line per dump snapshot, at the dump's TIMESTEPs, with LAMMPS' time = step dt
    steps = dump_timesteps(dump)
    rows = [l.split() for l in wallf.read_text().split("\n")[1:] if l.strip() and not l.startswith("#")]
    check([int(r[0]) for r in rows] == steps, f"wall file steps = the dump's {len(steps)} TIMESTEPs ({steps[0]} .. {steps[-1]})")
    # LAMMPS' time sums dt over its two runs (relaxation, loading): step x dt to a few ulp
    terr = max(abs(float(r[1]) - int(r[0]) * dt) / max(int(r[0]) * dt, dt) for r in rows)
    check(terr <= 1e-14, f"wall file times = step x dt (max rel. diff {terr:.1e}, tol 1e-14: round-off of a sum of two run lengths)")
    check(imp["source"].get("walls") == str(wallf), f"import took the wall file beside the dump ({imp['source'].get('walls')})")
    # the relaxation ends at the same E_kin check in both (every wall there from step 0, as ours: without the moved
    # wall during the relaxation LAMMPS relaxed 16872 steps here against our 1332, and every later time shifted)
    if "relaxed_at" in own:
        m = re.search(r"Fix halt condition for fix-id relax met on step (\d+)", log)
        s_lmp = int(m.group(1)) if m else None
        s_own = round(own["relaxed_at"] / dt)
        check(s_lmp == s_own, f"relaxation ends at step {s_lmp} in LAMMPS (fix halt), {s_own} in grainproof (t0 = {own['relaxed_at']!r} s)")
    # the same output times in both run directories
    bo, bl = data_boxes(next((work / "own").glob("*.data"))), data_boxes(work / "imp" / "grainproof.data")
    check(len(bo) == len(bl), f"snapshots: LAMMPS {len(bl)}, grainproof {len(bo)}")
    n = min(len(bo), len(bl))
    tdiff = max(abs(bo[i][0] - bl[i][0]) / max(bo[i][0], dt) for i in range(n))
    # ours counts time as steps x dt too; the relaxation ends at the same check (E_kin below the threshold)
    check(tdiff <= 1e-14, f"snapshot times agree (max rel. diff {tdiff:.1e}, tol 1e-14)")
    # 3. wall positions at every snapshot. Both integrate eq. 119 in double: the moved wall is p + s(t) with s
    # <= A = 1e-5 m computed by each engine's sin() from t - t0 (a few ulp of s, ~1e-20 m; LAMMPS prints it
    # through 15 digits, 5e-21 m) -- below half an ulp of the position (8.7e-19 m at 8.5e-3 m) except when the
    # sum falls near a rounding tie: 2 ulp of the position. The fixed walls are the same decimal: exact.
    eps = 2.220446049250313e-16
    wmax = max(abs(bo[i][1][k] - bl[i][1][k]) / (eps * abs(bo[i][1][k]) if bo[i][1][k] else 1) for i in range(n) for k in range(6))
    check(wmax <= 2, f"wall positions at all {n} snapshots: max diff {wmax:.1f} ulp (tol 2 ulp)")
    names = ["x-", "x+", "y-", "y+", "z-", "z+"]
    for w in names:
        po, pl = own["walls"][w]["position"], imp["walls"][w]["position"]
        # after the loading s = A exactly in both (the eq. 119 'after' branch): bit for bit
        check(po == pl, f"final wall {w}: LAMMPS {pl!r}, grainproof {po!r} (exact)")
    # 4. wall forces after the relaxation (loading and rest). The engines differ in the velocity the dampers read
    # (LAMMPS: the half-step velocity, and for the region wall its velocity by finite difference; ours: the
    # predicted v(t+dt) and eq. 119's rate): by (dt/2) a per sphere, a <= a_max = A omega^2/2, the largest
    # acceleration of eq. 119 (s = A (1 - cos omega t)/2), which the block of spheres follows quasi-statically.
    # Each of the N spheres' viscous forces (gamma_b) and at most N wall dashpots (gamma0) are off by
    # gamma (dt/2) a_max: |dF| <= N (gamma_b + gamma0) dt a_max / 2, first order in dt (measured 2026-12-13 on
    # the quick scene: 1.47e-5, 7.3e-6, 3.5e-6 N at dt, dt/2, dt/4; the bound 5.8e-5 N). The relaxation's
    # transient (from the lattice start, not bounded by the wall) is left out; its end is in the series.
    sc_text = scene.read_text()
    num = lambda key: float(re.search(rf"^{key}\s*=\s*([\d.eE+-]+)", sc_text, re.M).group(1))
    amp, period, gamma_b, gamma0 = num("amplitude"), num("period"), num("background_damping"), num("dashpot")
    a_max = amp * (2 * math.pi / period) ** 2 / 2
    f_tol = own["N"] * (gamma_b + gamma0) * dt * a_max / 2
    fo = own["series"]["wall_forces"]
    t_own = own["series"]["time"]
    fl = [[float(x) for x in r[8:14]] for r in rows]
    after = [i for i in range(min(len(fo), len(fl))) if t_own[i] >= own.get("relaxed_at", 0.0)]
    fmax = max(abs(fo[i][k][k // 2] - fl[i][k]) for i in after for k in range(6))
    check(fmax <= f_tol, f"wall forces at the {len(after)} snapshots after the relaxation: max diff {fmax:.3e} N "
          f"(tol N (gamma_b + gamma0) dt a_max / 2 = {f_tol:.3e} N)")
    fscale = max(abs(fo[-1][k][k // 2]) for k in range(6))
    ffin = max(abs(own["walls"][w]["force"][k // 2] - imp["walls"][w]["force"][k // 2]) for k, w in enumerate(names)) / fscale
    # at rest both sit at the same static equilibrium up to round-off, amplified by the softest mode of the packing:
    # forces off by k x an ulp of the positions (4e-18 m at 2e-2 m) move the equilibrium by that over the smallest
    # stiffness eigenvalue, ~(pi/n)^2 k for n = 10 spheres across (W_900), i.e. 4e-17 m against overlaps of 1e-6 m:
    # ~4e-11 of a wall's force. Measured 6.8e-13 (48 spheres) and 1.4e-11 (900); 1e-9.
    check(ffin <= 1e-9, f"final wall forces: max diff {ffin:.2e} of {fscale:.6g} N (tol 1e-9: at rest, round-off)")
    # 5. final stress (eq. 11, elastic forces, the wall-defined volume; the same analyze code for both)
    kk = float(re.search(r"^stiffness\s*=\s*([\d.eE+-]+)", scene.read_text(), re.M).group(1))
    so = analyze_json(g, f"{work / 'own'}:last", f"{work / 'own'}:last", "--stress", "--stiffness", str(kk))["stress"]
    sl = analyze_json(g, f"{work / 'imp'}:last", f"{work / 'imp'}:last", "--stress", "--stiffness", str(kk))["stress"]
    # The final state is at rest (the loading ends half the run before; background damping), so both engines sit
    # at the same static equilibrium up to round-off: overlaps of 1e-6 m formed from positions of 1e-2 m carry
    # 1e-18/1e-6 = 1e-12 relative per contact, amplified by the softest mode to ~4e-11 (see the wall forces);
    # measured 2.6e-13 (48 spheres), 3.0e-12 (900); 1e-9 of |sigma_xx|. A static equilibrium does not see the
    # dampers (their mapping is lammps.pair_force's) nor the history; it sees kn, the overlap with the walls and
    # where the walls end: sigma scales with kn, and moves by ~(k/l) (shift/L) with a wall shift, so a wall off by
    # 1e-12 m (k/l = 4.7e7 Pa, L = 8.5e-3 m: 5.5e-3 Pa) shows at 2.5e-7 of sigma_xx, far above the tolerance.
    s_scale = abs(so[0][0])
    sd = max(abs(sl[i][j] - so[i][j]) for i in range(3) for j in range(3)) / s_scale
    check(sd <= 1e-9, f"final stress: max diff {sd:.2e} of |sigma_xx| = {s_scale:.8e} Pa (tol 1e-9); sigma_xx LAMMPS {sl[0][0]:.12e}, grainproof {so[0][0]:.12e}")
    # 6. the imposed strain (the moved wall over the wall distance) and Bagi, best-fit, Satake over all spheres
    strains, outs = {}, {}
    for name, src in (("grainproof", work / "own"), ("LAMMPS", work / "imp")):
        out = outs[name] = analyze_json(g, f"{src}:first", f"{src}:last", "--strain", "bagi,bestfit,satake")
        Lr, Lc = out["ref"]["box_length"], out["cur"]["box_length"]
        strains[name] = ([Lc[i] / Lr[i] - 1 for i in range(3)], {s: out["strain"][s]["gradient"] for s in ("bagi", "bestfit", "satake")})
    Ho, Hl = strains["grainproof"][0], strains["LAMMPS"][0]
    check(Ho == Hl, f"imposed strain: LAMMPS {Hl[0]!r}, grainproof {Ho[0]!r} (exact: the same walls)")
    # the strains are linear in the displacements (~A = 1e-5 m); the equilibria agree to the position round-off
    # amplified by the softest mode (4e-17 m, see the wall forces: 4e-12 of A), summed over the spheres with
    # weights ~1 (measured 3.6e-12 at 48 spheres, 3.8e-11 at 900): 1e-9 of the largest entry; the O(dt) dynamics
    # of a run that does not end at rest shows (the quick scene with background damping 0, 2026-12-13: stress 9.0e-8,
    # Satake 1.5e-7, best-fit 1.3e-7 relative, each halving with dt/2: the O(dt) damper velocities above).
    for sname in ("bagi", "bestfit", "satake"):
        eo, el = strains["grainproof"][1][sname], strains["LAMMPS"][1][sname]
        scale = max(abs(eo[i][j]) for i in range(3) for j in range(3))
        d = max(abs(el[i][j] - eo[i][j]) for i in range(3) for j in range(3)) / scale
        check(d <= 1e-9, f"{sname} strain: max diff {d:.2e} of its largest entry {scale:.6e} (tol 1e-9); e_xx LAMMPS {el[0][0]:.12e}, grainproof {eo[0][0]:.12e}")
    # 6b. analyze on the raw dump: the reader (lib/io/snapshot_reader.hpp) takes each snapshot's walls from the
    # wall file beside the dump, as the import does, and the import writes the dump's doubles with 17 digits, so
    # the stress (its volume: the walls), the imposed strain and every strain are those of the import: exact
    raw_s = analyze_json(g, f"{dump}:last", f"{dump}:last", "--stress", "--stiffness", str(kk))
    check(raw_s["cur"].get("walls") == str(wallf), f"analyze DUMP took the wall file beside the dump ({raw_s['cur'].get('walls')})")
    check(raw_s["stress"] == sl, f"stress of analyze DUMP:last = of the import (exact); sigma_xx {raw_s['stress'][0][0]!r}, {sl[0][0]!r}")
    raw = analyze_json(g, f"{dump}:first", f"{dump}:last", "--strain", "bagi,bestfit,satake")
    for side in ("ref", "cur"):
        for key in ("box_low", "box_length"):
            check(raw[side][key] == outs["LAMMPS"][side][key], f"analyze DUMP: {side} {key} = the import's (exact) {raw[side][key]}")
    Hr = [raw["cur"]["box_length"][i] / raw["ref"]["box_length"][i] - 1 for i in range(3)]
    check(Hr == Hl and Hr[0] != 0, f"imposed strain of analyze DUMP = the import's (exact): {Hr[0]!r}")
    check(raw["strain"] == outs["LAMMPS"]["strain"], "Bagi, best-fit, Satake of analyze DUMP = the import's (exact: gradient, volume, n_used)")
    # an explicit --walls without the snapshot's TIMESTEP stops analyze with the file, the step and the rule
    bad = work / "bad"
    bad.mkdir()
    wl = wallf.read_text().split("\n")
    nostep = bad / "nostep.walls"
    nostep.write_text("\n".join(l for l in wl if not l.startswith(f"{steps[-1]} ")))
    p = subprocess.run([str(c) for c in [g, "analyze", "--ref", f"{dump}:first", "--cur", f"{dump}:last", "--walls", nostep, "--strain", "bestfit"]],
                       capture_output=True, text=True)
    check(p.returncode == 2 and f"{nostep}: no line for TIMESTEP {steps[-1]} of {dump}" in p.stderr and "one line per dump snapshot" in p.stderr,
          f"analyze --walls without the TIMESTEP: {p.stderr.strip()[:200]}")
    # 7. bad wall files: the import stops with the file, line, value and rule

    def import_error(lines, *extra):
        f = bad / "w.walls"
        f.write_text("\n".join(lines))
        p = subprocess.run([str(c) for c in [g, "import", "lammps", dump, "--walls", f, "--out", bad / "imp", "-q", *extra]],
                           capture_output=True, text=True)
        return p.returncode, p.stderr.strip()

    k2 = [i for i, l in enumerate(wl) if l.strip() and not l.startswith("#")][1]  # the second snapshot's line
    rc, err = import_error(wl[:k2] + wl[k2 + 1:])
    check(rc != 0 and f"no line for TIMESTEP {steps[1]} of {dump}" in err, f"a missing wall line is named: {err}")
    moved = wl[:]
    moved[k2] = str(steps[1] + 1) + moved[k2][moved[k2].index(" "):]
    rc, err = import_error(moved)
    check(rc != 0 and f"w.walls:{k2 + 1}: step = {steps[1] + 1}: not a TIMESTEP of" in err, f"a step not in the dump is named: {err}")
    rc, err = import_error(wl, "--dt", repr(2 * dt))
    check(rc != 0 and f"w.walls:{k2 + 1}: time = " in err and "must be timestep x --dt" in err, f"a time off step x --dt is named: {err}")
    rc, err = import_error(wl[:1] + [wl[1].rsplit(" ", 1)[0]] + wl[2:])
    check(rc != 0 and "w.walls:2: line = " in err and "expected 14 numbers" in err and "found 13" in err, f"a short line is named: {err}")
    # without a wall file the import warns that the walls are the dump's box (where they started)
    (work / "lonely").mkdir()
    shutil.copy(dump, work / "lonely" / "grainproof.dump")
    p = subprocess.run([str(c) for c in [g, "import", "lammps", work / "lonely" / "grainproof.dump", "--out", bad / "imp2"]], capture_output=True,
                       text=True)
    check(p.returncode == 0 and "has no wall file" in p.stderr, f"no wall file: a warning ({p.stderr.strip()[:160]})")
    # so does analyze on that dump, whose walls then stay at the dump's box (where they started)
    lonely = work / "lonely" / "grainproof.dump"
    p = subprocess.run([str(c) for c in [g, "analyze", "--ref", f"{lonely}:first", "--cur", f"{lonely}:last", "--strain", "bestfit", "--json"]],
                       capture_output=True, text=True)
    box = json.loads(p.stdout)["cur"]["box_length"] if p.returncode == 0 else None
    check(p.returncode == 0 and f"grainproof analyze: warning: {lonely} has no wall file" in p.stderr and box == raw["ref"]["box_length"]
          and box != raw["cur"]["box_length"], f"analyze DUMP without a wall file: a warning, the walls where they started ({p.stderr.strip()[:160]})")
    if a.report:
        rep = {"scene": a.scene, "set": a.set or [], "N": own["N"], "dt": dt, "steps": own["steps"], "np": a.np,
               "relaxed_at": own.get("relaxed_at"), "lammps_version": (re.search(r"LAMMPS \(([^)]*)\)", log) or re.search("(.*)", "?")).group(1),
               "grainproof": {"wall_s": own_wall, "stress": so, "walls": own["walls"], "imposed": Ho, "strain": strains["grainproof"][1]},
               "lammps": {"wall_s": lmp_wall, "stress": sl, "walls": imp["walls"], "imposed": Hl, "strain": strains["LAMMPS"][1]},
               "diff": {"stress": sd, "wall_force_series_N": fmax, "wall_force_series_tol_N": f_tol, "wall_force_final": ffin, "wall_position_ulp": wmax, "time": tdiff}}
        Path(a.report).write_text(json.dumps(rep, indent=1))
    return 0


# ---------------------------------------------------------------------------------------------------- particles
PARTICLES_SCENE = """description = "lammps.random_particles: a random polydisperse periodic packing, undamped, with random velocities"

[packing]
lattice = "random"
count = {count}
radius = [0.8e-3, 1.2e-3]
volume_fraction = 0.62
seed = 7
boundary = "{boundary}"

[material]
density = 2000.0
stiffness = 1e5
dashpot = 0.0
background_damping = 0.0

[run]
duration = {duration!r}
dt = {dt!r}

[initial]
random_velocity = 0.05
seed = 3

[output]
observables = ["energy", "positions"]
files = ["data"]
digits = 17
name = "grainproof"
"""


def sphere_energies(x, v, r, rho, k, box, periodic):
    """(E_kin, E_pot) of spheres: sum m v^2 / 2 with m = rho 4/3 pi r^3, and sum k delta^2 / 2 over pairs with
    delta = r_i + r_j - |x_j - x_i| > 0 (periodic: the nearest image; walls: the box faces at overlap r - distance)."""
    n = len(x)
    L = [box[2 * i + 1] - box[2 * i] for i in range(3)]
    ek = sum(rho * 4.0 / 3.0 * math.pi * r[i] ** 3 * (v[i][0] ** 2 + v[i][1] ** 2 + v[i][2] ** 2) / 2 for i in range(n))
    ep = 0.0
    for i in range(n):
        for j in range(i + 1, n):
            d = [x[j][c] - x[i][c] for c in range(3)]
            if periodic:
                d = [d[c] - L[c] * round(d[c] / L[c]) for c in range(3)]
            delta = r[i] + r[j] - math.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2)
            if delta > 0:
                ep += k * delta * delta / 2
        if not periodic:
            for c in range(3):
                for face in (x[i][c] - box[2 * c], box[2 * c + 1] - x[i][c]):
                    if r[i] - face > 0:
                        ep += k * (r[i] - face) ** 2 / 2
    return ek, ep


def data_last(path):
    """The last snapshot of a 3D MercuryDPM .data file: (box [xlo xhi ylo yhi zlo zhi], x, v, r) in file order."""
    lines = [l for l in Path(path).read_text().split("\n") if l.strip()]
    k, last = 0, None
    while k < len(lines):
        h = lines[k].split()
        n = int(h[0])
        last = (k, n, [float(q) for q in h[2:8]])
        k += n + 1
    k, n, b = last
    rows = [list(map(float, l.split())) for l in lines[k + 1:k + 1 + n]]
    box = [b[0], b[3], b[1], b[4], b[2], b[5]]
    return box, [q[0:3] for q in rows], [q[3:6] for q in rows], [q[6] for q in rows]


def cmd_particles(a):
    lmp = need_lammps(a.np)
    g = a.grainproof
    work = Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    # dt explicit: t_c / 50 of eq. 117 for the lightest pair (r = 0.8e-3 m: m = 4.3e-6 kg, m12 = m/2, t_c = pi
    # sqrt(m12/k) = 1.45e-5 s) is 2.9e-7 s; 2.5e-7 s, 1000 steps
    dt, steps = 2.5e-7, 1000
    scene = work / "scene.toml"
    scene.write_text(PARTICLES_SCENE.format(count=a.count, boundary=a.boundary, duration=steps * dt, dt=dt))
    run([g, "run", scene, "--out", work / "own", "-q"])
    own = json.loads((work / "own" / "summary.json").read_text())
    check(own["steps"] == steps and own["dt"] == dt, f"grainproof ran {own['steps']} steps of dt = {own['dt']!r} s (asked {steps} of {dt!r})")
    run([g, "export", "lammps", scene, "--out", work / "lmp", "-q"])
    deck = (work / "lmp" / "in.grainproof").read_text()
    check(f"run {steps}\n" in deck and f"timestep {dt!r}\n" in deck, f"the deck runs {steps} steps of timestep {dt!r}")
    cmd, env = mpi_cmd(lmp, a.np, "in.grainproof")
    run(cmd, cwd=work / "lmp", env=env)
    d = read_dump(work / "lmp" / "grainproof.dump")
    # the same spheres: the exported data file is the packing grainproof generated (its .packing.data, the ids 1..N)
    box, xo, vo, ro = data_last(work / "own" / "grainproof.data")
    n = len(xo)
    check(len(d["id"]) == n and [int(i) for i in d["id"]] == list(range(1, n + 1)), f"LAMMPS dump has the {n} ids 1..{n}")
    xl = [[d["x"][i], d["y"][i], d["z"][i]] for i in range(n)]
    vl = [[d["vx"][i], d["vy"][i], d["vz"][i]] for i in range(n)]
    rl = d["radius"]
    check(all(rl[i] == ro[i] for i in range(n)), "radii: the dump's = grainproof's, bit for bit")
    periodic = a.boundary == "periodic"
    L = [box[2 * c + 1] - box[2 * c] for c in range(3)]

    def pos_diff(xa, xb):
        out = 0.0
        for i in range(n):
            dd = [xa[i][c] - xb[i][c] for c in range(3)]
            if periodic:  # both wrap into the box, each by its own rule: compare nearest images
                dd = [dd[c] - L[c] * round(dd[c] / L[c]) for c in range(3)]
            out = max(out, max(abs(q) for q in dd) / ro[i])
        return out

    # the displacement over the run, for scale (the packing's initial positions)
    _, x0, _, _ = data_last(work / "own" / "grainproof.packing.data")
    moved = pos_diff(xo, x0)
    dx = pos_diff(xl, xo)
    dv = max(abs(vl[i][c] - vo[i][c]) for i in range(n) for c in range(3)) / max(abs(q) for vi in vo for q in vi)
    k_spring, rho = 1e5, 2000.0
    ek_o, ep_o = sphere_energies(xo, vo, ro, rho, k_spring, box, periodic)
    ek_l, ep_l = sphere_energies(xl, vl, rl, rho, k_spring, box, periodic)
    # this script's energies of grainproof's own final state are grainproof's (summary.json): the same formula
    # summed in another order, to round-off: E_kin 1e-12 (1e4 ulp for 1e3 terms); E_pot 1e-10, since an overlap
    # delta ~ v sqrt(m/k) ~ 5e-7 m formed from centers ~1e-2 m (here or across a periodic face in the engine)
    # carries eps 1e-2 / 5e-7 ~ 4e-12 relative, twice that in delta^2
    check(abs(ek_o - own["kinetic_energy"]) <= 1e-12 * own["kinetic_energy"] and abs(ep_o - own["potential_energy"]) <= 1e-10 * own["potential_energy"],
          f"energies of grainproof's .data (E_kin {ek_o:.15e}, E_pot {ep_o:.15e} J) = its summary's ({own['kinetic_energy']:.15e}, "
          f"{own['potential_energy']:.15e} J)")
    # Both engines integrate the same discrete map (velocity Verlet, the same dt, k delta, m = rho 4/3 pi r^3 from
    # the same doubles); they differ in the order of the force sums (LAMMPS: its neighbour list, split over the
    # -np ranks) and where a periodic image is formed, ~1e-16 relative per step. Undamped, that round-off grows
    # with the packing's divergence of nearby trajectories over 1000 steps (17 contact times here). Measured
    # (2026-12-21, LAMMPS 20220106, -np 2, 400 spheres): positions 7.8e-13 r (walls 3.1e-14 r), E_kin 1.2e-12
    # (3.8e-12), E_pot 7.2e-13 (7.5e-16); the velocities 5.4e-10 of max |v|, as expected from omega dx / v with
    # omega = sqrt(k/m) ~ 1.5e5 1/s, v ~ 0.05 m/s. 1e-9 (the issue's bound) keeps a margin of 1e3; a wrong dt,
    # mass or spring shows far above it (the negative control below: dt off by 1e-6 gives 2.7e-8 r).
    tol = 1e-9
    check(moved > 1e-3, f"the spheres moved: max |x(1000) - x(0)| = {moved:.3e} r")
    check(dx <= tol, f"positions after {steps} steps: max |x_LAMMPS - x_grainproof| = {dx:.3e} r (tol {tol}); velocities {dv:.3e} of max |v|")
    check(abs(ek_l - ek_o) <= tol * ek_o, f"E_kin: LAMMPS {ek_l:.15e} J, grainproof {ek_o:.15e} J (rel. {abs(ek_l - ek_o) / ek_o:.2e}, tol {tol})")
    check(abs(ep_l - ep_o) <= tol * ep_o, f"E_pot: LAMMPS {ep_l:.15e} J, grainproof {ep_o:.15e} J (rel. {abs(ep_l - ep_o) / ep_o:.2e}, tol {tol})")
    # the negative control: grainproof with dt 1e-6 larger (relative) parts from LAMMPS by more than the tolerance
    scene2 = work / "scene_dt.toml"
    dt2 = dt * (1 + 1e-6)
    scene2.write_text(PARTICLES_SCENE.format(count=a.count, boundary=a.boundary, duration=steps * dt2, dt=dt2))
    run([g, "run", scene2, "--out", work / "own_dt", "-q"])
    _, x2, v2, _ = data_last(work / "own_dt" / "grainproof.data")
    dx2 = pos_diff(xl, x2)
    ek2, ep2 = sphere_energies(x2, v2, ro, rho, k_spring, box, periodic)
    de2 = max(abs(ek_l - ek2) / ek2, abs(ep_l - ep2) / ep2)
    check(dx2 > tol and json.loads((work / "own_dt" / "summary.json").read_text())["steps"] == steps,
          f"negative control, grainproof with dt (1 + 1e-6): positions differ from LAMMPS by {dx2:.3e} r > tol {tol} (energies {de2:.2e})")
    if a.report:
        Path(a.report).write_text(json.dumps({"N": n, "boundary": a.boundary, "np": a.np, "dt": dt, "steps": steps, "moved_r": moved, "dx_r": dx,
                                              "dv_rel": dv, "ekin": [ek_o, ek_l], "epot": [ep_o, ep_l], "control_dx_r": dx2,
                                              "control_energy_rel": de2}, indent=1))
    return 0


# ---------------------------------------------------------------------------------------------------- lattice2d
def cmd_lattice2d(a):
    """A 2D lattice scene (hex2d, square2d) exported and run in LAMMPS: the disk masses LAMMPS makes of the data
    file and the potential energy of its final state (from the dump, nearest images) against grainproof's run."""
    lmp = need_lammps(a.np)
    g = a.grainproof
    work = Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    scene = work / "scene.toml"
    text = set_scene_keys(Path(a.scene).read_text(), a.set or [])
    scene.write_text(text)
    run([g, "run", scene, "--out", work / "own", "-q"])
    own = json.loads((work / "own" / "summary.json").read_text())
    run([g, "export", "lammps", scene, "--out", work / "lmp", "-q"])
    deck_path = work / "lmp" / "in.grainproof"
    deck = deck_path.read_text()
    check("dimension 2\n" in deck and "fix plane all enforce2d\n" in deck, "the deck is 2D: dimension 2, fix enforce2d")
    check(f"run {own['steps']}\n" in deck, f"the deck runs grainproof's {own['steps']} steps")
    with open(deck_path, "a") as f:
        f.write("write_dump all custom masses.dump id mass modify sort id format float %.17g\n")
    cmd, env = mpi_cmd(lmp, a.np, "in.grainproof")
    run(cmd, cwd=work / "lmp", env=env)
    d = read_dump(work / "lmp" / "grainproof.dump")
    masses = read_dump(work / "lmp" / "masses.dump")["mass"]
    n = len(d["id"])
    rho = float(re.search(r"^density\s*=\s*([\d.eE+-]+)", text, re.M).group(1))
    k_spring = float(re.search(r"^stiffness\s*=\s*([\d.eE+-]+)", text, re.M).group(1))
    check(own["dimension"] == 2 and n == own["N"], f"LAMMPS has {n} disks, grainproof's 2D run {own['N']}")
    check(all(z == 0.0 for z in d["z"]) and all(vz == 0.0 for vz in d["vz"]), "z and vz stay exactly 0 (fix enforce2d)")
    # LAMMPS' mass 4/3 pi r^3 col of the density column against grainproof's disk m = rho pi r^2: the column's
    # division and LAMMPS' product, a few roundings (measured 1 ulp)
    dm = max(abs(masses[i] - rho * math.pi * d["radius"][i] ** 2) / (rho * math.pi * d["radius"][i] ** 2) for i in range(n))
    check(dm <= 8e-16, f"masses: LAMMPS' = rho pi r^2 to {dm:.2e} (tol 8e-16)")
    lines = [l for l in (work / "lmp" / "grainproof.dump").read_text().split("\n")]
    k = max(i for i, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP"))
    box = [float(q) for l in lines[k + 5:k + 8] for q in l.split()]
    x = [[d["x"][i], d["y"][i], d["z"][i]] for i in range(n)]
    v = [[d["vx"][i], d["vy"][i], d["vz"][i]] for i in range(n)]
    periodic = "boundary p p p" in deck
    _, ep_l = sphere_energies(x, v, d["radius"], rho, k_spring, box, periodic)
    L = [box[2 * c + 1] - box[2 * c] for c in range(3)]
    pairs = 0
    for i in range(n):
        for j in range(i + 1, n):
            dd = [x[j][c] - x[i][c] for c in range(3)]
            if periodic:
                dd = [dd[c] - L[c] * round(dd[c] / L[c]) for c in range(3)]
            pairs += math.sqrt(sum(q * q for q in dd)) < d["radius"][i] + d["radius"][j]
    check(pairs == own["contact_count"], f"contacts: {pairs} overlapping pairs in LAMMPS' final state, grainproof {own['contact_count']}")
    ep_o = own["potential_energy"]
    # grainproof's lattice path forms delta from the sites to 1e-12 relative; LAMMPS' overlap comes from absolute
    # positions ~1e-2 m, delta ~1e-6 m: eps 1e-2 / 1e-6 ~ 2e-12 relative in delta, twice in delta^2, and the
    # static lattice stays put to round-off (forces ~k eps |x| ~ 1e-13 N). 1e-9 keeps a margin; a wrong radius,
    # box or position shows as a changed contact count or overlap, far above it.
    rel = abs(ep_l - ep_o) / ep_o
    check(rel <= 1e-9, f"E_pot: LAMMPS {ep_l:.15e} J, grainproof {ep_o:.15e} J (rel. {rel:.2e}, tol 1e-9)")
    print(f"lattice2d: {n} disks, steps {own['steps']}, E_pot LAMMPS {ep_l:.15e} J, grainproof {ep_o:.15e} J, rel {rel:.2e}; masses {dm:.2e}")
    return 0


def main():
    ap = argparse.ArgumentParser()
    sp = ap.add_subparsers(dest="cmd", required=True)
    p = sp.add_parser("pair")
    p.add_argument("--grainproof", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--scenes", required=True)
    r = sp.add_parser("round")
    r.add_argument("--grainproof", required=True)
    r.add_argument("--work", required=True)
    r.add_argument("--scene", required=True)
    r.add_argument("--theory", required=True)
    r.add_argument("--np", type=int, default=2)
    r.add_argument("--report")
    r.add_argument("--time-scale", type=float, default=1.0, help="run the scene on a clock this much faster (quick variant)")
    w = sp.add_parser("walls")
    w.add_argument("--grainproof", required=True)
    w.add_argument("--work", required=True)
    w.add_argument("--scene", required=True)
    w.add_argument("--set", action="append", help="section.key=value: override a scene key (as a verify case's [setup.override])")
    w.add_argument("--np", type=int, default=2)
    w.add_argument("--report")
    q = sp.add_parser("particles")
    q.add_argument("--grainproof", required=True)
    q.add_argument("--work", required=True)
    q.add_argument("--count", type=int, default=400)
    q.add_argument("--boundary", default="periodic", choices=["periodic", "walls"])
    q.add_argument("--np", type=int, default=2)
    q.add_argument("--report")
    t = sp.add_parser("lattice2d")
    t.add_argument("--grainproof", required=True)
    t.add_argument("--work", required=True)
    t.add_argument("--scene", required=True)
    t.add_argument("--set", action="append", help="section.key=value: override a scene key")
    t.add_argument("--np", type=int, default=1)
    a = ap.parse_args()
    {"lattice2d": cmd_lattice2d, "pair": cmd_pair, "round": cmd_round, "walls": cmd_walls, "particles": cmd_particles}[a.cmd](a)
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all LAMMPS checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
