"""Change one ingredient of a MercuryDPM 2D .data file (every snapshot) and write it to a new file:

    python3 edit.py IN OUT --radius-factor F     every radius times F (positions unchanged)
    python3 edit.py IN OUT --spin THETA          the LAST snapshot's disks turned by THETA rad (angleZ column)

Lines are "x y vx vy r angleZ omegaZ info" after a header "N time xmin ymin xmax ymax". Numbers that are not
changed are copied as text, so everything else stays bit for bit. Standard library only."""
import argparse

ap = argparse.ArgumentParser()
ap.add_argument("inp")
ap.add_argument("out")
ap.add_argument("--radius-factor", type=float)
ap.add_argument("--spin", type=float)
a = ap.parse_args()
lines = open(a.inp).read().split("\n")
out, i, blocks = [], 0, []
while i < len(lines) and lines[i].strip():
    n = int(lines[i].split()[0])
    blocks.append((lines[i], lines[i + 1:i + 1 + n]))
    i += n + 1
for b, (head, body) in enumerate(blocks):
    out.append(head)
    for line in body:
        f = line.split()
        if a.radius_factor is not None:
            f[4] = repr(float(f[4]) * a.radius_factor)
        if a.spin is not None and b == len(blocks) - 1:
            f[5] = repr(float(f[5]) + a.spin)
        out.append(" ".join(f))
open(a.out, "w").write("\n".join(out) + "\n")
