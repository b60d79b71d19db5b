// Particle-steps per second of the DEM engine: periodic HCP (Table 15 material, dt = t_c/50), N = 1000
// and 64000, static and under compression (eq. 119 on x+, remap), double and quad. Single-threaded.
// Rates are per wall-clock second (UseRealTime), as LAMMPS' loop time; double runs 2000 timed steps
// like the peer. Run: build/<dir>/bench/dem_bench ; the LAMMPS peer: bench/lammps_peer.sh (bench/README.md).
#include <benchmark/benchmark.h>

#include "lib/dem/engine.hpp"
#include "lib/packing/hcp.hpp"

namespace dem = grainproof::dem;
namespace math = grainproof::math;

namespace {

// Timed steps of a double run, as the peer's `run 2000`: 100 iterations of 20 steps.
constexpr int kSteps = 2000;
constexpr int kChunk = 20;

dem::SystemSpec spec(int n, bool compress) {
  dem::SystemSpec s;
  s.packing = grainproof::packing::hcp_periodic(n, n / 2, n / 2);  // N = n^3
  s.radius = 1.07e-3;
  s.overlap = 1e-6;
  s.material = {2000.0, 1e5, 4e-2, 0.0};
  // As the LAMMPS peer (bench/lammps_peer.sh): the x+ face moves 1e-5 m inward during the timed steps;
  // eq. 119 with a half period of kSteps steps, so the box (and the remap) changes at every timed step.
  if (compress) s.loads.push_back({0, +1, 1e-5, 2 * kSteps * math::to_double(dem::Engine<double>::contact_time(s) / 50), 0.0});
  return s;
}

template <class T>
void BM_PeriodicHcp(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const bool compress = st.range(1) != 0;
  dem::Engine<T> e(spec(n, compress));
  const std::int64_t chunk = std::is_same_v<T, double> ? kChunk : 1;
  for (auto _ : st) e.advance(chunk);
  const double ps = static_cast<double>(st.iterations()) * static_cast<double>(chunk) * static_cast<double>(e.size());
  st.counters["particle_steps_per_s"] = benchmark::Counter(ps, benchmark::Counter::kIsRate);
  st.counters["N"] = static_cast<double>(e.size());
  st.counters["rebuilds"] = static_cast<double>(e.stats().rebuilds);
}

}  // namespace

// n = 10 -> N = 1000, n = 40 -> N = 64000; second argument: 0 static, 1 compression.
// Double: exactly kSteps timed steps (the compression ends with them), repeated 3 times; the engine is
// built anew for each repetition, outside the timing.
BENCHMARK_TEMPLATE(BM_PeriodicHcp, double)
    ->Args({10, 0})
    ->Args({10, 1})
    ->Args({40, 0})
    ->Args({40, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(kSteps / kChunk)
    ->Repetitions(3);
BENCHMARK_TEMPLATE(BM_PeriodicHcp, math::quad)
    ->Args({10, 0})
    ->Args({10, 1})
    ->Args({40, 0})
    ->Args({40, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_MAIN();
