"""Keep the disks of a 2D MercuryDPM .data snapshot (its first) whose centres lie within R of disk K's centre
(no periodic images): on the hex2d lattice with R = 2.1 l, the hexagonal cluster of 1 + 6 + 12 = 19 disks.
    /usr/bin/python3 data/cambou/cluster.py IN.data K R OUT.data"""
import sys

src, k, r, out = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
lines = open(src).read().split("\n")
n = int(lines[0].split()[0])
disks = [l.split() for l in lines[1:1 + n]]
cx, cy = float(disks[k - 1][0]), float(disks[k - 1][1])
keep = [d for d in disks if (float(d[0]) - cx) ** 2 + (float(d[1]) - cy) ** 2 <= r * r]
head = lines[0].split()
open(out, "w").write("\n".join([" ".join([str(len(keep))] + head[1:])] + [" ".join(d) for d in keep]) + "\n")
print(f"{len(keep)} disks within {r} of disk {k}")
