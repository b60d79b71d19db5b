#!/usr/bin/python3
"""Draws the figures of the validation reports from the data files `grainproof report` writes.

usage: plot.py --data reports/data --out reports/figures PAGE...

Reads DATA/PAGE.json ({"page", "figures": [{"id", "kind", "title", ...}]}), writes OUT/<id>.png for every
figure and prints one JSON object on stdout: {id: "drawn" or why it was not drawn}. Without matplotlib it
draws nothing and says why for every figure (exit 0: the report still builds). The PNGs are deterministic:
Agg backend, no software/date metadata, fixed size and dpi.
"""
import argparse
import json
import math
import os
import sys


def load(data_dir, pages):
    figures = []
    for page in pages:
        with open(os.path.join(data_dir, page + ".json"), encoding="utf-8") as f:
            figures.extend(json.load(f)["figures"])
    return figures


def finite(xs):
    return [x for x in xs if x is not None and math.isfinite(x)]


def volume_fraction_vs_N(plt, f):
    """Fig. 28 (Table 8) and the leave-out page: the volume fraction of each packing against N."""
    pts = sorted(f["points"], key=lambda p: p["N"])
    N = [p["N"] for p in pts]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(N, [p["exact"] for p in pts], "s", mfc="none", color="k", ms=8, label="exact theory")
    ax.plot(N, [p["simulated"] for p in pts], "o", color="C0", ms=4, label="grainproof")
    th = [(p["N"], p["thesis"]) for p in pts if p.get("thesis") is not None and math.isfinite(p["thesis"])]
    if th:
        ax.plot([t[0] for t in th], [t[1] for t in th], "^", color="C3", ms=6, label="thesis (printed)")
    for h in f.get("hlines", []):
        if math.isfinite(h["value"]):
            ax.axhline(h["value"], color="0.5", lw=0.8, ls="-.", label=h["label"])
    ax.set_xscale("log")
    ax.set_xlabel("number of spheres N")
    ax.set_ylabel("volume fraction (-)")
    ax.ticklabel_format(axis="y", useOffset=False)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7)
    return fig


def wall_volume_fraction(plt, f):
    """Fig. 26: the wall packings' volume fraction against N with the exact counting and the thesis' eq. 142."""
    pts = sorted(f["points"], key=lambda p: p["N"])
    N = [p["N"] for p in pts]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(N, [p["exact"] for p in pts], "-", color="0.6", lw=1, label="exact counting (eqs. 138-141)")
    ax.plot(N, [p["simulated"] for p in pts], "o", color="C0", ms=4, label="grainproof")
    th = [(p["N"], p["thesis_eq142"]) for p in pts if p.get("thesis_eq142") is not None]
    ax.plot([t[0] for t in th], [t[1] for t in th], "^", color="C3", ms=5, label="thesis eq. 142 at the same N")
    for h, style in ((f["limit"], "-."), (f["thesis_limit"], ":")):
        if h.get("value") is not None and math.isfinite(h["value"]):
            ax.axhline(h["value"], color="k" if style == "-." else "C3", lw=0.8, ls=style, label="%s: %.6g" % (h["label"], h["value"]))
    ys = [p["exact"] for p in pts]
    ax.set_ylim(min(ys) - 0.03, f["limit"]["value"] + 0.02)  # eq. 142 is negative at N = 48: keep the packings in view
    ax.set_xscale("log")
    ax.set_xlabel("number of spheres N")
    ax.set_ylabel("volume fraction (-)")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="lower right")
    return fig


def eta_N_vs_N(plt, f):
    """Fig. 27: volume fraction times N against N, the thesis' line (left) and ours (right)."""
    pts = sorted(f["points"], key=lambda p: p["N"])
    N = [p["N"] for p in pts]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
    xs = [0, max(N) * 1.05]
    for ax, line, who in ((a, f["thesis_line"], "thesis"), (b, f["exact_line"], "grainproof")):
        if who == "grainproof":
            ax.plot(N, [p["eta_N_exact"] for p in pts], "s", mfc="none", color="k", ms=7, label="exact counting (eqs. 138-141)")
            ax.plot(N, [p["eta_N_simulated"] for p in pts], "o", color="C0", ms=3.5, label="grainproof")
        ax.plot(xs, [line["slope"] * x + line["intercept"] for x in xs], "-" if who == "thesis" else "--",
                color="C3" if who == "thesis" else "C2", lw=1.2, label=line["label"])
        ax.text(0.05, 0.93, "y = %.4gx %s %.5g\nR$^2$ = %.6g" % (line["slope"], "-" if line["intercept"] < 0 else "+",
                abs(line["intercept"]), line["r_squared"]), transform=ax.transAxes, va="top", fontsize=8,
                bbox=dict(boxstyle="square", fc="white", ec="0.5"))
        ax.set_xlabel("number of spheres N")
        ax.set_title("thesis (Fig. 27)" if who == "thesis" else "grainproof", fontsize=9)
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7, loc="lower right")
    a.set_ylabel("volume fraction x N (-)")
    return fig


