"""Write the spheres of the lowest A layer and the B layer above it (reference and current snapshot of a 3D
MercuryDPM .data file of a periodic HCP run) as a 2D pair, projected on the x-y plane (MercuryDPM 2D format:
header "N time xmin ymin xmax ymax", lines "x y vx vy r angleZ omegaZ info"), radius 0.28 l so that the
projected disks do not overlap: the picture of lesson 07.
    /usr/bin/python3 data/hcp-internal-shift/layers.py RUN.data REF2D.data CUR2D.data"""
import math
import sys

lines = open(sys.argv[1]).read().split("\n")
snaps, k = [], 0
while k < len(lines) and lines[k].strip():
    h = lines[k].split()
    n = int(h[0])
    snaps.append((h, [l.split() for l in lines[k + 1:k + 1 + n]]))
    k += 1 + n
zs = sorted(set(round(float(r[2]), 9) for r in snaps[0][1]))
keep = [i for i, r in enumerate(snaps[0][1]) if round(float(r[2]), 9) in zs[:2]]
l = (zs[1] - zs[0]) / math.sqrt(2.0 / 3.0)
for (h, rows), out in ((snaps[0], sys.argv[2]), (snaps[-1], sys.argv[3])):
    head = [str(len(keep)), h[1], h[2], h[3], h[5], h[6]]
    body = [" ".join([rows[i][0], rows[i][1], "0", "0", repr(0.28 * l), "0", "0", "0"]) for i in keep]
    open(out, "w").write("\n".join([" ".join(head)] + body) + "\n")
print(f"{len(keep)} spheres of the layers z = {zs[0]:.6g} (A) and {zs[1]:.6g} (B) m")
