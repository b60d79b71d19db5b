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
    """Table 6 / Figs. 26-27 and Table 8 / Fig. 28: against N, and against 1/N where eq. 142 is a line."""
    pts = sorted(f["points"], key=lambda p: p["N"])
    N = [p["N"] for p in pts]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, inv in zip(axes, (False, True)):
        x = [1.0 / n for n in N] if inv else N
        curve = sorted(f.get("exact_curve", []), key=lambda c: c["N"])
        if curve:
            cx = [1.0 / c["N"] if inv else c["N"] for c in curve]
            ax.plot(cx, [c["value"] for c in curve], "-", color="0.6", lw=1, label="exact counting (eqs. 138-141)")
        ax.plot(x, [p["exact"] for p in pts], "s", mfc="none", color="k", ms=7, label="exact theory")
        ax.plot(x, [p["simulated"] for p in pts], "o", color="C0", ms=4, label="grainproof")
        th = [(xi, p["thesis"]) for xi, p in zip(x, pts) if "thesis" in p and p["thesis"] is not None]
        if th and not f["lines"]:
            ax.plot([t[0] for t in th], [t[1] for t in th], "^", color="C3", ms=5, label="thesis (printed)")
        lo, hi = min(N), max(N)
        for i, line in enumerate(f["lines"]):
            if not (math.isfinite(line["slope"]) and math.isfinite(line["intercept"])):
                continue
            # eq. 142: eta N = slope N + intercept, i.e. eta = slope + intercept / N
            ns = [lo * (hi / lo) ** (k / 200.0) for k in range(201)]
            if inv:
                ns = ns + [1e12]
            xs = [1.0 / n if inv else n for n in ns]
            ax.plot(xs, [line["slope"] + line["intercept"] / n for n in ns], "--" if i == 0 else ":",
                    color="C3" if i == 0 else "C2", lw=1.2, label=line["label"])
        for h in f["hlines"]:
            if math.isfinite(h["value"]):
                ax.axhline(h["value"], color="k", lw=0.8, ls="-.", label=h["label"])
        if inv:
            ax.set_xlabel("1 / N")
            ax.set_xlim(left=0)
        else:
            ax.set_xscale("log")
            ax.set_xlabel("N")
        ys = finite([p["exact"] for p in pts] + [p["simulated"] for p in pts] + [h["value"] for h in f["hlines"]] +
                    [p.get("thesis") for p in pts])
        pad = 0.08 * (max(ys) - min(ys)) + 1e-3
        ax.set_ylim(min(ys) - pad, max(ys) + pad)  # eq. 142 falls below zero at small N: keep the data in view
        ax.set_ylabel("volume fraction")
        ax.grid(True, lw=0.3)
    axes[0].legend(fontsize=7, loc="lower right")
    fig.suptitle(f["title"])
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
    a.set_xlabel("t (s)"), a.set_ylabel("kinetic energy (J)"), a.grid(True, lw=0.3)
    b.set_xlabel("t (s)"), b.set_ylabel("potential energy (J)"), b.grid(True, lw=0.3)
    b.ticklabel_format(axis="y", useOffset=False)
    b.legend(fontsize=7)
    fig.suptitle(f["title"])
    return fig


def stress_strain(plt, f):
    """eqs. 156-158: each stress component against the imposed strain, the fitted line and the exact slopes."""
    eps = f["strain"]
    fig, ax = plt.subplots(figsize=(7, 5))
    styles = {"relaxed theory": ":", "affine theory": "-."}
    for i, c in enumerate(f["components"]):
        col = "C%d" % i
        ax.plot(eps, c["stress"], "o", ms=2.5, color=col, label="%s (grainproof)" % c["name"])
        e = finite(eps)
        xs = [min(e), max(e)]
        ax.plot(xs, [c["fit_slope"] * x + c["fit_intercept"] for x in xs], "-", color=col, lw=1,
                label="fit: slope %.6g Pa" % c["fit_slope"])
        # the exact slopes through the mean point of the samples (only the slope is predicted)
        mx = sum(e) / len(e)
        my = c["fit_slope"] * mx + c["fit_intercept"]
        for t in c["theory"]:
            ax.plot(xs, [my + t["slope"] * (x - mx) for x in xs], styles.get(t["label"], "--"), color=col, lw=1,
                    label="%s: %.6g Pa" % (t["label"], t["slope"]))
    ax.set_xlabel("imposed strain (L - L0) / L0")
    ax.set_ylabel("stress (Pa, tension positive)")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=6)
    ax.set_title(f["title"], fontsize=9)
    return fig


KINDS = {"volume_fraction_vs_N": volume_fraction_vs_N, "energies": energies, "stress_strain": stress_strain}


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
