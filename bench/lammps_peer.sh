#!/usr/bin/env bash
# The LAMMPS peer of bench/dem_bench.cpp (not part of ctest): the same periodic HCP (eqs. 120-130,
# Table 15 material), the same dt = t_c/50, pair_style gran/hooke, one process, one thread.
# Usage: bench/lammps_peer.sh [n ...]   (N = n^3 with p = q = n/2; default: 10 40 -> N = 1000, 64000)
# Prints particle-steps/s = N * steps / loop time for the static crystal and under compression.
set -euo pipefail
LMP=${LMP:-lmp}
command -v "$LMP" >/dev/null || { echo "lammps_peer.sh: '$LMP' not found (apt-get install lammps)" >&2; exit 2; }
steps=${STEPS:-2000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sizes=("$@")
[[ ${#sizes[@]} -eq 0 ]] && sizes=(10 40)
for n1 in "${sizes[@]}"; do
  {
  p=$((n1 / 2)); q=$((n1 / 2))
  /usr/bin/python3 - "$n1" "$p" "$q" > "$work/hcp.data" <<'PY'
import math, sys
n, p, q = map(int, sys.argv[1:4])
a, d, rho = 1.07e-3, 1e-6, 2000.0
l = 2*a - d
w = (l/2, l*math.sqrt(3)/6, l*math.sqrt(2.0/3.0))
pos = []
for z in range(2*q):
    m = z % 2
    for r in range(2*p):
        for i in range(n):
            X, Y = 2*i + (r + m) % 2, 3*r + m
            pos.append((a/2 + X*w[0], a/2 + Y*w[1], a/2 + z*w[2]))
L = (2*n*w[0], 6*p*w[1], 2*q*w[2])
print("HCP eqs. 120-130\n\n%d atoms\n1 atom types\n\n0 %.17g xlo xhi\n0 %.17g ylo yhi\n0 %.17g zlo zhi\n\nAtoms # sphere\n" % (len(pos), *L))
for k, x in enumerate(pos):
    print(k + 1, 1, "%.17g" % (2*a), rho, "%.17g %.17g %.17g" % x)
PY
  N=$((4 * n1 * p * q))
  m=$(/usr/bin/python3 -c "import math; print(2000*4/3*math.pi*1.07e-3**3)")
  dt=$(/usr/bin/python3 -c "import math; m=$m; m12=m/2; e=0.04/(2*m12); print(math.pi/math.sqrt(1e5/m12-e*e)/50)")
  for mode in static compression; do
    deform=""
    [[ $mode == compression ]] && deform="fix def all deform 1 x final 0 \$(lx-1e-5) remap x"
    cat > "$work/in.hcp" <<IN
units si
atom_style sphere
boundary p p p
comm_modify vel yes
read_data $work/hcp.data
pair_style gran/hooke 1e5 NULL $(/usr/bin/python3 -c "print(0.04/($m/2))") NULL 0.0 0
pair_coeff * *
neighbor $(/usr/bin/python3 -c "print(0.2*1.07e-3)") bin
neigh_modify delay 0 every 1 check yes
timestep $dt
fix 1 all nve/sphere
$deform
thermo $steps
run $steps
IN
    "$LMP" -in "$work/in.hcp" -log "$work/log" > /dev/null 2>&1
    loop=$(grep -m1 "^Loop time of" "$work/log" | awk '{print $4}')
    /usr/bin/python3 -c "print('LAMMPS gran/hooke N=%d %-11s steps=%d loop=%.3f s  particle-steps/s = %.3e' % ($N, '$mode', $steps, $loop, $N*$steps/$loop))"
  done
  }
done
