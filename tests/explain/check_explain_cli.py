"""End-to-end check of `grainproof analyze --explain` (tests/explain/CMakeLists.txt): every explanation of this
build on a 2D MercuryDPM .data pair (a jittered hex packing of polydisperse disks, the current one under u = H x)
and on the periodic HCP run of tests/cli/periodic_x_compression.toml; Markdown and LaTeX carry the same numbers;
the bytes are deterministic; bad input exits 2 naming the option and value.
Mode `latex`: the LaTeX documents compile with pdflatex, among them 2D explanations with their picture
(--explain-figure: the SVG converted to PDF by rsvg-convert and \includegraphics'd) -- exit 77 (ctest SKIP_RETURN_CODE) with the reason when
pdflatex is not installed. Standard library only."""
import math
import random
import re
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "cli"))
from cli_checks import check, run, verdict  # noqa: E402


def packing(seed, n=8, p=6):
    rng = random.Random(seed)
    pts = []
    for j in range(p):
        for i in range(n):
            pts.append((2.0 * i + (j % 2) + rng.uniform(-0.35, 0.35) + 0.5, math.sqrt(3.0) * j + rng.uniform(-0.35, 0.35) + 0.5,
                        rng.uniform(0.85, 1.3)))
    return pts, (2.0 * n, math.sqrt(3.0) * p)


def write_mercury_2d(path, pts, box, t):
    lines = [f"{len(pts)} {t!r} 0 0 {box[0]!r} {box[1]!r}"] + [f"{x!r} {y!r} 0 0 {r!r} 0 0 0" for x, y, r in pts]
    path.write_text("\n".join(lines) + "\n")


def numbers(text, latex):
    if latex:
        text = text[text.index("\\begin{document}"):]
        text = re.sub(r"\\times 10\^\{([-+]?\d+)\}", r"e\1", text)
    return re.findall(r"\d+(?:\.\d+)?(?:e[-+]\d+)?", text)


def first_pair(md, header="| c | pair |"):
    rows = md[md.index(header):].split("\n")[2:]
    return [r.split("|")[2].strip().split(" ")[0] for r in rows if r.startswith("|")]


