"""Change one disk of a MercuryDPM 2D .data file and write the result to a new file:

    python3 disk.py IN OUT ID --shrink DR      disk ID's radius minus DR in every snapshot
    python3 disk.py IN OUT ID --move DX,DY     disk ID moved by (DX, DY) in the LAST snapshot only

Ids are 1-based (the line order). Everything else is copied as text, bit for bit. Standard library only."""
import argparse

ap = argparse.ArgumentParser()
ap.add_argument("inp")
ap.add_argument("out")
ap.add_argument("id", type=int)
ap.add_argument("--shrink", type=float)
ap.add_argument("--move")
a = ap.parse_args()
lines = open(a.inp).read().split("\n")
blocks, i = [], 0
while i < len(lines) and lines[i].strip():
    n = int(lines[i].split()[0])
    blocks.append([lines[i]] + lines[i + 1:i + 1 + n])
    i += n + 1
for b, block in enumerate(blocks):
    f = block[a.id].split()
    if a.shrink is not None:
        f[4] = repr(float(f[4]) - a.shrink)
    if a.move is not None and b == len(blocks) - 1:
        dx, dy = (float(v) for v in a.move.split(","))
        f[0], f[1] = repr(float(f[0]) + dx), repr(float(f[1]) + dy)
    block[a.id] = " ".join(f)
open(a.out, "w").write("\n".join(line for block in blocks for line in block) + "\n")
