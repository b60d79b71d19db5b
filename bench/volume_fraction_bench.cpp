// Volume fraction benchmarks: the sphere-box closed form per call (bare and certified to 1e-13), and the
// moving average of sec. 4.4.2 (3 x 3 x 3 center cell, diagonal, K = 11) on the thesis' 1584-sphere wall HCP
// (Table 7) and on a 10^5-sphere periodic HCP, with and without the lens correction.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "lib/analysis/sphere_box_volume.hpp"
#include "lib/analysis/volume_fraction.hpp"
#include "lib/dem/engine.hpp"
#include "lib/packing/hcp.hpp"

namespace {

using namespace grainproof;
using V3 = math::Vec3<double>;

double uniform(std::uint64_t& s) {  // splitmix64 in [0, 1)
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// Boxes that cut a unit sphere at the origin: `faces` faces within the sphere, the others far outside
// (faces = 1: a cap or its complement, the common case in a volume fraction; 6: a box smaller than the sphere).
std::vector<analysis::AlignedBox<double>> cutting_boxes(int faces, std::size_t n) {
  std::uint64_t s = 42 + static_cast<std::uint64_t>(faces);
  std::vector<analysis::AlignedBox<double>> out;
  while (out.size() < n) {
    analysis::AlignedBox<double> b{{-5, -5, -5}, {5, 5, 5}};
    for (int f = 0; f < faces; ++f) {
      const std::size_t k = static_cast<std::size_t>(f % 3);
      const double x = 1.8 * uniform(s) - 0.9;
      if (f < 3)
        b.high[k] = x;
      else
        b.low[k] = std::min(x, b.high[k] - 0.05);
    }
    if (analysis::sphere_box_volume_in(V3{0, 0, 0}, 1.0, b).volume > 0) out.push_back(b);
  }
  return out;
}

void BM_SphereBoxClosedForm(benchmark::State& st) {
  const auto boxes = cutting_boxes(static_cast<int>(st.range(0)), 1024);
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(analysis::sphere_box_volume_in(V3{0, 0, 0}, 1.0, boxes[i++ & 1023]));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_SphereBoxClosedForm)->Arg(1)->Arg(2)->Arg(3)->Arg(6);

void BM_SphereBoxCertified(benchmark::State& st) {  // relative 1e-13: float128/MPFR where the bound asks
  const auto boxes = cutting_boxes(static_cast<int>(st.range(0)), 1024);
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(analysis::sphere_box_volume(V3{0, 0, 0}, 1.0, boxes[i++ & 1023]));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_SphereBoxCertified)->Arg(1)->Arg(2)->Arg(3)->Arg(6);

// Thesis material (Table 15): a = 1.07e-3 m, delta = 1e-6 m.
core::PointSet<double> point_set(packing::Packing pk) {
  dem::SystemSpec spec;
  spec.packing = std::move(pk);
  spec.radius = 1.07e-3;
  spec.overlap = 1e-6;
  dem::Engine<double> e(spec);
  core::PointSet<double> ps;
  for (std::size_t i = 0; i < e.size(); ++i) {
    ps.position.push_back(e.position(i));
    ps.radius.push_back(e.radius());
  }
  ps.boundary = spec.packing.boundary == packing::BoundaryKind::periodic ? core::Boundary::periodic : core::Boundary::walls;
  const auto lo = e.box_low(), hi = e.box_high();
  ps.box_low = {lo[0], lo[1], lo[2]};
  ps.box_length = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  return ps;
}

const core::PointSet<double>& wall_1584() {
  static const auto ps = point_set(packing::hcp_walls(12, 6, 6));
  return ps;
}
const core::PointSet<double>& periodic_1e5() {
  static const auto ps = point_set(packing::hcp_periodic(50, 25, 20));  // 4 n p q = 100000
  return ps;
}

void moving_average(benchmark::State& st, const core::PointSet<double>& ps) {
  analysis::MovingAverageOptions opt;  // diagonal, K = 11, 3 x 3 x 3
  opt.fraction.subtract_lenses = st.range(0) != 0;
  double avg = 0;
  for (auto _ : st) {
    const auto ma = analysis::moving_average(ps, opt);
    avg = ma.average;  // (not DoNotOptimize(double): Debian's benchmark 1.7 miscompiles it with GCC 12)
  }
  st.counters["spheres"] = static_cast<double>(ps.size());
  st.counters["average"] = avg;
  st.counters["sphere_samples/s"] =
      benchmark::Counter(static_cast<double>(ps.size()) * opt.samples, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_MovingAverageWall1584(benchmark::State& st) { moving_average(st, wall_1584()); }
BENCHMARK(BM_MovingAverageWall1584)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_MovingAveragePeriodic1e5(benchmark::State& st) { moving_average(st, periodic_1e5()); }
BENCHMARK(BM_MovingAveragePeriodic1e5)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
