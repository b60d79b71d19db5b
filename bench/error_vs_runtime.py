#!/usr/bin/python3
"""Error against run time (issue 5): the periodic compression of the HCP (Table 23 P_1000_x scene,
eq. 119 on x+), measured by `grainproof verify` over a grid of settings:

  dt          t_c/10 ... t_c/200 (eq. 117), each shortened to divide the loading half period
  precision   double, quad, mpfr50
  N           48 ... 64000 (periodic HCP n x 2p x 2q)
  period      the loading period of eq. 119 (the half period is the loading time)
  strain      the imposed strain amplitude/L0 (geometric nonlinearity is O(strain))

Observables, each against its exact prediction (verify/cases/README.md):
  C11     slope_11 against theory emt_prestressed/stress_strain_relaxed_voigt (relaxed Cauchy tangent)
  Bagi    strain_bagi_11 (eq. 21) against the imposed strain
  Satake  strain_satake_11 (eq. 56) against the imposed strain
  best-fit strain_bestfit_11 (eqs. 30-33) against E (1 + S lever), S the exact internal shift

Wall-clock time of an observable = the runner's stages that produce it (engine setup + dynamics, plus
its own tessellation / fit stage); scene parsing and the exact theory (computed once) are left out.

  /usr/bin/python3 bench/error_vs_runtime.py --grainproof build/release/lib/cli/grainproof
  /usr/bin/python3 bench/error_vs_runtime.py --grid full ...      # the whole product (hours)
  /usr/bin/python3 bench/error_vs_runtime.py --from-json bench/error_vs_runtime.json   # re-render only

Writes reports/error-vs-runtime.{md,tex,png} and the raw measurements (bench/error_vs_runtime.json).
"""
import argparse
import itertools
import json
import math
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = "scenes/table23/P_1000_x.toml"
# The scene's material (Tables 13, 15): t_c of eq. 117 for a sphere pair, m12 = m/2.
RADIUS, OVERLAP, DENSITY, STIFFNESS, DASHPOT = 1.07e-3, 1e-6, 2000.0, 1e5, 4e-2
BRANCH = 2 * RADIUS - OVERLAP
SIZES = {48: (3, 2, 2), 384: (6, 4, 4), 3000: (15, 5, 10), 64000: (40, 20, 20)}  # N = 4 n p q


def contact_time():
    m12 = DENSITY * 4.0 / 3.0 * math.pi * RADIUS ** 3 / 2
    eta0 = DASHPOT / (2 * m12)
    return math.pi / math.sqrt(STIFFNESS / m12 - eta0 ** 2)  # eq. 117


OBSERVABLES = [
    ("C11", "slope_11", "theory('emt_prestressed/stress_strain_relaxed_voigt/0/0') * k / l", None),
    ("Bagi", "strain_bagi_11", "strain_imposed", "strain bagi"),
    ("Satake", "strain_satake_11", "strain_imposed", "strain satake"),
    ("best-fit", "strain_bestfit_11", "strain_imposed * (1 + theory('emt_prestressed/internal_shift/0/0') * bestfit_lever_11)", "strain bestfit"),
]

BASE = {"N": 48, "precision": "double", "dt_div": 50, "period": 0.004, "strain": 1.5e-6}


def grid(kind):
    """The settings: one axis at a time around BASE (quick), or the whole product (full)."""
    out = []

    def add(**kw):
        s = dict(BASE, **kw)
        if s not in out:
            out.append(s)

    if kind == "full":
        for N, p, r, T, e in itertools.product(SIZES, ["double", "quad", "mpfr50"], [10, 20, 50, 100, 200],
                                               [0.001, 0.004, 0.016, 0.064], [1.5e-6, 1.5e-8]):
            add(N=N, precision=p, dt_div=r, period=T, strain=e)
        return out
    add()
    for r in [10, 20, 100, 200]:
        add(dt_div=r)
    for T in [0.001, 0.002, 0.008, 0.016, 0.032, 0.064]:
        add(period=T)
    for e in [1.5e-5, 1.5e-7, 1.5e-8]:
        add(strain=e, period=0.064)
    add(period=0.064)
    for N in [384, 3000, 64000]:
        add(N=N)
    add(precision="quad")
    add(precision="mpfr50")
    # combinations aimed at 1e-6: long period, small strain, coarse and fine dt, double and quad
    for r in [10, 50, 200]:
        add(period=0.064, strain=1.5e-8, dt_div=r)
    add(period=0.016, strain=1.5e-8, precision="quad")
    add(period=0.016, strain=1.5e-7, dt_div=10)
    add(period=0.016, strain=1.5e-8, dt_div=10)
    return out


