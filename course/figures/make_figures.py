"""The course's figures, drawn by grainproof from real snapshots (`grainproof analyze --svg`). Writes the input
snapshots (MercuryDPM 2D .data pairs, from seeded generators) into --data and the figures into --out; without
arguments, into course/figures/data/ and course/figures/ beside this script. The ctest cli.analyze_svg runs it into
a scratch folder and compares every byte with the committed files, so a figure cannot go stale.

The lessons' figures (LESSONS below) are drawn from DEM runs of the lessons' own scenes (course/data/<slug>/): each
scene is run by `grainproof run` into a temporary folder and its first and last snapshots drawn by `grainproof
analyze --svg`; the lesson shows the same two commands and compares its picture with the committed file (`cmp`),
so its ctest (course.lesson.<slug>) fails when a figure is stale. A new lesson adds a row to LESSONS, or to the
LESSONS_* dict of a course/figures/lessons_*.py of its own (merged by more_lessons()).

    /usr/bin/python3 course/figures/make_figures.py --grainproof build/release/lib/cli/grainproof

Standard library only."""
import argparse
import importlib
import math
import random
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent


def hex2d(n, p, seed, a=1.0, delta=0.02, jitter=0.03):
    """The hex2d lattice (n disks per row, p rows, radius a, spacing 2a - delta), each center moved by up to
    +-jitter per axis: a lattice whose Delaunay triangles are unique (no four disks on one circle)."""
    rng = random.Random(seed)
    l = 2 * a - delta
    h = l * math.sqrt(3) / 2
    pts = [(l * (i + 0.25 + 0.5 * (j % 2)) + rng.uniform(-jitter, jitter), h * (j + 0.5) + rng.uniform(-jitter, jitter), a)
           for j in range(p) for i in range(n)]
    return pts, (l * n, h * p)


def disordered(n, p, seed):
    """A disordered polydisperse packing: a jittered hex arrangement of spacing 2, radii uniform in [0.85, 1.3]
    (as tests/fixtures/disks2d.hpp), wrapped into the periodic box [0, 2n) x [0, p sqrt3)."""
    rng = random.Random(seed)
    box = (2.0 * n, math.sqrt(3) * p)
    pts = []
    for j in range(p):
        for i in range(n):
            x = 2.0 * i + (j % 2) + rng.uniform(-0.35, 0.35) + 0.5
            y = math.sqrt(3) * j + rng.uniform(-0.35, 0.35) + 0.5
            pts.append((x % box[0], y % box[1], rng.uniform(0.85, 1.3)))
    return pts, box


def deformed(pts, H, seed, noise):
    """u = H x plus a seeded non-affine part of up to +-noise per axis."""
    rng = random.Random(seed)
    return [(x + H[0][0] * x + H[0][1] * y + rng.uniform(-noise, noise), y + H[1][0] * x + H[1][1] * y + rng.uniform(-noise, noise), r)
            for x, y, r in pts]


def write_data(path, pts, box, t):
    """MercuryDPM 2D .data: header "N time xmin ymin xmax ymax", lines "x y vx vy r angleZ omegaZ info"."""
    lines = [f"{len(pts)} {t!r} 0 0 {box[0]!r} {box[1]!r}"] + [f"{x!r} {y!r} 0 0 {r!r} 0 0 0" for x, y, r in pts]
    path.write_text("\n".join(lines) + "\n")


def snapshots(data):
    """The input pairs: name -> (reference, current) paths."""
    data.mkdir(parents=True, exist_ok=True)
    H = [[-1e-3, 2e-4], [1e-4, 5e-4]]
    out = {}
    for name, (pts, box) in {"hex2d": hex2d(6, 6, 3), "disordered2d": disordered(8, 8, 5)}.items():
        ref, cur = data / f"{name}_ref.data", data / f"{name}_cur.data"
        write_data(ref, pts, box, 0.0)
        write_data(cur, deformed(pts, H, 7, 1e-3), box, 1.0)
        out[name] = (ref, cur)
    return out


# figure -> (snapshot pair, options of grainproof analyze)
FIGURES = {
    "edge_vectors.svg": ("hex2d", ["--svg-layers", "particles,power,delaunay,contacts,box", "--svg-edge", "15-16"]),
    "triangulations.svg": ("disordered2d", ["--svg-layers", "particles,power,delaunay,contacts,box,ids"]),
}


