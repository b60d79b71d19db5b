#!/usr/bin/env bash
# The LAMMPS cross-check study: grainproof and LAMMPS on the same scenes (tests/lammps/check_lammps.py), its results
# kept under reports/data/lammps-crosscheck/ for `grainproof report` (lib/report/lammps_crosscheck_page.cpp).
# Usage: studies/lammps_crosscheck/collect.sh [BUILD]        (BUILD default build/release; needs lmp and mpirun)
#   1. ctest -R 'lammps\.(round_trip|walls_quick|walls)$'  -> BUILD/tests/lammps/{round_trip,walls_quick,walls}.json
#   2. the serial pair, one after the other in one shell: the exported deck of the round trip with `lmp` on one
#      process (log.serial), then `grainproof run` of the same scene (own/summary.json); `uptime` before, between
#      and after (timing.txt)
#   3. copies all of it into reports/data/lammps-crosscheck/; then `grainproof report` writes the page.
# Takes ~1 h on 2 busy cores (the 900-sphere wall run and the 1000-sphere round trip under MPI dominate).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/release}
bin=$build/lib/cli/grainproof
lmp=${LMP:-lmp}
command -v "$lmp" >/dev/null || { echo "collect.sh: '$lmp' not found (apt-get install lammps)" >&2; exit 2; }
[[ -x $bin ]] || { echo "collect.sh: $bin is not an executable (build the grainproof target)" >&2; exit 2; }
ctest --test-dir "$build" -R 'lammps\.(round_trip|walls_quick|walls)$' --output-on-failure
out=reports/data/lammps-crosscheck
mkdir -p "$out/serial/own"
for f in round_trip walls_quick walls; do cp "$build/tests/lammps/$f.json" "$out/$f.json"; done
deck=$build/tests/lammps/round_work/lmp
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$deck" "$work/lmp"
{
  uptime
  (cd "$work/lmp" && OMP_NUM_THREADS=1 "$lmp" -in in.grainproof -log log.serial >/dev/null)
  uptime
  "$bin" run scenes/table23/P_1000_x.toml --out "$work/own" -q
  uptime
} > "$work/timing.txt"
cp "$work/lmp/log.serial" "$out/serial/log.serial"
cp "$work/own/summary.json" "$out/serial/own/summary.json"
cp "$work/timing.txt" "$out/serial/timing.txt"
echo "kept in $out; the page: $bin report --results reports/data/verify.json --out reports" >&2
