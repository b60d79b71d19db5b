#!/usr/bin/python3
"""reports/lammps-crosscheck.{md,tex}: grainproof and LAMMPS side by side on the same scene.

    ctest -R lammps.round_trip   (writes BUILD/tests/lammps/round_trip.json; tests/lammps/check_lammps.py)
    reports/lammps_crosscheck.py --result BUILD/tests/lammps/round_trip.json [--out reports]

The numbers all come from that one JSON (one run of each engine, one after the other in one shell, same dt).
The shipped report: the JSON of `ctest -R lammps.round_trip` (2026-12-13) and a serial LAMMPS / grainproof pair, kept in reports/data/lammps-crosscheck:
    reports/lammps_crosscheck.py --result reports/data/lammps-crosscheck/round_trip.json \
        --serial-dir reports/data/lammps-crosscheck/serial --walls-result reports/data/lammps-crosscheck/walls_quick.json \
        --walls-result reports/data/lammps-crosscheck/walls.json
--walls-result (repeatable) adds a wall compression: `ctest -R lammps.walls_quick` (BUILD/tests/lammps/walls_quick.json) or
`ctest -R lammps.walls` (walls.json, label full).
"""
import argparse
import json
from pathlib import Path


def walls_section(w):
    """Markdown lines for the wall compression of check_lammps.py walls."""
    g, lm, d = w["grainproof"], w["lammps"], w["diff"]
    sets = ", ".join(f"`{x}`" for x in w["set"]) or "none"
    quick = any(x.startswith("packing.n=") for x in w["set"])
    test = "lammps.walls_quick" if quick else "lammps.walls"
    size = ", the size of verify/cases/table23_W_quick_x" if quick else ", the thesis' size"
    md = [f"## Wall compression ({Path(w['scene']).stem}, {w['N']} spheres)\n",
          f"`ctest -R {test}` (tests/lammps/check_lammps.py walls): `{Path(w['scene']).name}` with {sets} "
          f"({w['N']} spheres between six walls{size}), {w['steps']} steps of dt = {w['dt']:.6e} s "
          f"each, relaxed until t0 = {w['relaxed_at']:.6e} s in both engines. LAMMPS ({w['lammps_version']}, `mpirun -np {w['np']}`): "
          "fix wall/gran for the fixed walls, fix wall/gran/region on a plane region moved by the eq. 119 variable for x+; "
          "the deck's `fix print` writes the walls and their forces at every dump step to grainproof.walls, which "
          "`grainproof import lammps` puts into the run directory as our own wall runs record their walls.\n",
          "| quantity | grainproof | LAMMPS | LAMMPS - grainproof |", "|---|---|---|---|"]
    for k in ("x+", "y+", "z+"):
        po, pl = g["walls"][k]["position"], lm["walls"][k]["position"]
        md.append(f"| final wall {k} (m) | {po!r} | {pl!r} | {pl - po:+.1e} |")
    ax = {"x+": 0, "y+": 1, "z+": 2}
    for k in ("x+", "y+", "z+"):
        fo, fl = g["walls"][k]["force"][ax[k]], lm["walls"][k]["force"][ax[k]]
        md.append(f"| final force on wall {k} (N) | {fo:.12e} | {fl:.12e} | {fl - fo:+.1e} |")
    for i in range(3):
        so, sl = g["stress"][i][i], lm["stress"][i][i]
        md.append(f"| final sigma_{'xyz'[i] * 2} (Pa, wall volume) | {so:.10e} | {sl:.10e} | {sl - so:+.2e} ({(sl - so) / abs(g['stress'][0][0]):+.1e} of sigma_xx) |")
    md.append(f"| imposed strain (x+ wall / wall distance) | {g['imposed'][0]!r} | {lm['imposed'][0]!r} | {lm['imposed'][0] - g['imposed'][0]:+.1e} |")
    for s in ("bagi", "bestfit", "satake"):
        eo, el = g["strain"][s][0][0], lm["strain"][s][0][0]
        md.append(f"| {s} e_xx (first -> last) | {eo:.12e} | {el:.12e} | {el - eo:+.1e} |")
    md.append("")
    md.append(f"Wall positions at all snapshots: {d['wall_position_ulp']:.0f} ulp apart (both integrate eq. 119 from the same t0). "
              f"Wall forces after the relaxation: at most {d['wall_force_series_N']:.2e} N apart during the loading, below the bound "
              f"{d['wall_force_series_tol_N']:.2e} N = N (gamma_b + gamma0) dt a_max / 2 of the engines' different damper velocities "
              "(LAMMPS the half step, ours the predicted v(t+dt); first order in dt: halved with dt/2 and dt/4 on the 48-sphere scene); at rest, "
              f"{d['wall_force_final']:.1e} of the largest wall force, round-off. Bagi and Satake over all spheres next to walls are not "
              "the imposed strain (the wall effect of Table 23, verify/cases/table23_W_quick_x); the two engines agree on them "
              "as on the stress, because both end at the same static equilibrium.\n")
    return md


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--result", required=True)
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent))
    ap.add_argument("--serial-dir", help="a directory with log.serial (lmp, one process, the same deck), own/summary.json (grainproof "
                                         "run of the same scene right after) and timing.txt (uptime before, between, after)")
    ap.add_argument("--walls-result", action="append", help="the JSON of check_lammps.py walls (ctest -R lammps.walls_quick / lammps.walls): "
                                                             "a wall compression section each (repeatable)")
    a = ap.parse_args()
    r = json.loads(Path(a.result).read_text())
    g, lm = r["grainproof"], r["lammps"]
    N, steps = r["N"], r["steps"]
    pss_g = N * steps / g["engine_wall_s"]
    pss_l = N * steps / lm["loop_s"]
    ts = r.get("time_scale", 1.0)
    clock = "" if ts == 1.0 else (f" on a clock {1 / ts:g}x faster (`--time-scale {ts:g}`: period, duration and output interval "
                                  f"times {ts:g}, the same amplitude and strain; the `lammps.round_trip_quick` test)")
    title = "# LAMMPS cross-check: periodic HCP of 1000 spheres compressed along x (P_1000_x)"
    if a.walls_result:
        title += ", and wall compressions (W_900_x)"
    md = [title + "\n",
          "Generated by `reports/lammps_crosscheck.py` from the result of `ctest -R lammps.round_trip` (kept in "
          "reports/data/lammps-crosscheck/) "
          f"(tests/lammps/check_lammps.py): `grainproof run scenes/table23/P_1000_x.toml`{clock}, then "
          f"`grainproof export lammps` of the same scene run with `mpirun -np {r['np']} lmp` (LAMMPS {lm['version']}), "
          "its dump imported with `grainproof import lammps` and both analysed by the same `grainproof analyze` "
          "(stress of eq. 11 from the positions with the elastic forces k delta, strains, slopes). "
          f"Same scene, same dt = {r['dt']:.6e} s (t_c/50, eq. 117), {steps} steps each.\n",
          "## Results\n",
          "| quantity | grainproof | LAMMPS | LAMMPS - grainproof | theory |",
          "|---|---|---|---|---|"]
    for i in range(3):
        so, sl = g["stress"][i][i], lm["stress"][i][i]
        md.append(f"| final sigma_{'xyz'[i] * 2} (Pa) | {so:.8e} | {sl:.8e} | {sl - so:+.3e} ({(sl - so) / abs(g['stress'][0][0]):+.1e} of sigma_xx) | |")
    for c in range(3):
        bo, bl = g["slopes_kl"][c], lm["slopes_kl"][c]
        t = r["theory_relaxed_kl"][c]
        md.append(f"| slope d sigma_{'xyz'[c] * 2} / d eps_xx (k/l) | {bo:.6f} ± {g['slopes_se_kl'][c]:.1e} | {bl:.6f} ± {lm['slopes_se_kl'][c]:.1e} | "
                  f"{bl - bo:+.2e} | relaxed {t:.6f} (affine {r['theory_affine_kl'][c]:.6f}); grainproof {bo / t - 1:+.2e}, LAMMPS {bl / t - 1:+.2e} |")
    md.append(f"| imposed box strain eps_xx | {g['imposed_xx']:.15e} | {lm['imposed_xx']:.15e} | {lm['imposed_xx'] - g['imposed_xx']:+.1e} | |")
    for s in ("bagi", "bestfit", "satake"):
        eo, el = g["strain_xx"][s], lm["strain_xx"][s]
        md.append(f"| {s} e_xx (first -> last) | {eo:.12e} | {el:.12e} | {el - eo:+.1e} | = box strain ({eo / g['imposed_xx'] - 1:+.1e} / {el / lm['imposed_xx'] - 1:+.1e}) |")
    md.append("")
    md.append("Deviations and where they come from: the two engines integrate the same equations with the same dt, "
              "so the final state agrees to the residual oscillation of the dynamics. What differs: LAMMPS damps with "
              "the half-step velocity (ours with the predicted v(t+dt)); LAMMPS moves its box at the end of a step and "
              "symmetrically about its centre (a rigid translation of every sphere by half the box change, which no "
              "stress or strain sees); LAMMPS remaps positions in its own lamda coordinates. The slopes agree with "
              "the relaxed theory (the B layers shift internally) in both engines, not with the affine eq. 79.\n")
    for wr in a.walls_result or []:
        md += walls_section(json.loads(Path(wr).read_text()))
    md.append("## Speed (particle-steps per second, this machine)\n")
    md.append("| engine | processes | time of the time loop (s) | particle-steps/s | per process |")
    md.append("|---|---|---|---|---|")
    md.append(f"| grainproof (double) | 1 | {g['engine_wall_s']:.2f} | {pss_g:.3e} | {pss_g:.3e} |")
    md.append(f"| LAMMPS gran/hooke | {r['np']} (MPI) | {lm['loop_s']:.2f} | {pss_l:.3e} | {pss_l / r['np']:.3e} |")
    if a.serial_dir:
        sd = Path(a.serial_dir)
        import re
        loop1 = float(re.search(r"^Loop time of ([\d.eE+-]+) on 1 procs", (sd / "log.serial").read_text(), re.M).group(1))
        own1 = json.loads((sd / "own" / "summary.json").read_text())["wall_seconds"]
        loads = [float(re.search(r"load average: ([\d.]+)", l).group(1)) for l in (sd / "timing.txt").read_text().splitlines()]
        md.append(f"| LAMMPS gran/hooke, serial (same deck) | 1 | {loop1:.2f} | {N * steps / loop1:.3e} | {N * steps / loop1:.3e} |")
        md.append(f"| grainproof (double), right after | 1 | {own1:.2f} | {N * steps / own1:.3e} | {N * steps / own1:.3e} |")
        md.append("")
        md.append(f"The serial pair ran one after the other in one shell (LAMMPS first), load average {loads[0]:.1f} / {loads[1]:.1f} / "
                  f"{loads[2]:.1f} before / between / after: grainproof {loop1 / own1:.2f}x the serial LAMMPS rate.")
    md.append("")
    md.append(f"One run of each, one after the other (grainproof first), load average {r['load_before']:.1f} before and "
              f"{r['load_after']:.1f} after (other engineers' builds share the 2 cores, so both are below their quiet-machine "
              "speed and the ratio is the informative number). grainproof: the engine's wall_seconds of summary.json "
              "(run loop with its outputs); LAMMPS: the 'Loop time' of log.lammps (summed over its runs), the same work. "
              "MPI on 2 cores that are already oversubscribed loses most of its time waiting (the 2-process LAMMPS rate is far "
              "below its serial rate here), so the serial rows are the fair comparison; the quiet-machine one is "
              "bench/README.md (bench/lammps_peer.sh: grainproof 3.3-4.1x serial LAMMPS).\n")
    out = Path(a.out)
    (out / "lammps-crosscheck.md").write_text("\n".join(md) + "\n")
    tex = [r"\documentclass{article}", r"\usepackage[margin=2cm]{geometry}", r"\begin{document}",
           r"\section*{LAMMPS cross-check: P\_1000\_x}",
           f"Same scene, same $dt = {r['dt']:.6e}$~s, {steps} steps; LAMMPS under \\texttt{{mpirun -np {r['np']}}}.", "",
           r"\begin{tabular}{lrrr}", r"quantity & grainproof & LAMMPS & theory \\ \hline"]
    for i in range(3):
        tex.append(f"final $\\sigma_{{{'xyz'[i] * 2}}}$ (Pa) & {g['stress'][i][i]:.8e} & {lm['stress'][i][i]:.8e} & \\\\")
    for c in range(3):
        tex.append(f"$d\\sigma_{{{'xyz'[c] * 2}}}/d\\varepsilon_{{xx}}$ ($k/l$) & {g['slopes_kl'][c]:.6f} & {lm['slopes_kl'][c]:.6f} & "
                   f"{r['theory_relaxed_kl'][c]:.6f} \\\\")
    for s in ("bagi", "bestfit", "satake"):
        tex.append(f"{s} $e_{{xx}}$ & {g['strain_xx'][s]:.12e} & {lm['strain_xx'][s]:.12e} & {g['imposed_xx']:.12e} \\\\")
    tex.append(f"particle-steps/s & {pss_g:.3e} & {pss_l:.3e} ({r['np']} proc.) & \\\\")
    tex += [r"\end{tabular}", ""]
    for wr in a.walls_result or []:
        w = json.loads(Path(wr).read_text())
        wg, wl = w["grainproof"], w["lammps"]
        tex += [r"\subsection*{Wall compression: " + Path(w["scene"]).stem.replace("_", r"\_") + ", " + str(w["N"]) + " spheres}",
                f"{w['steps']} steps, walls by fix wall/gran and (x+, eq.~119) fix wall/gran/region; the walls from grainproof.walls.", "",
                r"\begin{tabular}{lrr}", r"quantity & grainproof & LAMMPS \\ \hline",
                f"final wall x+ (m) & {wg['walls']['x+']['position']!r} & {wl['walls']['x+']['position']!r} \\\\",
                f"final force on x+ (N) & {wg['walls']['x+']['force'][0]:.12e} & {wl['walls']['x+']['force'][0]:.12e} \\\\"]
        for i in range(3):
            tex.append(f"final $\\sigma_{{{'xyz'[i] * 2}}}$ (Pa) & {wg['stress'][i][i]:.10e} & {wl['stress'][i][i]:.10e} \\\\")
        tex.append(f"imposed strain & {wg['imposed'][0]!r} & {wl['imposed'][0]!r} \\\\")
        for s_ in ("bagi", "bestfit", "satake"):
            tex.append(f"{s_} $e_{{xx}}$ & {wg['strain'][s_][0][0]:.12e} & {wl['strain'][s_][0][0]:.12e} \\\\")
        tex += [r"\end{tabular}", ""]
    tex += ["See lammps-crosscheck.md for the sources of the deviations and the machine load.", r"\end{document}"]
    (out / "lammps-crosscheck.tex").write_text("\n".join(tex) + "\n")
    print("wrote", out / "lammps-crosscheck.md", out / "lammps-crosscheck.tex")


if __name__ == "__main__":
    main()
