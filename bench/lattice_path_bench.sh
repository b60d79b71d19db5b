#!/bin/bash
# Side-by-side: the lattice path of the DEM engine before and after a change (issue 12: the particle path must not
# make the lattice path slower). Builds bench/dem_bench.cpp of BASE against the engine of BASE and against the
# engine of the work tree, with the same compiler command (the Release flags of CMake: -O3 -DNDEBUG), then runs the
# two binaries alternately ROUNDS times (double, N = 1000 static and compressed; FILTER= for others), printing `uptime`
# before each run, and the median particle-steps/s of each. Usage: bench/lattice_path_bench.sh [BASE] [ROUNDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
base=${1:-main}
rounds=${2:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/base"
git -C "$root" archive "$base" lib theory bench | tar -x -C "$work/base"
# double only: the quad benchmarks (and with them the quad engine) left out of the copy
sed -i '/BENCHMARK_TEMPLATE(BM_PeriodicHcp, math::quad)/,/;/d' "$work/base/bench/dem_bench.cpp"
srcs="lib/dem/engine_double.cpp lib/packing/hcp.cpp lib/packing/close_packed.cpp lib/packing/lattice_frame.cpp lib/packing/cubic.cpp
      theory/hcp/counts.cpp theory/hcp/lattice.cpp theory/exact/q23.cpp"
build() {  # $1 source tree, $2 output
  (cd "$1" && nice g++ -O3 -DNDEBUG -std=c++20 -I. -isystem /usr/include/eigen3 "$work/base/bench/dem_bench.cpp" $srcs \
     -o "$2" -lbenchmark -lpthread -lmpfr -lgmpxx -lgmp -lquadmath)
}
build "$work/base" "$work/dem_bench_base" &
build "$root" "$work/dem_bench_work" &
wait
# bit-identical trajectories: the same hash of four lattice scenes from both engines
bitcheck() {  # $1 source tree, $2 output
  (cd "$1" && nice g++ -O3 -DNDEBUG -std=c++20 -I. -isystem /usr/include/eigen3 "$root/bench/lattice_path_bitcheck.cpp" $srcs \
     -o "$2" -lmpfr -lgmpxx -lgmp -lquadmath)
}
bitcheck "$work/base" "$work/bitcheck_base" &
bitcheck "$root" "$work/bitcheck_work" &
wait
if diff <("$work/bitcheck_base") <("$work/bitcheck_work"); then echo "lattice trajectories: bit-identical"; else echo "lattice trajectories DIFFER"; fi
filter=${FILTER:-'BM_PeriodicHcp<double>/10/'}  # FILTER='BM_PeriodicHcp<double>' adds N = 64000
for r in $(seq 1 "$rounds"); do
  for which in base work; do
    echo "round $r $which: $(uptime)"
    "$work/dem_bench_$which" --benchmark_filter="$filter" --benchmark_format=json --benchmark_repetitions=1 2>/dev/null \
      > "$work/$which.$r.json"
  done
done
/usr/bin/python3 - "$work" "$rounds" <<'PY'
import json, statistics, sys
work, rounds = sys.argv[1], int(sys.argv[2])
rates = {}
for which in ("base", "work"):
    for r in range(1, rounds + 1):
        for b in json.load(open(f"{work}/{which}.{r}.json"))["benchmarks"]:
            if b.get("run_type") != "iteration":
                continue
            rates.setdefault(b["run_name"], {}).setdefault(which, []).append(b["particle_steps_per_s"])
print(f"{'benchmark':40s} {'base median':>14s} {'work median':>14s} {'work/base':>9s}  (particle-steps/s, {rounds} runs each)")
for name, v in rates.items():
    mb, mw = statistics.median(v["base"]), statistics.median(v["work"])
    print(f"{name:40s} {mb:14.4g} {mw:14.4g} {mw / mb:9.3f}")
PY