def wall_deficit(plt, f):
    """The wall deficit (periodic volume fraction minus the wall packing's) against 1/n."""
    pts = sorted(f["points"], key=lambda p: p["inv_n"])
    x = [p["inv_n"] for p in pts]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot([0.0] + x, [0.0] + [p["deficit_exact"] for p in pts], "-", color="0.6", lw=1,
            label="exact counting (eqs. 138-141); 0 at 1/n = 0")
    ax.plot(x, [p["deficit_simulated"] for p in pts], "o", color="C0", ms=4, label="grainproof")
    th = [(p["inv_n"], p["deficit_thesis_eq142"]) for p in pts if p.get("deficit_thesis_eq142") is not None]
    ax.plot([t[0] for t in th], [t[1] for t in th], "^", color="C3", ms=5, label="thesis eq. 142 at the same N")
    if f.get("thesis_limit_deficit") is not None:
        ax.plot([0.0], [f["thesis_limit_deficit"]], "v", color="C3", ms=6, mfc="none", label="thesis sec. 5.2.1 counting limit (printed)")
    ys = [p["deficit_exact"] for p in pts]
    top = max(ys) * 1.15
    ax.set_ylim(-0.01, top)  # eq. 142 runs off at small N (a negative volume fraction at the smallest N)
    off = [p for p in pts if p.get("deficit_thesis_eq142") is not None and p["deficit_thesis_eq142"] > top]
    if off:
        ax.text(0.98, 0.04, "off the scale, eq. 142: " + ", ".join("N = %d: %.3g" % (p["N"], p["deficit_thesis_eq142"])
                for p in sorted(off, key=lambda p: p["N"])), transform=ax.transAxes, ha="right", fontsize=7, color="C3")
    ax.set_xlim(left=-0.005)
    ax.set_xlabel("1 / n (n: spheres per row, Table 6)")
    ax.set_ylabel("periodic volume fraction - wall volume fraction (-)")
    ax.set_title("periodic limit %.6f (exact, with overlap)" % f["periodic_limit"], fontsize=9)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="upper left")
    return fig