def step(s):
    """t_c/dt_div, shortened by < 1/(2 steps) so that the loading half period is a whole number of steps: the
    runner's strain_imposed is the boundary motion at exactly the half period (eq. 119), and a run that stops
    up to dt/2 short of it sees (pi tau/T)^2 less, 4e-7 at t_c/10 and T = 4 ms (the first grid's finding)."""
    half = s["period"] / 2
    return half / math.ceil(half / (contact_time() / s["dt_div"]))


def case_text(name, s):
    n, p, q = SIZES[s["N"]]
    L0 = n * BRANCH  # x edge of the periodic HCP n x 2p x 2q: n branch lengths
    dt = step(s)
    lines = [
        f'name = "{name}"',
        'title = "error against run time: one setting"',
        'where = "issue 5 error against run time"',
        'report = "error-vs-runtime"',
        'labels = ["full"]',
        "",
        "[[run]]",
        f'scene = "{SCENE}"',
        "",
        "[setup]",
        "samples = 201",
        "",
        "[setup.override]",
        f'"packing.n" = {n}',
        f'"packing.p" = {p}',
        f'"packing.q" = {q}',
        f'"load.amplitude" = {s["strain"] * L0!r}',
        f'"load.period" = {s["period"]!r}',
        f'"run.duration" = {s["period"] / 2!r}',
        f'"run.dt" = {dt!r}',
        f'"run.precision" = "{s["precision"]}"',
    ]
    for _, obs, ref, _ in OBSERVABLES:
        lines += ["", "[[check]]", f'observable = "{obs}"', f'reference = "{ref}"', "tolerance = 1e300",
                  'reason = "study: the deviation is measured and reported, not judged"']
    return "\n".join(lines) + "\n"


def label(s):
    return f'N={s["N"]} {s["precision"]} t_c/{s["dt_div"]} T={s["period"]:g} s strain={s["strain"]:.1e}'


def measure(binary, settings):
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        cases = os.path.join(tmp, "cases")
        os.makedirs(cases)
        names = []
        for i, s in enumerate(settings):
            name = f"ev_{i:03d}"
            names.append(name)
            with open(os.path.join(cases, name + ".toml"), "w") as f:
                f.write(case_text(name, s))
        # one process for the whole grid: the exact theory is computed once (it is cached per overlap)
        proc = subprocess.run([binary, "verify", "--cases", cases, "--root", ROOT, "--json"], stdout=subprocess.PIPE,
                              stderr=None, text=True)
        if proc.returncode not in (0, 1):
            sys.exit(f"grainproof verify failed (exit {proc.returncode})")
        by_name = {r["name"]: r for r in json.loads(proc.stdout)}
    for name, s in zip(names, settings):
        r = by_name[name]
        if r.get("failure"):
            sys.exit(f"{name} ({label(s)}): {r['failure']}")
        run = r["runs"][0]
        stages = {st["name"]: st["seconds"] for st in run["stages"]}
        base_t = sum(t for k, t in stages.items() if k.startswith("engine setup") or k == "dynamics")
        row = dict(s, steps=run["steps"], dt=run["dt"], errors={}, seconds={})
        for (key, obs, _, stage), c in zip(OBSERVABLES, r["checks"]):
            assert c["observable"] == obs
            extra = sum(t for k, t in stages.items() if stage and k.startswith(stage + " "))
            row["errors"][key] = abs(c["deviation"])
            row["seconds"][key] = base_t + extra
        results.append(row)
    return results


def cheapest(rows, key, target):
    ok = [r for r in rows if r["errors"][key] <= target]
    return min(ok, key=lambda r: r["seconds"][key]) if ok else None


def fmt_e(x):
    return "0" if x == 0 else f"{x:.2e}"


def tex_escape(s):
    out = s.replace("\\", r"\textbackslash{}")
    for c in "_%&#$":
        out = out.replace(c, "\\" + c)
    return out.replace("^", r"\textasciicircum{}").replace("~", r"\textasciitilde{}")


