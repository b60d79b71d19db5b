"""The figures of lessons 08-14, as rows for make_figures.py's LESSONS (figure -> (scene, snapshot, analyze
options)); make_figures.py merges them with `from lessons_08_14 import LESSONS_08_14` and
`LESSONS.update(LESSONS_08_14)`. Each lesson draws the same figure in a console block and compares it with the
committed file (`cmp`), so its ctest fails when a figure is stale. Standard library only."""
import subprocess
import sys
from pathlib import Path

COURSE = Path(__file__).resolve().parents[1]


def dangling(run, tmp):
    """Lesson 13: the walled packing with disk 10 shrunk by 1e-5 m (a dangling disk), as the lesson makes it;
    the file keeps the lesson's name, which the picture's title shows."""
    out = Path(tmp) / "dangling.data"
    subprocess.run([sys.executable, str(COURSE / "data/13-boundaries-rattlers/disk.py"), str(run / "grainproof.data"), str(out),
                    "10", "--shrink", "1e-5"], check=True)
    return out, out


LESSONS_08_14 = {
    "08-kruyt-rothenburg-cells.svg": ("data/08-kruyt-rothenburg/walls.toml", "grainproof.data",
                                      ["--strain", "kruyt_rothenburg", "--svg-layers", "box,particles,cells:kruyt_rothenburg,ids",
                                       "--svg-color", "kruyt_rothenburg:e11"]),
    "09-kuhn-cells.svg": ("data/09-kuhn/walls.toml", "grainproof.data",
                          ["--strain", "kuhn", "--svg-layers", "box,cells:kuhn,contacts,ids", "--svg-color", "kuhn:s12"]),
    "10-cambou-dedecker-cells.svg": ("data/10-cambou-dedecker/periodic.toml", "grainproof.data",
                                     ["--strain", "cambou_dedecker", "--svg-layers", "box,particles,cells:cambou_dedecker,ids",
                                      "--svg-color", "cambou_dedecker:s11"]),
    "11-what-each-needs-structures.svg": ("data/11-what-each-needs/walls.toml", "grainproof.data",
                                          ["--svg-layers", "box,particles,power,delaunay,contacts"]),
    "12-agree-differ-regions.svg": ("data/12-agree-differ/walls.toml", "grainproof.data",
                                    ["--strain", "bagi,kruyt_rothenburg", "--svg-layers", "box,particles,delaunay,cells:kruyt_rothenburg"]),
    "13-boundaries-rattlers-dangling.svg": ("data/13-boundaries-rattlers/walls.toml", dangling,
                                            ["--boundary", "walls", "--strain", "kuhn", "--svg-layers", "box,particles,cells:kuhn,contacts,ids",
                                             "--svg-color", "kuhn:e11"]),
    "14-side-by-side-bagi-s11.svg": ("data/14-side-by-side/scene.toml", "grainproof.data",
                                     ["--strain", "bagi", "--svg-layers", "box,particles,cells:bagi", "--svg-color", "bagi:s11"]),
    "14-side-by-side-kuhn-s11.svg": ("data/14-side-by-side/scene.toml", "grainproof.data",
                                     ["--strain", "kuhn", "--svg-layers", "box,particles,cells:kuhn,contacts", "--svg-color", "kuhn:s11"]),
}