def energies(plt, f):
    """Figs. 29-32: kinetic energy (log) and potential energy against time."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for i, run in enumerate(f["runs"]):
        t, ek, ep = run["t"], run["E_kin"], run["E_pot"]
        pos = [(ti, e) for ti, e in zip(t, ek) if e is not None and e > 0]
        if pos:
            a.semilogy([p[0] for p in pos], [p[1] for p in pos], "-", color="C%d" % i, lw=1, label=run["label"])
        b.plot(t, ep, "-", color="C%d" % i, lw=1, label=run["label"])
    a.set_xlabel("time t (s)"), a.set_ylabel("kinetic energy (J)"), a.grid(True, lw=0.3)
    b.set_xlabel("time t (s)"), b.set_ylabel("potential energy (J)"), b.grid(True, lw=0.3)
    b.ticklabel_format(axis="y", useOffset=False)
    b.legend(fontsize=7)
    return fig


def stress_strain(plt, f):
    """eqs. 156-158: each stress component against the imposed strain, the fitted line and the exact slopes (left);
    the same less the relaxed-theory line, where the affine line departs and the samples should stay at zero (right)."""
    eps = f["strain"]
    fig, (ax, rx) = plt.subplots(1, 2, figsize=(11, 4.6))
    styles = {"relaxed EMT (sec. 5.2.4)": ":", "affine EMT (eq. 79)": "-."}
    names = {"sigma_11": r"$\sigma_{11}$", "sigma_22": r"$\sigma_{22}$", "sigma_33": r"$\sigma_{33}$"}
    e = finite(eps)
    xs = [min(e), max(e)]
    mx = sum(e) / len(e)
    for i, c in enumerate(f["components"]):
        col = "C%d" % i
        nm = names.get(c["name"], c["name"])
        ax.plot(eps, c["stress"], "o", ms=2.5, color=col, label="%s grainproof" % nm)
        ax.plot(xs, [c["fit_slope"] * x + c["fit_intercept"] for x in xs], "-", color=col, lw=1,
                label="%s fit: slope %.5g Pa" % (nm, c["fit_slope"]))
        # the exact slopes through the mean point of the samples (only the slope is predicted)
        my = c["fit_slope"] * mx + c["fit_intercept"]
        for t in c["theory"]:
            ax.plot(xs, [my + t["slope"] * (x - mx) for x in xs], styles.get(t["label"], "--"), color=col, lw=1.2,
                    label="%s %s: %.5g Pa" % (nm, t["label"], t["slope"]))
        relaxed = [t for t in c["theory"] if t["label"].startswith("relaxed")]
        if relaxed:
            r = relaxed[0]["slope"]
            rx.plot(eps, [None if y is None else y - (my + r * (x - mx)) for x, y in zip(eps, c["stress"])], "o", ms=2,
                    color=col, label="%s grainproof" % nm)
            for t in c["theory"]:
                if t is not relaxed[0]:
                    rx.plot(xs, [(t["slope"] - r) * (x - mx) for x in xs], styles.get(t["label"], "--"), color=col,
                            lw=1.2, label="%s %s" % (nm, t["label"]))
    ax.set_xlabel("imposed strain (L - L0) / L0 (-)")
    ax.set_ylabel("stress (Pa, tension positive)")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=6)
    rx.axhline(0.0, color="k", lw=0.8, ls=":", label="relaxed EMT (sec. 5.2.4)")
    rx.set_xlabel("imposed strain (L - L0) / L0 (-)")
    rx.set_ylabel("stress less the relaxed-EMT line (Pa)")
    rx.grid(True, lw=0.3)
    rx.legend(fontsize=6)
    return fig


def table14_moduli(plt, f):
    """Table 14: n_1111, n_2222, n_3333 of the centre sub-cell against the divisions per axis."""
    comps = [k for k in ("n1111", "n2222", "n3333") if k in f["components"]]
    fig, axes = plt.subplots(1, len(comps), figsize=(11, 4), sharey=True)
    if len(comps) == 1:
        axes = [axes]
    for ax, k in zip(axes, comps):
        pts = sorted(f["components"][k], key=lambda p: p["divisions"])
        d = [p["divisions"] for p in pts]
        # 0 divisions is the whole wall packing (its own contact count), the sub-cells see the lattice: no line between
        sub = [p for p in pts if p["divisions"] > 0]
        ax.plot([p["divisions"] for p in sub], [p["exact"] for p in sub], "s-", mfc="none", color="k", ms=7, lw=0.8,
                label="exact EMT of the lattice (eq. 79)")
        whole = [p for p in pts if p["divisions"] == 0]
        ax.plot([0] * len(whole), [p["exact"] for p in whole], "D", mfc="none", color="k", ms=6,
                label="exact, whole wall packing (its contacts)")
        ax.plot(d, [p["grainproof"] for p in pts], "o", color="C0", ms=4, label="grainproof")
        th = [(p["divisions"], p["thesis"]) for p in pts if p.get("thesis") is not None]
        ax.plot([t[0] for t in th], [t[1] for t in th], "^--", color="C3", ms=5, lw=0.6, label="thesis (Table 14)")
        ax.set_title("$n_{%s}$" % k[1:], fontsize=10)
        ax.set_xlabel("divisions per axis (Table 14 'div.')")
        ax.set_xticks(d)
        ax.grid(True, lw=0.3)
    axes[0].set_ylabel("$n_{iiii}$ = $C_{iiii}$ 2 $V_{cell}$ / (k $N_{cell}$ $l^2$) (-)")
    axes[0].legend(fontsize=7)
    return fig


def grouped_bars(plt, f):
    """Table 23: a row of panels per strain definition, the periodic and the wall packings side by side (their errors
    differ by two orders), per packing and direction the thesis, grainproof and exact bars."""
    defs = []
    for g in f["groups"]:
        for b in g["bars"]:
            if b["definition"] not in defs:
                defs.append(b["definition"])
    kinds = []  # the boundary of each group: its label's first word (P periodic, W walls)
    for g in f["groups"]:
        k = g["label"].split()[0]
        if k not in kinds:
            kinds.append(k)
    fig, axes = plt.subplots(len(defs), len(kinds), figsize=(11, 2.8 * len(defs) + 0.8), squeeze=False,
                             gridspec_kw={"width_ratios": [1] * len(kinds)})
    colours = {"thesis": "C3", "grainproof": "C0", "exact": "0.35"}
    labels = {"thesis": "thesis (Table 23)", "grainproof": "grainproof", "exact": "exact prediction"}
    width = 0.8 / len(f["series"])
    for row, d in enumerate(defs):
        for col, k in enumerate(kinds):
            ax = axes[row][col]
            groups = [g for g in f["groups"] if g["label"].split()[0] == k]
            missing = []
            for j, s in enumerate(f["series"]):
                xs, ys = [], []
                for i, g in enumerate(groups):
                    b = next((b for b in g["bars"] if b["definition"] == d), None)
                    v = None if b is None else b.get(s)
                    xi = i + (j - (len(f["series"]) - 1) / 2.0) * width
                    if v is None:
                        missing.append(xi)
                    else:
                        xs.append(xi), ys.append(v)
                ax.bar(xs, ys, width, color=colours.get(s, "C%d" % j))
                # a mark at each bar's top, so that a value of 0 is seen as 0 and not as a missing bar
                ax.plot(xs, ys, "_", color=colours.get(s, "C%d" % j), ms=width * 40, mew=2)
            if missing:
                ax.plot(missing, [0.0] * len(missing), "x", color="0.35", ms=5)
            ax.axhline(0.0, color="k", lw=0.6)
            ax.set_title("%s, %s" % (d, {"P": "periodic", "W": "walls"}.get(k, k)), fontsize=9, loc="left")
            ax.grid(True, axis="y", lw=0.3)
            ax.set_xticks(range(len(groups)))
            ax.set_xticklabels([g["label"] for g in groups] if row == len(defs) - 1 else [], rotation=45, ha="right")
            if col == 0:
                ax.set_ylabel(f["ylabel"], fontsize=8)
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles = [Patch(color=colours.get(s, "C%d" % j), label=labels.get(s, s)) for j, s in enumerate(f["series"])]
    handles.append(Line2D([], [], ls="none", marker="x", color="0.35", label="no exact prediction (the case's reference is 0)"))
    fig.legend(handles=handles, fontsize=8, ncol=len(handles), loc="upper center")
    fig.supxlabel("packing (P: periodic, W: walls), number of spheres, direction of compression", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.95))  # room for the legend above the panels
    fig.gp_laid_out = True
    return fig


KINDS = {"volume_fraction_vs_N": volume_fraction_vs_N, "wall_volume_fraction": wall_volume_fraction, "eta_N_vs_N": eta_N_vs_N,
         "wall_deficit": wall_deficit, "energies": energies, "stress_strain": stress_strain, "table14_moduli": table14_moduli,
         "grouped_bars": grouped_bars}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("pages", nargs="*")
    args = ap.parse_args()
    figures = load(args.data, args.pages)
    status = {}
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except Exception as e:  # no matplotlib: the report says so
        for f in figures:
            status[f["id"]] = "matplotlib is not available to %s (%s: %s)" % (sys.executable, type(e).__name__, e)
        print(json.dumps(status, sort_keys=True))
        return 0
    matplotlib.rcParams.update({"svg.hashsalt": "grainproof", "path.simplify": False, "font.size": 9})
    os.makedirs(args.out, exist_ok=True)
    for f in figures:
        draw = KINDS.get(f["kind"])
        if draw is None:
            status[f["id"]] = "plot.py knows no figure kind '%s'" % f["kind"]
            continue
        try:
            fig = draw(plt, f)
            if not getattr(fig, "gp_laid_out", False):
                fig.tight_layout()
            fig.savefig(os.path.join(args.out, f["id"] + ".png"), dpi=100, metadata={"Software": None})
            plt.close(fig)
            status[f["id"]] = "drawn"
        except Exception as e:  # one bad figure does not stop the others
            status[f["id"]] = "plot.py failed: %s: %s" % (type(e).__name__, e)
            plt.close("all")
    print(json.dumps(status, sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