COURSE = HERE.parent
def hcp_layers(run, tmp):
    """Lesson 07: the lowest A and B layers of the HCP run, projected to a 2D pair (data/hcp-internal-shift/layers.py)."""
    ref, cur = tmp / "ab_ref.data", tmp / "ab_cur.data"
    subprocess.run([sys.executable, str(COURSE / "data/hcp-internal-shift/layers.py"), str(run / "grainproof.data"), str(ref),
                    str(cur)], check=True, capture_output=True)
    return ref, cur


# lesson figure -> (scene under course/, snapshot file of the run or a function (run dir, temporary dir) -> (ref, cur)
# making the pair from the run, options of grainproof analyze)
LESSONS = {
    "01-bagi-e11.svg": ("data/equivalent-continuum/disordered.toml", "grainproof.data",
                        ["--strain", "bagi", "--svg-layers", "color,delaunay,particles,contacts,box", "--svg-color", "bagi:e11"]),
    "02-disks-ids.svg": ("data/bestfit/disordered.toml", "grainproof.data", ["--svg-layers", "particles,contacts,box,ids"]),
    "03-contacts.svg": ("data/liao/disordered.toml", "grainproof.data", ["--svg-layers", "particles,contacts,box,ids"]),
    "04-open-hex2d.svg": ("data/cambou/hex2d.toml", "grainproof.data",
                          ["--boundary", "open", "--svg-layers", "particles,delaunay,contacts"]),
    "04-contacts-delaunay.svg": ("data/cambou/disordered.toml", "grainproof.data",
                                 ["--svg-layers", "particles,delaunay,contacts,box"]),
    "05-edge-vectors.svg": ("data/bagi/lattice2d.toml", "grainproof.data",
                            ["--svg-layers", "particles,delaunay,box,ids", "--svg-edge", "15-16"]),
    "06-power-14-53.svg": ("data/satake/disordered.toml", "grainproof.data",
                           ["--svg-layers", "particles,power,delaunay,box,ids", "--svg-edge", "14-53"]),
    "07-ab-layers-e22.svg": ("data/hcp-internal-shift/hcp_y_384.toml", hcp_layers,
                             ["--strain", "bagi", "--svg-layers", "color,delaunay,particles,box", "--svg-color", "bagi:e22"]),
}


def more_lessons():
    """LESSONS plus the rows of every course/figures/lessons_*.py (a dict named LESSONS_* in each: the figures of
    lessons written elsewhere, e.g. lessons_08_14.py), so a set of lessons adds its figures without editing this file."""
    rows = dict(LESSONS)
    sys.path.insert(0, str(HERE))
    for path in sorted(HERE.glob("lessons_*.py")):
        module = importlib.import_module(path.stem)
        for name, value in vars(module).items():
            if name.startswith("LESSONS") and isinstance(value, dict):
                clash = {k for k in set(rows) & set(value) if rows[k] != value[k]}  # the same row twice is one row
                if clash:
                    raise SystemExit(f"make_figures.py: {path.name}: {sorted(clash)[0]} is drawn twice")
                rows.update(value)
    return rows


def lesson_figures(grainproof, out):
    """Runs each lesson scene once (in a temporary folder) and draws its figures into out."""
    runs = {}
    with tempfile.TemporaryDirectory(prefix="course-figures-") as tmp:
        for fig, (scene, snap, opts) in more_lessons().items():
            if scene not in runs:
                d = Path(tmp) / f"run{len(runs)}"
                p = subprocess.run([grainproof, "run", str(COURSE / scene), "--out", str(d)], capture_output=True, text=True)
                if p.returncode != 0:
                    print(f"grainproof run {scene}: exit {p.returncode}: {p.stderr.strip()}")
                    return 1
                runs[scene] = d
            if callable(snap):
                ref, cur = (str(p) for p in snap(runs[scene], Path(tmp)))
            else:
                ref = cur = str(runs[scene] / snap)
            cmd = [grainproof, "analyze", "--ref", ref, "--cur", cur, "--svg", str(out / fig)] + opts
            p = subprocess.run(cmd, capture_output=True, text=True)
            if p.returncode != 0:
                print(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()}")
                return 1
            print(out / fig)
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grainproof", required=True)
    ap.add_argument("--out", default=str(HERE))
    ap.add_argument("--data", default=str(HERE / "data"))
    a = ap.parse_args()
    pairs = snapshots(Path(a.data))
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    for fig, (pair, opts) in FIGURES.items():
        ref, cur = pairs[pair]
        cmd = [a.grainproof, "analyze", "--ref", str(ref), "--cur", str(cur), "--svg", str(out / fig)] + opts
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            print(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()}")
            return 1
        print(out / fig)
    return lesson_figures(a.grainproof, out)


if __name__ == "__main__":
    sys.exit(main())