def render(data, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = data["rows"]
    png = os.path.join(out_dir, "error-vs-runtime.png")
    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    colours = {"double": "tab:blue", "quad": "tab:orange", "mpfr50": "tab:green"}
    markers = {48: "o", 384: "s", 3000: "^", 64000: "D"}
    nonzero = [r["errors"][k] for r in rows for k, _, _, _ in OBSERVABLES if r["errors"][k] > 0]
    floor = min(nonzero, default=1e-18) / 10  # an exact zero is drawn a decade below the smallest error
    for ax, (key, obs, _, _) in zip(axes.flat, OBSERVABLES):
        for r in rows:
            ax.scatter(r["seconds"][key], r["errors"][key] or floor, c=colours[r["precision"]], marker=markers[r["N"]],
                       s=20 + 8 * math.log(r["dt_div"], 2), alpha=0.8, edgecolors="k", linewidths=0.3)
        for t, ls in [(1e-3, "--"), (1e-6, ":")]:
            ax.axhline(t, color="grey", ls=ls, lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"{key} ({obs})")
        ax.set_xlabel("wall-clock time (s)")
        ax.set_ylabel("|relative error|")
        ax.grid(True, which="major", lw=0.3)
    handles = [plt.Line2D([], [], ls="", marker="o", color=c, label=p) for p, c in colours.items()]
    handles += [plt.Line2D([], [], ls="", marker=m, color="grey", label=f"N = {n}") for n, m in markers.items()]
    fig.legend(handles=handles, loc="lower center", ncol=7, fontsize=8)
    fig.suptitle("Error against run time: periodic HCP under eq. 119 compression (marker size grows with t_c/dt)")
    fig.tight_layout(rect=(0, 0.05, 1, 0.96))
    fig.savefig(png, dpi=100, metadata={"Software": None})  # no tool version or date in the file
    plt.close(fig)

    meta = data["meta"]
    md, tex = [], []
    md += ["# Error against run time", "",
           "The periodic compression of the HCP (scene `" + SCENE + "`, eq. 119 on x+, Table 15 material, overlap "
           f"{OVERLAP:g} m), measured with `grainproof verify` by `bench/error_vs_runtime.py`. Each observable "
           "against its exact prediction:", "",
           "- **C11**: the stress-strain slope `slope_11` (eq. 11, least squares over the loading half period) against "
           "the relaxed Cauchy tangent of the pre-stressed crystal, `theory('emt_prestressed/stress_strain_relaxed_voigt/0/0')`;",
           "- **Bagi** (eq. 21) and **Satake** (eq. 56) strain `e_11` over all spheres against the imposed strain;",
           "- **best-fit** (eqs. 30-33) against the exact `E (1 + S_11 lever_1)`, S the internal shift.", "",
           "Time = the runner's stages that produce the observable (engine setup + dynamics, and for a strain its "
           "tessellation or fit); scene parsing and the exact theory are left out. dt = t_c/r (eq. 117) is shortened "
           "by less than half a step over the run so that the loading half period is a whole number of steps (the "
           "reference `strain_imposed` is the boundary motion at exactly the half period; a run that stops up to "
           "dt/2 short of it sees (pi tau/T)^2 less: 4e-7 at t_c/10, T = 4 ms). One axis is varied at a time "
           "around the base setting " + label(BASE) + ", plus combinations aimed at 1e-6.", "",
           f"Grid `{meta['grid']}`: {len(rows)} settings in {meta['seconds']:.0f} s wall-clock on {meta['machine']}; "
           f"load before: `{meta['uptime_before']}`, after: `{meta['uptime_after']}` (a shared 2-core machine: "
           "times are upper bounds on a quiet one).", "",
           "![error against run time](error-vs-runtime.png)", ""]
    tex += [r"\documentclass[a4paper,10pt]{article}", r"\usepackage[margin=1.8cm]{geometry}", r"\usepackage{graphicx}",
            r"\usepackage{booktabs}", r"\usepackage{longtable}", r"\begin{document}", r"\section*{Error against run time}",
            tex_escape("The periodic compression of the HCP (scene " + SCENE + ", eq. 119 on x+), measured with grainproof "
                       "verify by bench/error_vs_runtime.py: C11 (slope of eq. 11) against the relaxed Cauchy tangent; "
                       "Bagi (eq. 21), Satake (eq. 56) against the imposed strain; best-fit (eqs. 30-33) against "
                       "E(1 + S lever). Time = engine setup + dynamics (+ the observable's own tessellation or fit). "
                       f"Base setting: {label(BASE)}. Grid {meta['grid']}: {len(rows)} settings in {meta['seconds']:.0f} s "
                       f"on {meta['machine']}; load before: {meta['uptime_before']}; after: {meta['uptime_after']}."), "",
            r"\begin{center}\includegraphics[width=\textwidth]{error-vs-runtime.png}\end{center}"]

    md += ["## Recommendation", "", "| observable | cheapest setting to 1e-3 | time (s) | cheapest setting to 1e-6 | time (s) |",
           "|---|---|---|---|---|"]
    tex += [r"\subsection*{Recommendation}", r"\begin{tabular}{lllll}\toprule",
            r"observable & cheapest to $10^{-3}$ & time (s) & cheapest to $10^{-6}$ & time (s)\\\midrule"]
    for key, _, _, _ in OBSERVABLES:
        cells = []
        for t in (1e-3, 1e-6):
            c = cheapest(rows, key, t)
            cells += [label(c), f"{c['seconds'][key]:.3g}"] if c else ["not reached in this grid", "-"]
        md.append(f"| {key} | {cells[0]} | {cells[1]} | {cells[2]} | {cells[3]} |")
        tex.append(tex_escape(f"{key} & {cells[0]} & {cells[1]} & {cells[2]} & {cells[3]}") + r"\\")
    tex += [r"\bottomrule\end{tabular}", ""]
    md += ["", data.get("discussion", ""), ""]
    if data.get("discussion"):
        tex += [tex_escape(data["discussion"]), ""]

    for key, obs, ref, _ in OBSERVABLES:
        md += [f"## {key}: `{obs}` against `{ref}`", "",
               "| N | precision | dt | period (s) | strain | steps | relative error | time (s) |", "|---|---|---|---|---|---|---|---|"]
        tex += [r"\subsection*{" + tex_escape(f"{key}: {obs}") + "}",
                r"\begin{longtable}{rlllrrrr}\toprule",
                r"N & precision & dt & period (s) & strain & steps & rel.\ error & time (s)\\\midrule"]
        for r in sorted(rows, key=lambda r: r["seconds"][key]):
            cells = [str(r["N"]), r["precision"], f"t_c/{r['dt_div']}", f"{r['period']:g}", f"{r['strain']:.1e}", str(r["steps"]),
                     fmt_e(r["errors"][key]), f"{r['seconds'][key]:.3g}"]
            md.append("| " + " | ".join(cells) + " |")
            cells[2] = f"$t_c/{r['dt_div']}$"
            tex.append(" & ".join(cells) + r"\\")
        md.append("")
        tex += [r"\bottomrule\end{longtable}", ""]

    md += ["## How to run", "",
           "    /usr/bin/python3 bench/error_vs_runtime.py --grainproof build/release/lib/cli/grainproof            # this grid",
           "    /usr/bin/python3 bench/error_vs_runtime.py --grainproof build/release/lib/cli/grainproof --grid full  # the product",
           "    /usr/bin/python3 bench/error_vs_runtime.py --from-json bench/error_vs_runtime.json                   # re-render", "",
           "The full grid is the product N in {48, 384, 3000, 64000} x {double, quad, mpfr50} x t_c/{10, 20, 50, 100, 200} x "
           "period {0.001, 0.004, 0.016, 0.064} s x strain {1.5e-6, 1.5e-8} (480 settings; mpfr50 at N = 64000 and "
           "period 0.064 s alone is ~ 1e10 particle-steps, days on 2 cores): run it on a larger machine or restrict it.", ""]
    tex += [r"\subsection*{How to run}", tex_escape("/usr/bin/python3 bench/error_vs_runtime.py --grainproof "
            "build/release/lib/cli/grainproof [--grid full]; --from-json bench/error_vs_runtime.json re-renders."),
            r"\end{document}", ""]
    with open(os.path.join(out_dir, "error-vs-runtime.md"), "w") as f:
        f.write("\n".join(md))
    with open(os.path.join(out_dir, "error-vs-runtime.tex"), "w") as f:
        f.write("\n".join(tex))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--grainproof", default=os.path.join(ROOT, "build/release/lib/cli/grainproof"))
    ap.add_argument("--grid", choices=["quick", "full"], default="quick")
    ap.add_argument("--out", default=os.path.join(ROOT, "reports"))
    ap.add_argument("--raw", default=os.path.join(ROOT, "bench/error_vs_runtime.json"))
    ap.add_argument("--from-json", help="re-render the pages from saved measurements, run nothing")
    ap.add_argument("--discussion", help="a text file with the discussion paragraph for the pages")
    args = ap.parse_args()
    if args.from_json:
        with open(args.from_json) as f:
            data = json.load(f)
    else:
        settings = grid(args.grid)
        up0 = subprocess.run(["uptime"], stdout=subprocess.PIPE, text=True).stdout.strip()
        t0 = time.time()
        rows = measure(args.grainproof, settings)
        secs = time.time() - t0
        up1 = subprocess.run(["uptime"], stdout=subprocess.PIPE, text=True).stdout.strip()
        cpu = "unknown CPU"
        try:
            with open("/proc/cpuinfo") as f:
                cpu = next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
        except (OSError, StopIteration):
            pass
        data = {"meta": {"grid": args.grid, "seconds": secs, "uptime_before": up0, "uptime_after": up1,
                         "machine": f"{os.cpu_count()} cores, {cpu}"}, "rows": rows}
        with open(args.raw, "w") as f:
            json.dump(data, f, indent=1)
    if args.discussion:
        with open(args.discussion) as f:
            data["discussion"] = f.read().strip()
        if args.from_json:
            with open(args.from_json, "w") as f:
                json.dump(data, f, indent=1)
    render(data, args.out)


if __name__ == "__main__":
    main()
