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

  /usr/bin/python3 studies/error_vs_runtime/error_vs_runtime.py --grainproof build/release/lib/cli/grainproof
  /usr/bin/python3 studies/error_vs_runtime/error_vs_runtime.py --grid full ...      # the whole product (hours)
  /usr/bin/python3 studies/error_vs_runtime/error_vs_runtime.py --figure-only        # redraw the figure only

Writes the measurements (reports/data/error-vs-runtime/measurements.json) and the figure
(reports/error-vs-runtime.png); the page reports/error-vs-runtime.{md,tex} is written by `grainproof report` from
that file and reports/data/error-vs-runtime/discussion.md (the paragraph that reads the tables, by hand).
The contact time t_c (eq. 117) and the branch length l come from `grainproof theory --json`.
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

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = "scenes/table23/P_1000_x.toml"
DATA = os.path.join(ROOT, "reports/data/error-vs-runtime/measurements.json")
SIZES = {48: (3, 2, 2), 384: (6, 4, 4), 3000: (15, 5, 10), 64000: (40, 20, 20)}  # N = 4 n p q


def material(binary):
    """The scene's material is the thesis' (Tables 13, 15): t_c of eq. 117, l and delta from `grainproof theory --json`."""
    doc = json.loads(subprocess.run([binary, "theory", "--json"], stdout=subprocess.PIPE, check=True, text=True).stdout)
    tp = doc["thesis_parameters"]
    return {"t_c": tp["t_c"]["value"], "branch": tp["branch"]["value"], "overlap": tp["overlap"]["value"]}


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


def step(s, t_c):
    """t_c/dt_div, shortened by < 1/(2 steps) so that the loading half period is a whole number of steps: the
    runner's strain_imposed is the boundary motion at exactly the half period (eq. 119), and a run that stops
    up to dt/2 short of it sees (pi tau/T)^2 less, 4e-7 at t_c/10 and T = 4 ms (the first grid's finding)."""
    half = s["period"] / 2
    return half / math.ceil(half / (t_c / s["dt_div"]))


def case_text(name, s, mat):
    n, p, q = SIZES[s["N"]]
    L0 = n * mat["branch"]  # x edge of the periodic HCP n x 2p x 2q: n branch lengths
    dt = step(s, mat["t_c"])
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
    mat = material(binary)
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        cases = os.path.join(tmp, "cases")
        os.makedirs(cases)
        names = []
        for i, s in enumerate(settings):
            name = f"ev_{i:03d}"
            names.append(name)
            with open(os.path.join(cases, name + ".toml"), "w") as f:
                f.write(case_text(name, s, mat))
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


def figure(data, out_dir):
    """reports/error-vs-runtime.png: the error of each observable against its run time, every setting a marker."""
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



def page_inputs(mat):
    """What the page (lib/report/error_vs_runtime_page.cpp) reads besides the rows: the scene, the base setting and the
    observables with their references."""
    return {"scene": SCENE, "overlap": mat["overlap"], "base": BASE}, [
        {"key": k, "observable": o, "reference": r} for k, o, r, _ in OBSERVABLES]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--grainproof", default=os.path.join(ROOT, "build/release/lib/cli/grainproof"))
    ap.add_argument("--grid", choices=["quick", "full"], default="quick")
    ap.add_argument("--out", default=os.path.join(ROOT, "reports"), help="where the figure goes (default reports)")
    ap.add_argument("--data", default=DATA, help="the measurements (default reports/data/error-vs-runtime/measurements.json)")
    ap.add_argument("--figure-only", action="store_true", help="redraw the figure from the saved measurements, run nothing")
    args = ap.parse_args()
    if args.figure_only:
        with open(args.data) as f:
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
        meta, observables = page_inputs(material(args.grainproof))
        data = {"meta": {"grid": args.grid, "seconds": secs, "uptime_before": up0, "uptime_after": up1,
                         "machine": f"{os.cpu_count()} cores, {cpu}", **meta}, "observables": observables, "rows": rows}
        os.makedirs(os.path.dirname(args.data), exist_ok=True)
        with open(args.data, "w") as f:
            json.dump(data, f, indent=1)
    figure(data, args.out)


if __name__ == "__main__":
    main()
