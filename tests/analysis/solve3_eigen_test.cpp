// The hand-written 3x3 solve of the strain fits (analysis::solve3, lib/analysis/scalar_ops.hpp) against
// Eigen's PartialPivLU on the same systems, in the three working precisions (Eigen takes Boost.Multiprecision
// scalars through boost/multiprecision/eigen.hpp). Both are Gaussian elimination with partial pivoting; they
// differ only in the order of the substitution's operations (Eigen subtracts column by column and, for a
// matrix right-hand side, multiplies by the pivot's reciprocal), so they agree to a few units of round-off
// times the condition number -- but not bit for bit, which is why the analysis keeps solve3: every strain
// printed with 17 digits would change in its last digit (bench/linalg_bench.cpp has the timings).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <boost/multiprecision/eigen.hpp>

#include <limits>
#include <random>

#include "lib/analysis/cell.hpp"
#include "lib/analysis/dense.hpp"
#include "lib/analysis/scalar_ops.hpp"
#include "lib/math/scalar.hpp"

namespace {

namespace ga = grainproof::analysis;
using grainproof::math::Mat3;
using grainproof::math::Vec3;

template <class T>
void agrees_with_eigen(int systems) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  int bitwise_equal = 0;
  for (int s = 0; s < systems; ++s) {
    // A normal matrix sum x x^T of 20 points (a strain fit's A of eq. 33 or F of eq. 39) and a random B.
    Mat3<T> A, B;
    for (int k = 0; k < 20; ++k) {
      const Vec3<T> x{T(U(rng)), T(U(rng)), T(U(rng))};
      A += grainproof::math::outer(x, x);
    }
    Eigen::Matrix<T, 3, 3> EA, EB;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        B(i, j) = T(U(rng));
        EA(int(i), int(j)) = A(i, j);
        EB(int(i), int(j)) = B(i, j);
      }
    const Mat3<T> X = ga::solve3(A, B, "test");
    const Eigen::Matrix<T, 3, 3> EX = EA.partialPivLu().solve(EB);
    // Backward-stable both: |X - X_eigen| <= c eps cond(A) |X|. cond(A) of 20 random points is ~5..50
    // (computed below, exactly as the bound needs it); c = 64 covers the few dozen operations of a 3x3 solve.
    // (in double: a bound needs only its size, and Eigen's SVD does not build for float128's numeric_limits)
    Eigen::Matrix3d Ad;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Ad(i, j) = static_cast<double>(EA(i, j));
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(Ad);
    const T cond = T(svd.singularValues()(0) / svd.singularValues()(2));
    T diff(0), size(0);
    bool same = true;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        const T d = X(i, j) - EX(int(i), int(j));
        diff += d * d;
        size += X(i, j) * X(i, j);
        same = same && d == T(0);
      }
    bitwise_equal += same;
    EXPECT_LE(ga::sqrt_of(diff), T(64) * std::numeric_limits<T>::epsilon() * cond * ga::sqrt_of(size)) << "system " << s;
  }
  // Not a requirement, a record: most systems differ in some last bit (measured: ~95% of them in double).
  ::testing::Test::RecordProperty("bitwise_equal", bitwise_equal);
  ::testing::Test::RecordProperty("systems", systems);
}

}  // namespace

TEST(Solve3, AgreesWithEigenPartialPivLUInDouble) { agrees_with_eigen<double>(2000); }
TEST(Solve3, AgreesWithEigenPartialPivLUInQuad) { agrees_with_eigen<grainproof::math::quad>(300); }
TEST(Solve3, AgreesWithEigenPartialPivLUInMpfr50) { agrees_with_eigen<grainproof::math::mpfr50>(50); }

// inverse3 (dense.hpp, Eigen's LU): A A^-1 = I to round-off in every precision -- 16 eps per entry covers the
// ~10 operations of each product entry for these well-conditioned cells (condition ~2) -- and a singular
// matrix is rejected. Cell::general uses it for a sheared periodic cell.
template <class T>
void inverse_is_inverse() {
  Mat3<T> h;
  h(0, 0) = T(2);
  h(1, 1) = T(3);
  h(2, 2) = T(5);
  h(0, 1) = T(1) / T(3);  // a sheared cell: the cell vectors' columns are not orthogonal
  h(1, 2) = T(-1) / T(7);
  const auto cell = ga::Cell<T>::general({}, h);
  const Mat3<T> P = h * cell.h_inv;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_LE(ga::abs_of(P(i, j) - T(i == j ? 1 : 0)), T(16) * std::numeric_limits<T>::epsilon()) << i << j;
  Mat3<T> singular = h;
  for (std::size_t j = 0; j < 3; ++j) singular(2, j) = singular(0, j) + singular(1, j);
  EXPECT_THROW(ga::inverse3(singular, "test"), std::domain_error);
}

TEST(Inverse3, EigenInverseOfAShearedCellInDouble) { inverse_is_inverse<double>(); }
TEST(Inverse3, EigenInverseOfAShearedCellInQuad) { inverse_is_inverse<grainproof::math::quad>(); }
TEST(Inverse3, EigenInverseOfAShearedCellInMpfr50) { inverse_is_inverse<grainproof::math::mpfr50>(); }
