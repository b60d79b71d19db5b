// Bagi and Satake on periodic HCP snapshots of N = 1e4, 1e5 spheres (BM_Bagi, BM_Satake) and 1e6
// (BM_BagiFull, BM_SatakeFull: a separate name, so that `--benchmark_filter=-Full` or the quick run
// skips them). Each iteration: tessellate the reference (CGAL, periodic images), the geometry of every
// cell and edge, and the strain of one affine field. Reported: seconds per sphere and spheres per second.
// Target (issue 4): Bagi and Satake on 1e6 spheres under 20 s. Peer: bench/yade_peer.py (Yade's
// TesselationWrapper on the same packing); table and commands in bench/README.md.
#include <benchmark/benchmark.h>

#include <cmath>

#include "lib/analysis/bagi.hpp"
#include "lib/analysis/satake.hpp"

namespace gp = grainproof;

namespace {

// Periodic HCP, ni x 2 nr x 2 nk spheres, branch length l = 2a - delta of the thesis, in double.
gp::core::PointSet<double> hcp(int ni, int nr, int nk) {
  const double l = 2 * 1.07e-3 - 1e-6, s3 = std::sqrt(3.0), s23 = std::sqrt(2.0 / 3.0);
  gp::core::PointSet<double> ps;
  ps.boundary = gp::core::Boundary::periodic;
  for (int k = 0; k < 2 * nk; ++k)
    for (int j = 0; j < 2 * nr; ++j)
      for (int i = 0; i < ni; ++i) {
        const int s = k % 2;
        ps.position.push_back({l * (i + 0.5 * (j % 2) + 0.5 * s), l * (j * s3 / 2 + s * s3 / 6), l * k * s23});
        ps.radius.push_back(1.07e-3);
      }
  ps.box_length = {l * ni, l * nr * s3, l * 2 * nk * s23};
  return ps;
}

gp::core::PointSet<double> hcp_of_size(long n) {
  if (n <= 10000) return hcp(22, 11, 10);   // 9680
  if (n <= 100000) return hcp(46, 23, 23);  // 97336
  return hcp(100, 50, 50);                  // 1000000
}

gp::math::Mat3<double> gradient() {
  gp::math::Mat3<double> E;
  E(0, 0) = 1e-5, E(0, 1) = 2e-6, E(1, 2) = -3e-6, E(2, 0) = 4e-6;
  return E;
}

template <class System>
void run(benchmark::State& state) {
  const auto ps = hcp_of_size(state.range(0));
  for (auto _ : state) {
    const System s(ps);
    const auto r = s.strain(s.affine(gradient()));
    benchmark::DoNotOptimize(r.gradient);
    state.counters["n_used"] = double(r.n_used);
  }
  state.counters["spheres"] = double(ps.size());
  state.counters["s_per_sphere"] =
      benchmark::Counter(double(ps.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(state.iterations() * long(ps.size()));
}

void BM_Bagi(benchmark::State& s) { run<gp::analysis::BagiSystem<double>>(s); }
void BM_Satake(benchmark::State& s) { run<gp::analysis::SatakeSystem<double>>(s); }
void BM_BagiFull(benchmark::State& s) { run<gp::analysis::BagiSystem<double>>(s); }
void BM_SatakeFull(benchmark::State& s) { run<gp::analysis::SatakeSystem<double>>(s); }

}  // namespace

BENCHMARK(BM_Bagi)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Satake)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BagiFull)->Arg(1000000)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_SatakeFull)->Arg(1000000)->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
