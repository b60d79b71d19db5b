"""Bad input through the binary (issue 12 item 7): each case exits 2 with a message naming the file, the key or
line, the value and the rule, and writes no summary. Cases found on main: run.duration = 1e30 ran 0 steps and
exited 0; a LAMMPS dump coordinate of 1e308 gave `null` strain gradients with exit 0; a radius of 1e308 was
accepted. Standard library only."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cli_checks import arguments, check, run, verdict  # noqa: E402

a, gp, work = arguments()

LATTICE = """[packing]
lattice = "hcp"
boundary = "periodic"
n = 3
p = 2
q = 2
radius = 1.07e-3
overlap = 1e-6
"""
MATERIAL = """[material]
density = 2000.0
stiffness = 1e5
"""


def scene(name, packing, run_table):
    p = work / name
    p.write_text(packing + MATERIAL + run_table)
    return p


def expect_exit2(cmd, parts, what):
    p = run(cmd, expect_rc=2)
    for part in parts:
        check(part in p.stderr, f"{what}: stderr lacks {part!r}: {p.stderr.strip()}")
    check("null" not in p.stdout, f"{what}: stdout has null: {p.stdout[:200]}")


# run.duration = 1e30: the step count must fit (<= 2^53)
s = scene("long.toml", LATTICE, "[run]\nduration = 1e30\ndt = \"auto\"\n")
expect_exit2([gp, "run", s, "--out", work / "long_out", "-q"], ["long.toml: run.duration = 1e+30", "must be <= 2^53"], "duration 1e30")
check(not (work / "long_out" / "summary.json").exists(), "duration 1e30: wrote a summary")

# a packing file with a radius of 1e308, a NaN radius, a duplicate id, overlapping spheres, a 2D file with z != 0
H = "t\n\n2 atoms\n1 atom types\n0 0.01 xlo xhi\n0 0.01 ylo yhi\n0 0.01 zlo zhi\n\nAtoms # sphere\n\n"
A1 = "1 1 0.002 2000 0.002 0.002 0.002\n"
files = {
    "huge_radius": (H + A1 + "2 1 2e308 2000 0.007 0.007 0.007\n", "", ["huge_radius.data:12:", "a positive finite diameter"]),
    "radius_1e308": (H + A1 + "2 1 1.5e308 2000 0.007 0.007 0.007\n", "", ["radius_1e308.data:12: particle id 2: radius = 7.5000000000000001e+307",
                                                                           "half the smallest box edge"]),
    "nan_radius": (H + A1 + "2 1 nan 2000 0.007 0.007 0.007\n", "", ["nan_radius.data:12:", "a positive finite diameter"]),
    "duplicate_id": (H + A1 + "1 1 0.002 2000 0.007 0.007 0.007\n", "", ["duplicate_id.data:12:", "id 1 appears twice"]),
    "overlap": (H + A1 + "2 1 0.002 2000 0.0025 0.002 0.002\n", "", ["overlap.data:12: particles id 1 (line 11) and id 2 (line 12)",
                                                                    "packing.max_initial_overlap = 0.1"]),
    "z_in_2d": (H + A1 + "2 1 0.002 2000 0.007 0.007 0\n", "dimension = 2\n", ["z_in_2d.data:11: particle id 1: z = 0.002",
                                                                                 "a 2D packing needs z = 0"]),
    "outside_walls": (H + A1 + "2 1 0.002 2000 0.007 0.0101 0.007\n", "boundary = \"walls\"\n",
                      ["outside_walls.data:12: particle id 2: y = 0.0101", "outside the walls"]),
    "count": (H + A1, "", ["count.data", "file ends early: expected atom line 2 of 2 in Atoms"]),
}
for name, (text, extra, parts) in files.items():
    (work / f"{name}.data").write_text(text)
    s = scene(f"{name}.toml", f"[packing]\nfile = \"{name}.data\"\n{extra}", "[run]\nduration = 1e-4\n")
    expect_exit2([gp, "run", s, "--out", work / f"{name}_out", "-q"], [f"{name}.toml: packing.file = \"{name}.data\": "] + parts, name)

# a LAMMPS dump coordinate of 1e308: exit 2 naming the rule, not null gradients
DUMP = ("ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 0.01\n0 0.01\n0 0.01\n"
        "ITEM: ATOMS id x y z radius\n1 0.002 0.002 0.002 0.001\n2 {x} 0.007 0.007 0.001\n")
(work / "ref.dump").write_text(DUMP.format(step=0, x="0.007"))
(work / "cur.dump").write_text(DUMP.format(step=1, x="1e308"))
expect_exit2([gp, "analyze", "--ref", work / "ref.dump", "--cur", work / "cur.dump", "--strain", "all", "--json"],
             ["cur.dump: sphere id 2: x = 1e+308", "must be <= 1e6 box lengths"], "dump 1e308")

sys.exit(verdict("bad input: every case exits 2 naming file, key or line, value and rule"))
