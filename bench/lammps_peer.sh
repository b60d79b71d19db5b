#!/usr/bin/env bash
# The LAMMPS peer of bench/dem_bench.cpp (not part of ctest): the same periodic HCP (eqs. 120-130, Table 15
# material), the same dt = t_c/50, written by `grainproof export lammps` (lib/sim/lammps_export.hpp: pair_style
# gran/hooke, fix deform by eq. 119 with remap x), one process, one thread.
# Usage: bench/lammps_peer.sh [n ...]   (N = n^3 with p = q = n/2; default: 10 40 -> N = 1000, 64000)
#   GRAINPROOF=path/to/grainproof (default: build/release/lib/cli/grainproof), LMP=lmp, STEPS=2000
# Prints particle-steps/s = N * steps / loop time for the static crystal and under compression (x+ moved by
# 1e-5 m over the STEPS steps: eq. 119 with half period = STEPS dt, as dem_bench).
set -euo pipefail
LMP=${LMP:-lmp}
GRAINPROOF=${GRAINPROOF:-build/release/lib/cli/grainproof}
command -v "$LMP" >/dev/null || { echo "lammps_peer.sh: '$LMP' not found (apt-get install lammps)" >&2; exit 2; }
[[ -x "$GRAINPROOF" ]] || { echo "lammps_peer.sh: GRAINPROOF=$GRAINPROOF is not an executable (build the grainproof target)" >&2; exit 2; }
GRAINPROOF=$(realpath "$GRAINPROOF")
steps=${STEPS:-2000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sizes=("$@")
[[ ${#sizes[@]} -eq 0 ]] && sizes=(10 40)
# dt = t_c/50 of eq. 117 (what dt = "auto" gives), so that duration = steps * dt is exactly `steps` steps
dt=$(/usr/bin/python3 -c "import math; m=2000*4/3*math.pi*1.07e-3**3; m12=m/2; e=0.04/(2*m12); print(repr(math.pi/math.sqrt(1e5/m12-e*e)/50))")
for n1 in "${sizes[@]}"; do
  p=$((n1 / 2)); q=$((n1 / 2))
  N=$((4 * n1 * p * q))
  for mode in static compression; do
    load=""
    [[ $mode == compression ]] && load=$(printf '[[load]]\nboundary = "x+"\namplitude = 1e-5\nperiod = %s\n' "$(/usr/bin/python3 -c "print(repr(2*$steps*$dt))")")
    cat > "$work/scene.toml" <<TOML
description = "bench/lammps_peer.sh: periodic HCP n = $n1, $mode"
[packing]
lattice = "hcp"
boundary = "periodic"
n = $n1
p = $p
q = $q
radius = 1.07e-3
overlap = 1e-6
[material]
density = 2000.0
stiffness = 1e5
dashpot = 4e-2
[run]
duration = $(/usr/bin/python3 -c "print(repr($steps*$dt))")
dt = "auto"
$load
TOML
    rm -rf "$work/deck"
    "$GRAINPROOF" export lammps "$work/scene.toml" --out "$work/deck" -q
    (cd "$work/deck" && OMP_NUM_THREADS=1 "$LMP" -in in.grainproof -log log > /dev/null 2>&1)
    loop=$(grep -m1 "^Loop time of" "$work/deck/log" | awk '{print $4}')
    /usr/bin/python3 -c "print('LAMMPS gran/hooke N=%d %-11s steps=%d loop=%.3f s  particle-steps/s = %.3e' % ($N, '$mode', $steps, $loop, $N*$steps/$loop))"
  done
done
