// Analysis benchmarks: best-fit strain (eqs. 30-33) and the static-snapshot EMT (eq. 74, contact search
// included), per sphere. Target (issue 4): best-fit >= 1e7 spheres/s.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "lib/analysis/emt.hpp"
#include "lib/analysis/strain_bestfit.hpp"

namespace ga = grainproof::analysis;
using grainproof::math::Vec3;

namespace {
// A periodic HCP of about n spheres (nx = 2m, ny = 2m, nz = 2m rounded), in doubles, l = 2a - delta.
grainproof::core::PointSet<double> hcp_of_size(std::size_t n) {
  const int m = std::max(2, static_cast<int>(std::round(std::cbrt(static_cast<double>(n) / 8.0))));
  const int nx = 2 * m, ny = 2 * m, nz = 2 * m;
  const double a = 1.07e-3, delta = 1e-6, l = 2 * a - delta, r3 = std::sqrt(3.0), h = std::sqrt(2.0 / 3.0);
  grainproof::core::PointSet<double> ps;
  for (int t = 0; t < nz; ++t)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const bool b = t % 2;
        double x = i + 0.5 * j + (b ? 0.5 : 0.0);
        x = std::fmod(x, nx);
        ps.position.push_back(Vec3<double>{x, j * r3 / 2 + (b ? 1 / (2 * r3) : 0.0), t * h} * l);
        ps.radius.push_back(a);
      }
  ps.boundary = grainproof::core::Boundary::periodic;
  ps.box_low = {-l / 4, -l / 4, -l / 4};
  ps.box_length = {nx * l, ny * r3 / 2 * l, nz * h * l};
  return ps;
}
}  // namespace

static void BM_BestFitTranslations(benchmark::State& state) {
  const auto ps = hcp_of_size(static_cast<std::size_t>(state.range(0)));
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0, 1e-7);
  std::vector<Vec3<double>> u(ps.size());
  for (auto& v : u) v = {g(rng), g(rng), g(rng)};
  for (auto _ : state) {
    auto r = ga::bestfit_translations(ps, u);
    benchmark::DoNotOptimize(r.gradient);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * ps.size()));
  state.counters["spheres"] = static_cast<double>(ps.size());
}
BENCHMARK(BM_BestFitTranslations)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

static void BM_CambouContacts(benchmark::State& state) {
  const auto ps = hcp_of_size(static_cast<std::size_t>(state.range(0)));
  const auto net = ga::find_contacts(ps, 1e5);
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0, 1e-7);
  std::vector<Vec3<double>> u(ps.size());
  for (auto& v : u) v = {g(rng), g(rng), g(rng)};
  for (auto _ : state) {
    auto r = ga::contact_strains(ps, net, u);
    benchmark::DoNotOptimize(r.cambou.gradient);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * ps.size()));
  state.counters["spheres"] = static_cast<double>(ps.size());
}
BENCHMARK(BM_CambouContacts)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// Contact search (cell list) plus eq. (74): what `analyze --emt` costs per sphere.
static void BM_EmtStatic(benchmark::State& state) {
  const auto ps = hcp_of_size(static_cast<std::size_t>(state.range(0)));
  const double V = ps.box_length[0] * ps.box_length[1] * ps.box_length[2];
  for (auto _ : state) {
    const auto net = ga::find_contacts(ps, 1e5);
    auto emt = ga::emt_static(net, V, ga::EmtConvention::canonical);
    benchmark::DoNotOptimize(emt.C);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * ps.size()));
  state.counters["spheres"] = static_cast<double>(ps.size());
}
BENCHMARK(BM_EmtStatic)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// eq. (74) alone on a given network.
static void BM_EmtFromNetwork(benchmark::State& state) {
  const auto ps = hcp_of_size(static_cast<std::size_t>(state.range(0)));
  const double V = ps.box_length[0] * ps.box_length[1] * ps.box_length[2];
  const auto net = ga::find_contacts(ps, 1e5);
  for (auto _ : state) {
    auto emt = ga::emt_static(net, V, ga::EmtConvention::canonical);
    benchmark::DoNotOptimize(emt.C);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * ps.size()));
  state.counters["spheres"] = static_cast<double>(ps.size());
}
BENCHMARK(BM_EmtFromNetwork)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