def main():
    import argparse
    ap = argparse.ArgumentParser()
    ap.add_argument("--grainproof", required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--mode", choices=["cli", "latex"], default="cli")
    a = ap.parse_args()
    g, work = a.grainproof, Path(a.work)
    if a.mode == "latex" and shutil.which("pdflatex") is None:
        print("SKIP: pdflatex is not installed (script/bootstrap installs TeX): the LaTeX explanations were not compiled")
        return 77
    if a.mode == "latex" and shutil.which("rsvg-convert") is None:
        print("SKIP: rsvg-convert is not installed (librsvg2-bin): the LaTeX explanations' pictures cannot be converted to PDF")
        return 77
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    pts, box = packing(3)
    H = [[-1e-3, 4e-4], [2e-4, 5e-4]]
    cur = [(x + H[0][0] * x + H[0][1] * y, y + H[1][0] * x + H[1][1] * y, r) for x, y, r in pts]
    A, B = work / "a.data", work / "b.data"
    write_mercury_2d(A, pts, box, 0.0)
    write_mercury_2d(B, cur, box, 1.0)
    d2 = ["--ref", str(A), "--cur", str(B), "--dimension", "2", "--boundary", "open"]
    rd = work / "run"
    run([g, "run", a.scene, "--out", str(rd), "-q"])
    d3 = ["--ref", f"{rd}:first", "--cur", f"{rd}:last"]

    docs = {}  # name -> (markdown, latex)

    def explain(name, args, expect=0):
        md = run([g, "analyze", *args], expect)
        tex = run([g, "analyze", *args, "--explain-format", "latex"], expect)
        if expect == 0:
            docs[name] = (md.stdout, tex.stdout)
            check(numbers(md.stdout, False) == numbers(tex.stdout, True), f"{name}: Markdown and LaTeX carry different numbers")
            check(tex.stdout.startswith("\\documentclass") and tex.stdout.rstrip().endswith("\\end{document}"), f"{name}: not a LaTeX document")
        return md

    whole = {}
    for kind in ["liao", "cambou", "cambou_delaunay"]:
        p = explain(f"2d_{kind}", [*d2, "--explain", kind])
        whole[kind] = p.stdout
        check("| c | pair |" in p.stdout and ("(eq. 39)" in p.stdout or "(eq. 40)" in p.stdout or "(eq. 41)" in p.stdout),
              f"2D {kind}: no whole-sum table with its equation number")
    edge = first_pair(whole["cambou_delaunay"])[0]
    contact = first_pair(whole["liao"])[0]
    p = explain("2d_bagi", [*d2, "--explain", "bagi", "--edge", edge])
    check("(eq. 20)" in p.stdout and "Delaunay triangles containing edge" in p.stdout, "2D bagi explanation")
    p = explain("2d_liao_pair", [*d2, "--explain", "liao", "--edge", contact])
    check("contribution" in p.stdout and "(eq. 40)" in p.stdout, "2D liao one contact")
    ok = False
    for c in first_pair(whole["liao"])[:10]:
        q = subprocess.run([g, "analyze", *d2, "--explain", "satake", "--edge", c], capture_output=True, text=True)
        if q.returncode == 0:
            explain("2d_satake", [*d2, "--explain", "satake", "--edge", c])
            check("(eq. 50)" in q.stdout and "(eq. 52)" in q.stdout, "2D satake explanation")
            ok = True
            break
    check(ok, "2D satake: none of the first 10 contacts is an edge of the regular triangulation?")
    p = explain("2d_bestfit", [*d2, "--explain", "bestfit", "--sphere", "5"])
    check("residual" in p.stdout, "2D bestfit")
    for kind, eq in [("kruyt_rothenburg", "(eq. 22)"), ("kuhn", "(eq. 25)"), ("cambou_dedecker", "(eq. 28)")]:
        p = explain(f"2d_{kind}", [*d2, "--explain", kind, "--cell", "2"])
        check(eq in p.stdout and "Sum over all" in p.stdout, f"2D {kind}: no step with {eq} or no sum over the cells")
        if a.mode == "latex":  # with its picture: the LaTeX includes FILE.pdf, written by rsvg-convert beside FILE.svg
            fig = work / f"fig_{kind}.svg"
            p = explain(f"2d_{kind}_figure", [*d2, "--explain", kind, "--cell", "2", "--explain-figure", str(fig)])
            check(fig.exists() and fig.with_suffix(".pdf").exists(), f"2D {kind} --explain-figure: {fig} or its .pdf not written")
            check(f"]({fig})" in p.stdout, f"2D {kind}: the Markdown does not link {fig}")
    if a.mode == "latex":
        fig = work / "fig_bagi.svg"
        explain("2d_bagi_figure", [*d2, "--explain", "bagi", "--edge", edge, "--explain-figure", str(fig)])
        check(fig.with_suffix(".pdf").exists(), f"2D bagi --explain-figure: {fig.with_suffix('.pdf')} not written")
    p = explain("3d_liao_pair", [*d3, "--explain", "liao", "--edge", "1-2"])
    check("exact: l^c / l = (1, 0, 0)" in p.stdout, "3D liao 1-2: the exact branch vector")
    explain("3d_cambou_delaunay", [*d3, "--explain", "cambou_delaunay"])
    p = explain("3d_bagi", [*d3, "--explain", "bagi", "--edge", "1-13", "--split", "thesis"])
    check("exact: d^{1-13}" in p.stdout, "3D bagi 1-13 (the thesis' 1-8)")
    explain("3d_satake", [*d3, "--explain", "satake", "--edge", "1-2"])
    explain("3d_bestfit", [*d3, "--explain", "bestfit", "--sphere", "5"])

    if a.mode == "latex":
        for name, (md, tex) in docs.items():
            if name.endswith("_figure"):
                check("\\includegraphics" in tex and "\\usepackage{graphicx}" in tex, f"{name}: the LaTeX has no picture")
            f = work / f"{name}.tex"
            f.write_text(tex)
            p = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", f.name], cwd=work, capture_output=True, text=True)
            check(p.returncode == 0 and (work / f"{name}.pdf").exists(), f"{name}.tex does not compile: {p.stdout[-1500:]}")
        return verdict("explain: every check passed")

    # deterministic bytes
    for args in ([*d2, "--explain", "cambou"], [*d3, "--explain", "bagi", "--edge", "1-13", "--split", "thesis", "--explain-format", "latex"]):
        x, y = run([g, "analyze", *args]), run([g, "analyze", *args])
        check(x.stdout == y.stdout, f"{' '.join(args)}: two runs printed different bytes")
    # bad input: exit 2, the option and value named
    for args, want in [([*d2, "--explain", "liao", "--edge", "1-999"], "--edge 1-999"),
                       ([*d2, "--explain", "bagi"], "--explain bagi needs --edge"),
                       ([*d3, "--explain", "liao", "--edge", "1-25"], "--edge 1-25: not a contact"),
                       ([*d3, "--explain", "kuhn"], "--explain kuhn: a 2D definition"),
                       ([*d2, "--explain", "cambou", "--explain-format", "html"], "--explain-format")]:
        p = run([g, "analyze", *args], 2)
        check(want in p.stderr, f"{' '.join(args)}: stderr {p.stderr.strip()!r} does not name {want!r}")
    return verdict("explain: every check passed")


if __name__ == "__main__":
    sys.exit(main())
