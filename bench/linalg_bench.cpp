// Our fixed-size Vec3/Mat3 (lib/math/vec.hpp) and 3x3 solve (lib/analysis/scalar_ops.hpp) against Eigen's
// fixed-size types on the operations the analysis and the tessellation repeat per edge, cell or fit:
//   OuterSum   S += du (x) d over the edges (eq. 21 of Bagi, the normal matrices of eqs. 33, 39-41);
//   CrossSum   sum of a x b (the face area vectors of eq. 15 per cell, power-face pieces of Satake);
//   Solve3     A X = B for a 3x3 normal matrix and three right-hand sides (every strain fit), in double,
//              float128 and mpfr_float_50 (Eigen takes Boost.Multiprecision scalars, boost/multiprecision/eigen.hpp).
// The ratio ours/Eigen of the times is what ARCHITECTURE.md cites for keeping the hand-written types.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <boost/multiprecision/eigen.hpp>

#include <random>
#include <vector>

#include "lib/analysis/scalar_ops.hpp"
#include "lib/math/scalar.hpp"
#include "lib/math/vec.hpp"

namespace {

using grainproof::math::Mat3;
using grainproof::math::Vec3;
using quad = grainproof::math::quad;
using mpfr50 = grainproof::math::mpfr50;

constexpr std::size_t n_terms = 1 << 14;  // edges of a ~2000-sphere Delaunay tessellation

std::vector<std::array<double, 6>> random_pairs() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<std::array<double, 6>> v(n_terms);
  for (auto& p : v)
    for (auto& x : p) x = U(rng);
  return v;
}

void BM_OuterSum_Ours(benchmark::State& state) {
  const auto raw = random_pairs();
  std::vector<Vec3<double>> a, b;
  for (const auto& p : raw) a.push_back({p[0], p[1], p[2]}), b.push_back({p[3], p[4], p[5]});
  for (auto _ : state) {
    Mat3<double> S;
    for (std::size_t e = 0; e < n_terms; ++e) S += grainproof::math::outer(a[e], b[e]);
    benchmark::DoNotOptimize(S);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n_terms));
}
BENCHMARK(BM_OuterSum_Ours);

void BM_OuterSum_Eigen(benchmark::State& state) {
  const auto raw = random_pairs();
  std::vector<Eigen::Vector3d> a, b;
  for (const auto& p : raw) a.emplace_back(p[0], p[1], p[2]), b.emplace_back(p[3], p[4], p[5]);
  for (auto _ : state) {
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (std::size_t e = 0; e < n_terms; ++e) S.noalias() += a[e] * b[e].transpose();
    benchmark::DoNotOptimize(S);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n_terms));
}
BENCHMARK(BM_OuterSum_Eigen);

void BM_CrossSum_Ours(benchmark::State& state) {
  const auto raw = random_pairs();
  std::vector<Vec3<double>> a, b;
  for (const auto& p : raw) a.push_back({p[0], p[1], p[2]}), b.push_back({p[3], p[4], p[5]});
  for (auto _ : state) {
    Vec3<double> s;
    for (std::size_t e = 0; e < n_terms; ++e) s += grainproof::math::cross(a[e], b[e]);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n_terms));
}
BENCHMARK(BM_CrossSum_Ours);

void BM_CrossSum_Eigen(benchmark::State& state) {
  const auto raw = random_pairs();
  std::vector<Eigen::Vector3d> a, b;
  for (const auto& p : raw) a.emplace_back(p[0], p[1], p[2]), b.emplace_back(p[3], p[4], p[5]);
  for (auto _ : state) {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (std::size_t e = 0; e < n_terms; ++e) s += a[e].cross(b[e]);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n_terms));
}
BENCHMARK(BM_CrossSum_Eigen);

// A well-conditioned normal matrix sum x x^T of 20 random points and a random right-hand side.
template <class T>
std::pair<Mat3<T>, Mat3<T>> normal_system() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  Mat3<T> A, B;
  for (int k = 0; k < 20; ++k) {
    const Vec3<T> x{T(U(rng)), T(U(rng)), T(U(rng))};
    A += grainproof::math::outer(x, x);
  }
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) B(i, j) = T(U(rng));
  return {A, B};
}

template <class T>
void BM_Solve3_Ours(benchmark::State& state) {
  const auto [A, B] = normal_system<T>();
  for (auto _ : state) {
    auto X = grainproof::analysis::solve3(A, B, "bench");
    benchmark::DoNotOptimize(X);
  }
}
BENCHMARK_TEMPLATE(BM_Solve3_Ours, double);
BENCHMARK_TEMPLATE(BM_Solve3_Ours, quad);
BENCHMARK_TEMPLATE(BM_Solve3_Ours, mpfr50);

template <class T>
void BM_Solve3_EigenPartialPivLU(benchmark::State& state) {
  const auto [A, B] = normal_system<T>();
  Eigen::Matrix<T, 3, 3> EA, EB;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EA(i, j) = A(std::size_t(i), std::size_t(j)), EB(i, j) = B(std::size_t(i), std::size_t(j));
  for (auto _ : state) {
    Eigen::Matrix<T, 3, 3> X = EA.partialPivLu().solve(EB);
    benchmark::DoNotOptimize(X);
  }
}
BENCHMARK_TEMPLATE(BM_Solve3_EigenPartialPivLU, double);
BENCHMARK_TEMPLATE(BM_Solve3_EigenPartialPivLU, quad);
BENCHMARK_TEMPLATE(BM_Solve3_EigenPartialPivLU, mpfr50);

}  // namespace

BENCHMARK_MAIN();
