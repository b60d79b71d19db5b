// Tests of the exact field Q(sqrt2, sqrt3) (theory/exact/q23.hpp).
//
// Every numerical claim is checked against an oracle written here, independently of q23.cpp: MPFR
// evaluation of a + b sqrt2 + c sqrt3 + d sqrt6 with a proven error bound, IEEE-754 operations that are
// correctly rounded by the standard (division, sqrt), and the field's automorphisms (conjugates).
#include "theory/exact/q23.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainproof::exact {
namespace {

// ---------------------------------------------------------------------------------------------------
// Oracle

// x evaluated in MPFR at `prec` bits, round to nearest, with a rigorous bound on the absolute error.
// Each term fl(fl(c) * fl(sqrt r)) carries relative error <= 3u + O(u^2) (u = 2^-prec); recursive
// summation of 4 terms adds <= 3u sum|t|. So |x - value| <= 7u sum|t| (1 + O(u)); `error` is set to
// 16u sum|t|, a factor > 2 above that, to absorb the O(u^2) terms and the rounding of the bound itself.
class Oracle {
 public:
  Oracle(const Q23& x, mpfr_prec_t prec) : prec_(prec) {
    static const unsigned long radicand[4] = {1, 2, 3, 6};
    mpfr_inits2(prec, value_, error_, static_cast<mpfr_ptr>(nullptr));
    mpfr_t term, root, abs_sum;
    mpfr_inits2(prec, term, root, abs_sum, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_zero(value_, 1);
    mpfr_set_zero(abs_sum, 1);
    for (int k = 0; k < 4; ++k) {
      mpfr_set_q(term, x.coeff(k).get_mpq_t(), MPFR_RNDN);
      mpfr_set_ui(root, radicand[k], MPFR_RNDN);
      mpfr_sqrt(root, root, MPFR_RNDN);
      mpfr_mul(term, term, root, MPFR_RNDN);
      mpfr_add(value_, value_, term, MPFR_RNDN);
      mpfr_abs(term, term, MPFR_RNDN);
      mpfr_add(abs_sum, abs_sum, term, MPFR_RNDU);
    }
    mpfr_mul_2si(error_, abs_sum, 4 - static_cast<long>(prec), MPFR_RNDU);  // 16 * 2^-prec * sum|t|
    mpfr_clears(term, root, abs_sum, static_cast<mpfr_ptr>(nullptr));
  }
  Oracle(const Oracle&) = delete;
  Oracle& operator=(const Oracle&) = delete;
  ~Oracle() { mpfr_clears(value_, error_, static_cast<mpfr_ptr>(nullptr)); }

  mpfr_srcptr value() const { return value_; }
  mpfr_srcptr error() const { return error_; }
  mpfr_prec_t prec() const { return prec_; }
  bool decides_sign() const { return mpfr_cmpabs(value_, error_) > 0; }
  int sign() const { return mpfr_sgn(value_); }
  // |x - value| <= |value| 2^-bits
  bool relative_error_below(int bits) const {
    if (mpfr_zero_p(value_)) return false;
    if (mpfr_zero_p(error_)) return true;
    return mpfr_get_exp(error_) + bits < mpfr_get_exp(value_) - 1;  // error < 2^e_err, |value| >= 2^(e_val-1)
  }

 private:
  mpfr_prec_t prec_;
  mpfr_t value_, error_;
};

// The oracle at the first precision (start_prec, doubled each time) whose error is below 2^-bits
// relative. Used only where the cancellation in x is deeper than start_prec can see.
std::unique_ptr<Oracle> accurate_oracle(const Q23& x, int bits, mpfr_prec_t start_prec) {
  if (x.is_zero()) return std::make_unique<Oracle>(x, start_prec);  // exact: value 0, error 0
  for (mpfr_prec_t prec = start_prec;; prec *= 2) {
    auto o = std::make_unique<Oracle>(x, prec);
    if (o->relative_error_below(bits)) return o;
  }
}

// An MPFR number as the exact (dyadic) rational it is.
mpq_class to_mpq(mpfr_srcptr r) {
  mpz_class m;
  const mpfr_exp_t e = mpfr_get_z_2exp(m.get_mpz_t(), r);  // r = m 2^e exactly
  mpq_class q =
      e >= 0 ? mpq_class(mpz_class(m << static_cast<unsigned long>(e))) : mpq_class(m, mpz_class(1) << static_cast<unsigned long>(-e));
  q.canonicalize();
  return q;
}

// q rounded in direction `dir` to `bits` significant bits, as an exact (dyadic) rational.
mpq_class to_mpq_rounded(const mpq_class& q, mpfr_prec_t bits, mpfr_rnd_t dir) {
  mpfr_t r;
  mpfr_init2(r, bits);
  mpfr_set_q(r, q.get_mpq_t(), dir);
  const mpq_class out = to_mpq(r);
  mpfr_clear(r);
  return out;
}

// sqrt(radicand), or pi for radicand 0, rounded in direction `dir` to p bits, as an exact rational.
mpq_class rounded(mpfr_prec_t p, int radicand, mpfr_rnd_t dir) {
  mpfr_t r;
  mpfr_init2(r, p);
  if (radicand == 0) {
    mpfr_const_pi(r, dir);
  } else {
    mpfr_set_ui(r, static_cast<unsigned long>(radicand), MPFR_RNDN);
    mpfr_sqrt(r, r, dir);
  }
  const mpq_class q = to_mpq(r);
  mpfr_clear(r);
  return q;
}

// ---------------------------------------------------------------------------------------------------
// Test data

// Rationals with numerator and denominator of up to four digits; zero with probability 1/4 so that
// elements with missing basis terms (including rationals and pure radicals) occur often.
mpq_class random_rational(std::mt19937_64& g) {
  std::uniform_int_distribution<int> coin(0, 3), num(-9999, 9999), den(1, 9999);
  if (coin(g) == 0) return 0;
  mpq_class q(num(g), den(g));
  q.canonicalize();
  return q;
}

Q23 random_element(std::mt19937_64& g) { return Q23(random_rational(g), random_rational(g), random_rational(g), random_rational(g)); }

std::vector<Q23> random_elements(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<Q23> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(random_element(g));
  return out;
}

Q23 pow(Q23 base, int n) {
  Q23 r(1);
  for (int i = 0; i < n; ++i) r *= base;
  return r;
}

// x or pi * x, to run one check through both Q23 and PiTimes.
struct TestValue {
  Q23 x;
  bool times_pi = true;
  double to_double() const { return times_pi ? PiTimes{x}.to_double() : x.to_double(); }
  std::string decimal(int digits) const { return times_pi ? PiTimes{x}.decimal(digits) : x.decimal(digits); }
};

Q23 ten_to_minus(int n) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(n));
  return Q23(mpq_class(mpz_class(1), p));
}

// floor(x * 10^digits) / 10^digits, from an oracle accurate enough that the floor is certain (asserted).
Q23 truncated_decimal(const Q23& x, int digits) {
  const Q23 scaled = x / ten_to_minus(digits);
  auto o = accurate_oracle(scaled, 64, 512);
  mpz_class f;
  mpfr_get_z(f.get_mpz_t(), o->value(), MPFR_RNDD);
  const Q23 lower = Q23(mpq_class(f)) * ten_to_minus(digits);
  // the floor is exact iff lower <= x < lower + 10^-digits, checked in the field itself
  EXPECT_TRUE(lower <= x && x < lower + ten_to_minus(digits)) << x;
  return lower;
}

// Values whose terms cancel to many digits: the hard cases for sign, decimal and to_double.
struct NearCancel {
  std::string what;
  Q23 value;
};

std::vector<NearCancel> near_cancelling() {
  std::vector<NearCancel> out;
  const Q23 s2 = Q23::sqrt2(), s3 = Q23::sqrt3(), s6 = Q23::sqrt6();
  out.push_back({"99 - 70 sqrt2", Q23(99) - Q23(70) * s2});
  out.push_back({"70 sqrt2 - 99", Q23(70) * s2 - Q23(99)});
  // (1 + sqrt2)^n = p + q sqrt2 (Pell numbers); p - q sqrt2 = (1 - sqrt2)^n ~ (-0.414)^n
  for (int n = 1; n <= 300; n += (n < 80 ? 1 : 37)) {
    const Q23 pell = pow(Q23(1) + s2, n);
    out.push_back({"(1-sqrt2)^" + std::to_string(n), Q23(pell.coeff(Q23::one)) - Q23(pell.coeff(Q23::r2)) * s2});
  }
  // (sqrt2 + sqrt3)^8 = a + b sqrt6 minus its decimals truncated to k places (in (0, 10^-k)), and that
  // minus 10^-k (in (-10^-k, 0))
  const Q23 p8 = pow(s2 + s3, 8);
  for (int k : {1, 5, 10, 20, 30, 45, 60}) {
    const Q23 r = truncated_decimal(p8, k);
    out.push_back({"(sqrt2+sqrt3)^8 - trunc" + std::to_string(k), p8 - r});
    out.push_back({"(sqrt2+sqrt3)^8 - trunc" + std::to_string(k) + " - 10^-k", p8 - r - ten_to_minus(k)});
  }
  // 5 sqrt2 - 3 sqrt3 minus a truncated decimal, plus or minus a tiny rational
  const Q23 u = Q23(5) * s2 - Q23(3) * s3;
  for (int k : {10, 25, 40}) {
    const Q23 r = truncated_decimal(u, k);
    for (int t : {2 * k, 2 * k + 7}) {
      out.push_back({"5sqrt2-3sqrt3 - trunc" + std::to_string(k) + " + 10^-" + std::to_string(t), u - r + ten_to_minus(t)});
      out.push_back({"5sqrt2-3sqrt3 - trunc" + std::to_string(k) + " - 10^-" + std::to_string(t), u - r - ten_to_minus(t)});
    }
  }
  // powers of small units with all four basis terms: cancellation of ~5.4 n bits for sqrt2+sqrt3-3
  for (int n : {3, 10, 20, 30, 60, 100}) {
    out.push_back({"(sqrt2+sqrt3-3)^" + std::to_string(n), pow(s2 + s3 - Q23(3), n)});
    out.push_back({"-(sqrt6-sqrt2-1)^" + std::to_string(n), -pow(s6 - s2 - Q23(1), n)});
    out.push_back({"(sqrt2-sqrt3)^" + std::to_string(n), pow(s2 - s3, n)});
    out.push_back({"(sqrt2-sqrt3+sqrt6-2)^" + std::to_string(n), pow(s2 - s3 + s6 - Q23(2), n)});
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------
// Field axioms and the multiplication table

constexpr std::uint64_t seed = 20060601;  // fixed: the same elements on every run

TEST(Q23Field, AdditionAndMultiplicationAreAssociativeAndCommutative) {
  const auto xs = random_elements(300, seed);
  for (std::size_t i = 0; i + 2 < xs.size(); ++i) {
    const Q23 &a = xs[i], &b = xs[i + 1], &c = xs[i + 2];
    EXPECT_EQ((a + b) + c, a + (b + c));
    EXPECT_EQ((a * b) * c, a * (b * c));
    EXPECT_EQ(a + b, b + a);
    EXPECT_EQ(a * b, b * a);
  }
}

TEST(Q23Field, MultiplicationDistributesOverAddition) {
  const auto xs = random_elements(300, seed + 1);
  for (std::size_t i = 0; i + 2 < xs.size(); ++i) {
    const Q23 &a = xs[i], &b = xs[i + 1], &c = xs[i + 2];
    EXPECT_EQ(a * (b + c), a * b + a * c);
    EXPECT_EQ((a - b) * c, a * c - b * c);
  }
}

TEST(Q23Field, IdentitiesAndAdditiveInverse) {
  for (const Q23& a : random_elements(200, seed + 2)) {
    EXPECT_EQ(a + Q23(), a);
    EXPECT_EQ(a * Q23(1), a);
    EXPECT_EQ(a * Q23(), Q23());
    EXPECT_EQ(a + (-a), Q23());
    EXPECT_EQ(a - a, Q23());
    EXPECT_TRUE((a - a).is_zero());
    EXPECT_EQ(-(-a), a);
  }
}

TEST(Q23Field, MultiplicativeInverse) {
  const auto xs = random_elements(300, seed + 3);
  int checked = 0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const Q23 &a = xs[i], &b = xs[i + 1];
    if (a.is_zero() || b.is_zero()) continue;
    ++checked;
    EXPECT_EQ(a * a.inverse(), Q23(1)) << a;
    EXPECT_EQ(a / a, Q23(1)) << a;
    EXPECT_EQ((b / a) * a, b);
    EXPECT_EQ((a * b).inverse(), a.inverse() * b.inverse());
    Q23 c = a;
    c /= c;  // aliasing: divisor and result are the same object
    EXPECT_EQ(c, Q23(1));
  }
  EXPECT_GT(checked, 200);  // the draw must not be mostly zeros (each is zero with probability 1/256)
}

TEST(Q23Field, DivisionByZeroThrows) {
  EXPECT_THROW(Q23(1) / Q23(), std::domain_error);
  EXPECT_THROW(Q23().inverse(), std::domain_error);
  Q23 x = Q23::sqrt2();
  EXPECT_THROW(x /= Q23::sqrt3() - Q23::sqrt3(), std::domain_error);
  EXPECT_EQ(x, Q23::sqrt2());  // a failed division leaves the value as it was
  EXPECT_THROW(Q23::rational(1, 0), std::domain_error);
}

TEST(Q23Field, BasisMultiplicationTable) {
  const Q23 s2 = Q23::sqrt2(), s3 = Q23::sqrt3(), s6 = Q23::sqrt6();
  EXPECT_EQ(s2 * s2, Q23(2));
  EXPECT_EQ(s3 * s3, Q23(3));
  EXPECT_EQ(s6 * s6, Q23(6));
  EXPECT_EQ(s2 * s3, s6);
  EXPECT_EQ(s2 * s6, Q23(2) * s3);
  EXPECT_EQ(s3 * s6, Q23(3) * s2);
  EXPECT_EQ(s2.inverse(), s2 / Q23(2));
  EXPECT_EQ(s6.inverse(), s6 / Q23(6));
}

// The field operations are those of the real numbers: checked numerically (the axioms alone would
// also hold for a consistent but wrong multiplication table). Tolerance: the oracle's own proven bounds.
TEST(Q23Field, OperationsAgreeWithRealArithmetic) {
  const auto xs = random_elements(200, seed + 4);
  const mpfr_prec_t prec = 200;
  mpfr_t lhs, rhs, tol;
  mpfr_inits2(prec, lhs, rhs, tol, static_cast<mpfr_ptr>(nullptr));
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const Q23 &a = xs[i], &b = xs[i + 1];
    const Oracle oa(a, prec), ob(b, prec), prod(a * b, prec), sum(a + b, prec);
    // |a b - fl(a) fl(b)| <= |a| err_b + |b| err_a + err_a err_b + rounding; the bound below
    // uses (|fl a| + err_a)(|fl b| + err_b) - |fl a||fl b| plus the product oracle's error, doubled.
    mpfr_mul(lhs, oa.value(), ob.value(), MPFR_RNDN);
    mpfr_sub(lhs, lhs, prod.value(), MPFR_RNDN);
    mpfr_abs(lhs, lhs, MPFR_RNDN);
    mpfr_abs(rhs, oa.value(), MPFR_RNDU);
    mpfr_add(rhs, rhs, oa.error(), MPFR_RNDU);
    mpfr_abs(tol, ob.value(), MPFR_RNDU);
    mpfr_add(tol, tol, ob.error(), MPFR_RNDU);
    mpfr_mul(tol, tol, rhs, MPFR_RNDU);
    mpfr_mul_2si(tol, tol, 5 - static_cast<long>(prec), MPFR_RNDU);  // 32 u |a||b| covers all of it
    mpfr_add(tol, tol, prod.error(), MPFR_RNDU);
    mpfr_add(tol, tol, oa.error(), MPFR_RNDU);
    mpfr_add(tol, tol, ob.error(), MPFR_RNDU);
    EXPECT_LE(mpfr_cmp(lhs, tol), 0) << a << " * " << b;
    mpfr_add(lhs, oa.value(), ob.value(), MPFR_RNDN);
    mpfr_sub(lhs, lhs, sum.value(), MPFR_RNDN);
    mpfr_abs(lhs, lhs, MPFR_RNDN);
    mpfr_add(tol, oa.error(), ob.error(), MPFR_RNDU);
    mpfr_add(tol, tol, sum.error(), MPFR_RNDU);
    mpfr_mul_2ui(tol, tol, 1, MPFR_RNDU);  // doubled: the subtraction above rounds too
    EXPECT_LE(mpfr_cmp(lhs, tol), 0) << a << " + " << b;
  }
  mpfr_clears(lhs, rhs, tol, static_cast<mpfr_ptr>(nullptr));
}

// The automorphisms sqrt2 -> -sqrt2 and sqrt3 -> -sqrt3 (sqrt6 -> -sqrt6 with either) respect the
// operations, which pins down the multiplication table structurally.
Q23 conj2(const Q23& x) { return {x.coeff(0), -x.coeff(1), x.coeff(2), -x.coeff(3)}; }
Q23 conj3(const Q23& x) { return {x.coeff(0), x.coeff(1), -x.coeff(2), -x.coeff(3)}; }

TEST(Q23Field, ConjugationIsAFieldAutomorphism) {
  const auto xs = random_elements(200, seed + 5);
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const Q23 &a = xs[i], &b = xs[i + 1];
    EXPECT_EQ(conj2(a * b), conj2(a) * conj2(b));
    EXPECT_EQ(conj3(a * b), conj3(a) * conj3(b));
    // the norm to Q is the product of the four conjugates: rational
    EXPECT_TRUE((a * conj2(a) * conj3(a) * conj2(conj3(a))).is_rational()) << a;
  }
}

TEST(Q23Field, MpqConstructorCanonicalizes) {
  // gmpxx does not canonicalize mpq_class(2, 4); equality is structural, so the constructor must
  EXPECT_EQ(Q23(mpq_class(2, 4)), Q23::rational(1, 2));
  EXPECT_EQ(Q23(mpq_class(6, -4), mpq_class(3, 9), 0, 0), Q23(mpq_class(-3, 2), mpq_class(1, 3), 0, 0));
  EXPECT_EQ(Q23::rational(-2, -6), Q23::rational(1, 3));
}

TEST(Q23Field, PredicatesAndCoefficients) {
  const Q23 x(mpq_class(1, 2), 0, mpq_class(-1, 6), 0);
  EXPECT_EQ(x.coeff(Q23::one), mpq_class(1, 2));
  EXPECT_EQ(x.coeff(Q23::r3), mpq_class(-1, 6));
  EXPECT_FALSE(x.is_rational());
  EXPECT_FALSE(x.is_zero());
  EXPECT_TRUE(Q23::rational(7, 3).is_rational());
  EXPECT_TRUE(Q23().is_zero());
  EXPECT_TRUE((Q23::sqrt2() * Q23::sqrt2()).is_rational());
}

// ---------------------------------------------------------------------------------------------------
// Exact sign and order

TEST(Q23Sign, AgreesWithMpfrOnRandomElements) {
  int decided = 0;
  for (const Q23& x : random_elements(500, seed + 6)) {
    if (x.is_zero()) {
      EXPECT_EQ(x.sign(), 0);
      continue;
    }
    const Oracle o(x, 200);
    ASSERT_TRUE(o.decides_sign()) << x;  // random coefficients do not cancel to 200 bits
    EXPECT_EQ(x.sign(), o.sign()) << x;
    ++decided;
  }
  EXPECT_GT(decided, 490);
}

TEST(Q23Sign, AgreesWithMpfrOnNearCancellingElements) {
  for (const auto& [what, x] : near_cancelling()) {
    ASSERT_FALSE(x.is_zero()) << what;
    // 200 bits (the nominal oracle) where that decides; deeper cancellations at a higher precision
    const Oracle o200(x, 200);
    const auto o = o200.decides_sign() ? nullptr : accurate_oracle(x, 8, 400);
    const Oracle& used = o ? *o : o200;
    ASSERT_TRUE(used.decides_sign()) << what;
    EXPECT_EQ(x.sign(), used.sign()) << what << " = " << x;
    EXPECT_EQ((-x).sign(), -used.sign()) << what;
  }
}

TEST(Q23Sign, KnownSigns) {
  const Q23 s2 = Q23::sqrt2(), s3 = Q23::sqrt3(), s6 = Q23::sqrt6();
  // 99^2 = 9801 > 9800 = 2 * 70^2
  EXPECT_EQ((Q23(99) - Q23(70) * s2).sign(), 1);
  // 2 sqrt6 < 5 since 24 < 25, so 5 + 2 sqrt6 - 10 < 0
  EXPECT_EQ((Q23(5) + Q23(2) * s6 - Q23(10)).sign(), -1);
  // sqrt3 - sqrt2 > 0, its inverse is sqrt3 + sqrt2
  EXPECT_EQ((s3 - s2).sign(), 1);
  EXPECT_EQ((s3 - s2).inverse(), s3 + s2);
  EXPECT_EQ(Q23().sign(), 0);
  EXPECT_EQ(Q23::rational(-1, 1000000).sign(), -1);
}

TEST(Q23Order, ComparisonsAreConsistentWithSign) {
  auto xs = random_elements(120, seed + 7);
  for (const auto& nc : near_cancelling()) xs.push_back(nc.value);
  xs.push_back(Q23());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    for (std::size_t j = i; j < xs.size(); j += 7) {
      const Q23 &a = xs[i], &b = xs[j];
      const int s = (a - b).sign();
      EXPECT_EQ(a < b, s < 0);
      EXPECT_EQ(a > b, s > 0);
      EXPECT_EQ(a <= b, s <= 0);
      EXPECT_EQ(a >= b, s >= 0);
      EXPECT_EQ(a == b, s == 0);
      EXPECT_EQ(a != b, s != 0);
      EXPECT_EQ((a < b) + (a == b) + (a > b), 1);  // trichotomy
      EXPECT_EQ(b<a, a> b);
    }
  }
  // an increment far below double resolution is still seen
  const Q23 tiny = ten_to_minus(80);
  EXPECT_LT(Q23::sqrt2(), Q23::sqrt2() + tiny);
  EXPECT_GT(Q23::sqrt6() - tiny, Q23::sqrt6() - tiny - tiny);
  EXPECT_EQ(abs(Q23::sqrt2() - Q23::sqrt3()), Q23::sqrt3() - Q23::sqrt2());
}

TEST(Q23Order, CoeffLessIsAStrictWeakOrderMatchingEquality) {
  const auto xs = random_elements(60, seed + 8);
  const Q23::CoeffLess less;
  for (const Q23& a : xs) {
    EXPECT_FALSE(less(a, a));
    for (const Q23& b : xs) {
      EXPECT_EQ(!less(a, b) && !less(b, a), a == b);
      if (less(a, b)) {
        EXPECT_FALSE(less(b, a));
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------------
// Square roots

TEST(Q23Sqrt, SquaresOfRandomElementsHaveTheirRootFound) {
  const Q23 s2 = Q23::sqrt2(), s3 = Q23::sqrt3(), s6 = Q23::sqrt6();
  // sqrt(2 + sqrt3) = (sqrt2 + sqrt6)/2: ((sqrt2 + sqrt6)/2)^2 = (8 + 4 sqrt3)/4
  const Q23 unit = Q23(2) + s3, unit_root = (s2 + s6) / Q23(2);
  ASSERT_EQ(unit_root * unit_root, unit);
  for (const Q23& r : random_elements(250, seed + 9)) {
    const Q23 ar = abs(r);
    for (const auto& [factor, factor_root] : std::vector<std::pair<Q23, Q23>>{
             {Q23(1), Q23(1)}, {Q23(2), s2}, {Q23(3), s3}, {Q23(6), s6}, {Q23::rational(2, 3), s6 / Q23(3)}, {unit, unit_root}}) {
      const Q23 x = factor * r * r;
      const auto root = x.sqrt();
      ASSERT_TRUE(root.has_value()) << x;
      EXPECT_GE(root->sign(), 0) << x;
      EXPECT_EQ(*root * *root, x);
      EXPECT_EQ(*root, factor_root * ar) << x;
      EXPECT_EQ(sqrt_exact(x), *root);
    }
  }
}

TEST(Q23Sqrt, ChosenRoots) {
  const Q23 s2 = Q23::sqrt2(), s3 = Q23::sqrt3(), s6 = Q23::sqrt6();
  EXPECT_EQ(Q23::rational(2, 3).sqrt(), s6 / Q23(3));
  EXPECT_EQ(Q23::rational(3, 8).sqrt(), s6 / Q23(4));
  EXPECT_EQ(Q23(18).sqrt(), Q23(3) * s2);
  EXPECT_EQ(Q23().sqrt(), Q23());
  EXPECT_EQ((Q23(3) - Q23(2) * s2).sqrt(), s2 - Q23(1));  // (sqrt2 - 1)^2, root positive
  EXPECT_EQ((Q23(5) + Q23(2) * s6).sqrt(), s2 + s3);      // (sqrt2 + sqrt3)^2
  EXPECT_EQ((Q23(5) - Q23(2) * s6).sqrt(), s3 - s2);      // (sqrt3 - sqrt2)^2
  EXPECT_EQ((Q23(2) - s3).sqrt(), (s6 - s2) / Q23(2));    // ((sqrt6 - sqrt2)/2)^2 = (8 - 4 sqrt3)/4
}

// Non-squares, each with a proof that no root exists in K = Q(sqrt2, sqrt3):
// - every embedding of K into C is real (it sends sqrt2 -> +-sqrt2, sqrt3 -> +-sqrt3), so a square y^2
//   has all four conjugates >= 0; an element with a negative conjugate is not a square.
//   1 + sqrt2 -> 1 - sqrt2 < 0.
// - 5: a root would put sqrt5 in K, but the quadratic subfields of K are Q(sqrt2), Q(sqrt3), Q(sqrt6).
// - sqrt6: a root y has y^4 = 6, and x^4 - 6 is irreducible over Q (Eisenstein at 2 or 3), so y would
//   have degree 4 and Q(y) = K; K is normal over Q, so it would hold the other root i y of x^4 - 6, but
//   K is real.
TEST(Q23Sqrt, NonSquaresReturnNullopt) {
  const Q23 s2 = Q23::sqrt2(), s3 = Q23::sqrt3();
  EXPECT_EQ((Q23(1) + s2).sqrt().has_value(), false);
  EXPECT_LT(conj2(Q23(1) + s2).sign(), 0);  // the proof's premise
  EXPECT_EQ(Q23(5).sqrt().has_value(), false);
  EXPECT_EQ(Q23::sqrt6().sqrt().has_value(), false);
  EXPECT_EQ(Q23(7).sqrt().has_value(), false);
  EXPECT_EQ(Q23(-4).sqrt().has_value(), false);
  EXPECT_EQ((Q23(5) * Q23::rational(4, 9)).sqrt().has_value(), false);
  EXPECT_THROW(sqrt_exact(Q23(5)), std::domain_error);
  try {
    sqrt_exact(Q23(1) + s2);
    ADD_FAILURE() << "no exception";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("1 + sqrt(2)"), std::string::npos) << e.what();
  }
  // every element with a negative conjugate, and 5 or 1 + sqrt2 times a square, has no root
  for (const Q23& r : random_elements(250, seed + 10)) {
    if (r.is_zero()) continue;
    const bool negative_conjugate = r.sign() < 0 || conj2(r).sign() < 0 || conj3(r).sign() < 0 || conj2(conj3(r)).sign() < 0;
    if (negative_conjugate) {
      EXPECT_EQ(r.sqrt().has_value(), false) << r;
    }
    EXPECT_EQ((Q23(5) * r * r).sqrt().has_value(), false) << r;
    EXPECT_EQ(((Q23(1) + s2) * r * r).sqrt().has_value(), false) << r;
    EXPECT_EQ(((Q23(2) + s3) * Q23(5) * r * r).sqrt().has_value(), false) << r;
  }
}

// ---------------------------------------------------------------------------------------------------
// Canonical text and parsing

TEST(Q23Text, CanonicalForm) {
  const Q23 s2 = Q23::sqrt2(), s3 = Q23::sqrt3(), s6 = Q23::sqrt6();
  EXPECT_EQ(Q23().str(), "0");
  EXPECT_EQ((s2 - s2).str(), "0");
  EXPECT_EQ(Q23::rational(1, 2).str(), "1/2");
  EXPECT_EQ(Q23::rational(-14, 6).str(), "-7/3");
  EXPECT_EQ(Q23(1).str(), "1");
  EXPECT_EQ((-s3 / Q23(6)).str(), "-sqrt(3)/6");
  EXPECT_EQ((Q23(5) * s2 / Q23(12)).str(), "5*sqrt(2)/12");
  EXPECT_EQ((Q23::rational(1, 2) - s3 / Q23(6)).str(), "1/2 - sqrt(3)/6");
  EXPECT_EQ((s6 - Q23(1) + Q23(2) * s2 - Q23::rational(2, 3) * s3).str(), "-1 + 2*sqrt(2) - 2*sqrt(3)/3 + sqrt(6)");
  EXPECT_EQ(s6.str(), "sqrt(6)");
  EXPECT_EQ((Q23(1) / (Q23(2) * s3)).str(), "sqrt(3)/6");
  std::ostringstream os;
  os << Q23::rational(3, 4) * s6;
  EXPECT_EQ(os.str(), "3*sqrt(6)/4");
}

TEST(Q23Text, PiTimesForm) {
  const Q23 s2 = Q23::sqrt2(), s3 = Q23::sqrt3();
  EXPECT_EQ(PiTimes{s2 / Q23(6)}.str(), "pi*sqrt(2)/6");
  EXPECT_EQ(PiTimes{Q23(5) * s2 / Q23(12)}.str(), "5*pi*sqrt(2)/12");
  EXPECT_EQ(PiTimes{Q23(1)}.str(), "pi");
  EXPECT_EQ(PiTimes{Q23::rational(-1, 3)}.str(), "-pi/3");
  EXPECT_EQ(PiTimes{Q23()}.str(), "0");
  EXPECT_EQ(PiTimes{Q23::rational(1, 2) + s3 / Q23(6)}.str(), "pi*(1/2 + sqrt(3)/6)");
}

TEST(Q23Text, ParseRoundTripsRandomElements) {
  for (const Q23& x : random_elements(400, seed + 11)) {
    EXPECT_EQ(Q23::parse(x.str()), x) << x.str();
    EXPECT_EQ(Q23::parse((-x).str()), -x) << (-x).str();
  }
  for (const auto& nc : near_cancelling()) EXPECT_EQ(Q23::parse(nc.value.str()), nc.value) << nc.what;
}

TEST(Q23Text, ParseAcceptsNonCanonicalSpacingAndLeadingZeros) {
  EXPECT_EQ(Q23::parse("  1/2   -   sqrt(3)/6 "), Q23::rational(1, 2) - Q23::sqrt3() / Q23(6));
  EXPECT_EQ(Q23::parse("1/2 + 1/2"), Q23(1));
  EXPECT_EQ(Q23::parse("010"), Q23(10));  // decimal, not octal
  EXPECT_EQ(Q23::parse("09/018"), Q23::rational(1, 2));
  EXPECT_EQ(Q23::parse("+sqrt(6)"), Q23::sqrt6());
}

// The message must name the whole text, the position, and the offending part.
void expect_parse_error(const std::string& text, const std::string& position, const std::string& offending) {
  try {
    Q23::parse(text);
    ADD_FAILURE() << "no exception for \"" << text << "\"";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("\"" + text + "\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("position " + position), std::string::npos) << msg;
    EXPECT_NE(msg.find(offending), std::string::npos) << msg;
  }
}

TEST(Q23Text, ParseErrorsNameTheOffendingText) {
  expect_parse_error("", "0", "empty");
  expect_parse_error("1 + sqrt(5)", "4", "\"sqrt(5)\"");
  expect_parse_error("1 + sqrt(5)", "4", "sqrt(2), sqrt(3), sqrt(6)");
  expect_parse_error("2*3", "2", "\"3\"");
  expect_parse_error("1/0", "2", "zero denominator");
  expect_parse_error("x", "0", "\"x\"");
  expect_parse_error("1 +", "3", "end of text");
  expect_parse_error("1 sqrt(2)", "2", "\"sqrt(2)\"");
  expect_parse_error("sqrt(2", "6", "')'");
}

// ---------------------------------------------------------------------------------------------------
// Decimal, double and interval output

// Splits a decimal string into sign, significant digits and exponent e (|value| = 0.d1d2... 10^e).
struct SplitDecimal {
  bool neg = false;
  std::string digits;
  long exponent = 0;
};

SplitDecimal split_decimal(const std::string& s) {
  SplitDecimal d;
  std::string m = s;
  if (!m.empty() && m[0] == '-') {
    d.neg = true;
    m.erase(0, 1);
  }
  long exp10 = 0;
  if (const auto e = m.find('e'); e != std::string::npos) {
    exp10 = std::stol(m.substr(e + 1));
    m.erase(e);
  }
  const auto point = m.find('.');
  const std::string int_part = point == std::string::npos ? m : m.substr(0, point);
  const std::string frac_part = point == std::string::npos ? "" : m.substr(point + 1);
  d.digits = int_part + frac_part;
  d.exponent = static_cast<long>(int_part.size()) + exp10;
  while (!d.digits.empty() && d.digits[0] == '0') {
    d.digits.erase(0, 1);
    --d.exponent;
  }
  return d;
}

mpz_class pow10(long n) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(n));
  return p;
}

// 10^n as an exact rational, any sign of n
mpq_class pow10q(long n) { return n >= 0 ? mpq_class(pow10(n)) : mpq_class(mpz_class(1), pow10(-n)); }

// x.decimal(digits) is x correctly rounded:
// (1) the printed value is within half a unit of its last digit of x. Rationals: decided exactly (a tie
//     must end in an even digit). Irrationals: against the oracle, with slack 1e-20 relative on the
//     half unit for the oracle's own error (2^-250 relative, far below the 10^-31 a violation shows).
// (2) irrationals: the same digits as MPFR's rounding of the oracle value (no tie can be that close).
//     Rationals are left out of (2): a binary oracle cannot decide an exact decimal tie.
void expect_correct_decimal(const Q23& x, int digits, const std::string& what) {
  const std::string s = x.decimal(digits);
  SCOPED_TRACE(what + ": " + s);
  const SplitDecimal got = split_decimal(s);
  ASSERT_EQ(static_cast<int>(got.digits.size()), digits);
  const long last = got.exponent - digits;  // the last printed digit is at 10^last
  if (x.is_rational()) {
    mpq_class printed(mpz_class(got.digits, 10));
    printed *= pow10q(last);
    if (got.neg) printed = -printed;
    const mpq_class dist = abs(printed - x.coeff(Q23::one));
    const mpq_class half = pow10q(last) / 2;
    EXPECT_LE(dist, half);
    if (dist == half) {
      EXPECT_EQ((got.digits.back() - '0') % 2, 0) << "tie not rounded to even";
    }
    return;
  }
  const auto o = accurate_oracle(x, 250, 300);  // 300 bits, as many more as cancellation requires
  mpfr_exp_t e = 0;
  char* ref = mpfr_get_str(nullptr, &e, 10, static_cast<size_t>(digits), o->value(), MPFR_RNDN);
  std::string ref_digits = ref;
  mpfr_free_str(ref);
  const bool ref_neg = ref_digits[0] == '-';
  if (ref_neg) ref_digits.erase(0, 1);
  EXPECT_EQ(got.neg, ref_neg);
  EXPECT_EQ(got.digits, ref_digits);
  EXPECT_EQ(got.exponent, static_cast<long>(e));
  const mpfr_prec_t prec = o->prec() + 64;
  mpfr_t printed, half_unit;
  mpfr_inits2(prec, printed, half_unit, static_cast<mpfr_ptr>(nullptr));
  ASSERT_EQ(mpfr_set_str(printed, s.c_str(), 10, MPFR_RNDN), 0) << "not a number: " << s;
  mpfr_sub(printed, printed, o->value(), MPFR_RNDN);
  mpfr_abs(printed, printed, MPFR_RNDN);
  mpfr_set_si(half_unit, 10, MPFR_RNDN);
  mpfr_pow_si(half_unit, half_unit, last, MPFR_RNDN);
  mpfr_div_2ui(half_unit, half_unit, 1, MPFR_RNDN);
  mpfr_mul_d(half_unit, half_unit, 1.0 + 1e-20, MPFR_RNDU);  // slack for the oracle, see above
  EXPECT_LE(mpfr_cmp(printed, half_unit), 0);
  mpfr_clears(printed, half_unit, static_cast<mpfr_ptr>(nullptr));
}

TEST(Q23Decimal, ThirtyCorrectDigitsOnRandomElements) {
  for (const Q23& x : random_elements(200, seed + 12)) {
    if (x.is_zero()) {
      EXPECT_EQ(x.decimal(30), "0");
      continue;
    }
    expect_correct_decimal(x, 30, x.str());
  }
}

TEST(Q23Decimal, ThirtyCorrectDigitsAfterCancellation) {
  for (const auto& [what, x] : near_cancelling()) expect_correct_decimal(x, 30, what);
}

// x = 1 - c sqrt2 with c = 1/fl_p(sqrt2), fl_p = sqrt2 rounded to p bits: at p bits the two terms
// round to an exact cancellation, so an evaluator that reads "computed 0" as "infinitely many bits
// lost" (or as the answer) fails for whichever p it works at. Regression: the first version of
// q23.cpp asked MPFR for two billion bits here. |x| ~ 2^-p, a cancellation of only ~p bits.
std::vector<Q23> exact_rounding_cancellations() {
  std::vector<Q23> out;
  for (mpfr_prec_t p = 53; p <= 700; ++p) {
    const mpq_class fl = rounded(p, 2, MPFR_RNDN);
    out.push_back(Q23(1) - Q23(mpq_class(1 / fl)) * Q23::sqrt2());
  }
  return out;
}

TEST(Q23Decimal, TermsRoundingToExactCancellation) {
  for (const Q23& x : exact_rounding_cancellations()) {
    const auto o = accurate_oracle(x, 200, 300);
    EXPECT_EQ(x.sign(), o->sign()) << x;  // the sign is that of fl_p(sqrt2) - sqrt2
    expect_correct_decimal(x, 30, x.str());
    EXPECT_EQ(x.to_double(), mpfr_get_d(o->value(), MPFR_RNDN)) << x;
    const auto [lo, hi] = x.to_interval();
    EXPECT_GE(mpfr_cmp_d(o->value(), lo), 0) << x;
    EXPECT_LE(mpfr_cmp_d(o->value(), hi), 0) << x;
  }
}

TEST(Q23Decimal, OtherDigitCounts) {
  for (const Q23& x : random_elements(60, seed + 13)) {
    if (x.is_zero()) continue;
    for (int digits : {1, 2, 7, 17, 60}) expect_correct_decimal(x, digits, x.str());
  }
}

// Rationals are rounded exactly, ties to even (a binary enclosure could never decide a tie).
TEST(Q23Decimal, RationalsRoundExactlyWithTiesToEven) {
  EXPECT_EQ(Q23::rational(1, 4).decimal(1), "0.2");
  EXPECT_EQ(Q23::rational(3, 4).decimal(1), "0.8");
  EXPECT_EQ(Q23::rational(-1, 8).decimal(2), "-0.12");
  EXPECT_EQ(Q23::rational(1999, 200).decimal(3), "10.0");  // 9.995 -> 10.0 (999 is odd: up)
  EXPECT_EQ(Q23::rational(1997, 200).decimal(3), "9.98");  // 9.985 -> 9.98 (998 is even: down)
  EXPECT_EQ(Q23::rational(1, 3).decimal(5), "0.33333");
  EXPECT_EQ(Q23::rational(2, 3).decimal(3), "0.667");
  EXPECT_EQ(Q23(10).decimal(6), "10.0000");
  EXPECT_EQ(Q23(123456789).decimal(3), "1.23e8");
  EXPECT_EQ(Q23::rational(1, 1000).decimal(2), "0.0010");
  EXPECT_EQ(Q23::rational(7, 100000000).decimal(1), "0.00000007");
  EXPECT_EQ((Q23::rational(-7, 1) * ten_to_minus(25)).decimal(2), "-7.0e-25");
  EXPECT_EQ((Q23(7) * ten_to_minus(25)).decimal(1), "7e-25");
  EXPECT_EQ(Q23(1).decimal(30), "1." + std::string(29, '0'));
  for (const Q23& x : random_elements(100, seed + 14))
    if (x.is_rational() && !x.is_zero()) expect_correct_decimal(x, 30, x.str());
}

TEST(Q23Decimal, RejectsNonPositiveDigitCounts) {
  try {
    (void)Q23::sqrt2().decimal(0);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("digits = 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)PiTimes{Q23(1)}.decimal(-3), std::invalid_argument);
}

TEST(Q23Decimal, PiTimesDecimal) {
  // pi * x against the oracle value times MPFR's pi, both at 400 bits (error 2^-390 relative)
  for (const Q23& x : random_elements(60, seed + 15)) {
    if (x.is_zero()) {
      EXPECT_EQ(PiTimes{x}.decimal(30), "0");
      continue;
    }
    const Oracle o(x, 400);
    ASSERT_TRUE(o.relative_error_below(300)) << x;
    mpfr_t v, pi;
    mpfr_inits2(400, v, pi, static_cast<mpfr_ptr>(nullptr));
    mpfr_const_pi(pi, MPFR_RNDN);
    mpfr_mul(v, o.value(), pi, MPFR_RNDN);
    mpfr_exp_t e = 0;
    char* ref = mpfr_get_str(nullptr, &e, 10, 30, v, MPFR_RNDN);
    std::string ref_digits = ref;
    mpfr_free_str(ref);
    const SplitDecimal got = split_decimal(PiTimes{x}.decimal(30));
    EXPECT_EQ((got.neg ? "-" : "") + got.digits, ref_digits) << x;
    EXPECT_EQ(got.exponent, static_cast<long>(e)) << x;
    EXPECT_EQ(PiTimes{x}.to_double(), mpfr_get_d(v, MPFR_RNDN)) << x;
    mpfr_clears(v, pi, static_cast<mpfr_ptr>(nullptr));
  }
}

TEST(Q23Double, CorrectlyRoundedAgainstIeeeOperations) {
  // IEEE-754 sqrt and division are correctly rounded, an oracle independent of MPFR
  EXPECT_EQ(Q23::sqrt2().to_double(), std::sqrt(2.0));
  EXPECT_EQ(Q23::sqrt3().to_double(), std::sqrt(3.0));
  EXPECT_EQ(Q23::sqrt6().to_double(), std::sqrt(6.0));
  std::mt19937_64 g(seed + 16);
  std::uniform_int_distribution<long> num(-999999, 999999), den(1, 999999);
  for (int i = 0; i < 500; ++i) {
    const long p = num(g), q = den(g);
    EXPECT_EQ(Q23::rational(p, q).to_double(), static_cast<double>(p) / static_cast<double>(q)) << p << "/" << q;
  }
}

TEST(Q23Double, CorrectlyRoundedAgainstMpfr) {
  auto xs = random_elements(300, seed + 17);
  for (const auto& nc : near_cancelling()) xs.push_back(nc.value);
  for (const Q23& x : xs) {
    const auto o = accurate_oracle(x, 200, 300);  // 2^-200: no double midpoint is that close to these
    EXPECT_EQ(x.to_double(), mpfr_get_d(o->value(), MPFR_RNDN)) << x;
  }
  EXPECT_EQ(Q23().to_double(), 0.0);
}

TEST(Q23Double, ExactMidpointsRoundToEven) {
  const Q23 ulp_half = Q23(mpq_class(1, 2)) * Q23(mpq_class(std::ldexp(1.0, -52)));  // 2^-53
  // 1 + 2^-53 is the midpoint of 1 and 1 + 2^-52: ties to even gives 1
  EXPECT_EQ((Q23(1) + ulp_half).to_double(), 1.0);
  // 1 + 3 2^-53 is the midpoint of 1 + 2^-52 and 1 + 2^-51: ties to even gives 1 + 2^-51
  EXPECT_EQ((Q23(1) + Q23(3) * ulp_half).to_double(), 1.0 + std::ldexp(1.0, -51));
  // rationals just off that midpoint: the side decides, however close (non-dyadic offsets 3^-k as well)
  for (int k : {60, 200, 1000, 3000}) {
    const Q23 off(mpq_class(mpz_class(1), mpz_class(1) << k));
    mpz_class p3;
    mpz_ui_pow_ui(p3.get_mpz_t(), 3, static_cast<unsigned long>(k));
    const Q23 off3(mpq_class(mpz_class(1), p3));
    for (const Q23& d : {off, off3}) {
      EXPECT_EQ((Q23(1) + ulp_half + d).to_double(), 1.0 + std::ldexp(1.0, -52)) << k;
      EXPECT_EQ((Q23(1) + ulp_half - d).to_double(), 1.0) << k;
      EXPECT_EQ((-Q23(1) - ulp_half - d).to_double(), -1.0 - std::ldexp(1.0, -52)) << k;
    }
  }
  EXPECT_EQ(Q23::rational(3, 8).to_double(), 0.375);
  EXPECT_EQ(Q23::rational(-1, 2).to_interval(), std::make_pair(-0.5, -0.5));
}

// Values within 2^-p (relative) of a rounding boundary M, on a side known by construction:
// x = (M / r_down) r > M because r > r_down, and x = (M / r_up) r < M. Only an evaluator whose
// enclosures are rigorous (every rounding towards the side of the bound) gets all of these right:
// they are closer to the boundary than a fixed working precision resolves.
TEST(Q23Double, NearRoundingBoundariesRoundToTheCorrectSide) {
  const mpq_class double_midpoint = mpq_class(1) + mpq_class(mpz_class(1), mpz_class(1) << 53);  // 1 + 2^-53
  const double below = 1.0, above = 1.0 + std::ldexp(1.0, -52);
  const mpq_class decimal_midpoint(3, 20);  // 0.15, the tie of 0.1 and 0.2 at one digit
  const Q23 radical[4] = {Q23(), Q23::sqrt2(), Q23::sqrt3(), Q23::sqrt6()};
  for (mpfr_prec_t p : {150, 300, 1000}) {
    for (int k : {0, 2, 3, 6}) {  // 0: pi
      SCOPED_TRACE("p = " + std::to_string(p) + ", radical " + std::to_string(k));
      const int b = k == 0 ? 0 : k == 2 ? 1 : k == 3 ? 2 : 3;
      auto value = [&](const mpq_class& m, mpfr_rnd_t dir, int sign) {
        const Q23 c(mpq_class(sign * m / rounded(p, k, dir)));
        return k == 0 ? TestValue{c} : TestValue{c * radical[b], false};
      };
      for (int sign : {1, -1}) {
        const TestValue up = value(double_midpoint, MPFR_RNDD, sign), down = value(double_midpoint, MPFR_RNDU, sign);
        EXPECT_EQ(up.to_double(), sign * above);
        EXPECT_EQ(down.to_double(), sign * below);
        const TestValue dec_up = value(decimal_midpoint, MPFR_RNDD, sign);
        const TestValue dec_down = value(decimal_midpoint, MPFR_RNDU, sign);
        EXPECT_EQ(dec_up.decimal(1), sign > 0 ? "0.2" : "-0.2");
        EXPECT_EQ(dec_down.decimal(1), sign > 0 ? "0.1" : "-0.1");
        if (k != 0) {
          const auto [lo, hi] = up.x.to_interval();
          EXPECT_EQ(sign > 0 ? lo : -hi, below);
          EXPECT_EQ(sign > 0 ? hi : -lo, above);
        }
      }
    }
  }
}

// Side of pi * c relative to m (c, m rational), decided with pi enclosed at 8000 bits by directed
// rounding; the values used are at least ~2^-450 away from m relative, far above 2^-7990.
int side_of_pi_times(const mpq_class& c, const mpq_class& m) {
  mpfr_t lo, hi;
  mpfr_inits2(8000, lo, hi, static_cast<mpfr_ptr>(nullptr));
  mpfr_const_pi(lo, MPFR_RNDD);
  mpfr_const_pi(hi, MPFR_RNDU);
  const mpq_class lo_q = c * to_mpq(sgn(c) >= 0 ? lo : hi), hi_q = c * to_mpq(sgn(c) >= 0 ? hi : lo);
  mpfr_clears(lo, hi, static_cast<mpfr_ptr>(nullptr));
  if (lo_q > m) return 1;
  if (hi_q < m) return -1;
  ADD_FAILURE() << "pi * c not separated from m at 8000 bits";
  return 0;
}

// Values c r (r = sqrt2, sqrt3, sqrt6 or pi) closer to a rounding boundary m than a working precision
// of q bits resolves: c = m / r rounded down and up to q bits (exact at q bits), so |c r - m| < 2^-q m,
// for every q from 100 to 450: whatever precisions an evaluator works at, some of these sit right at
// them. The expected side of m is decided exactly (Q23 sign) or, for pi, by side_of_pi_times.
struct Boundary {
  mpq_class m;
  double toward, away;               // double midpoints: the neighbours below / above m in magnitude
  std::string dec_toward, dec_away;  // decimal midpoints: the one-digit neighbours
};

TEST(Q23Double, DyadicMultiplesOfRadicalsNearRoundingBoundaries) {
  const mpq_class h(mpz_class(1), mpz_class(1) << 53);  // 2^-53, half an ulp of [1, 2)
  const std::vector<Boundary> boundaries = {
      {1 + h, 1.0, 1.0 + std::ldexp(1.0, -52), "", ""},
      {1 + 3 * h, 1.0 + std::ldexp(1.0, -52), 1.0 + std::ldexp(1.0, -51), "", ""},
      {mpq_class(3, 2) + h, 1.5, 1.5 + std::ldexp(1.0, -52), "", ""},
      {mpq_class(3, 20), 0, 0, "0.1", "0.2"},
      {mpq_class(1, 4), 0, 0, "0.2", "0.3"},
      {mpq_class(13, 20), 0, 0, "0.6", "0.7"},
  };
  const Q23 radical[4] = {Q23(), Q23::sqrt2(), Q23::sqrt3(), Q23::sqrt6()};
  const int radicand[4] = {0, 2, 3, 6};
  int above = 0, below = 0;
  for (int b = 0; b < 4; ++b) {
    const mpq_class r = rounded(700, radicand[b], MPFR_RNDN);  // only to aim c near m / r
    for (const Boundary& bd : boundaries) {
      for (mpfr_prec_t q = 100; q <= 450; q += 1) {
        for (mpfr_rnd_t dir : {MPFR_RNDD, MPFR_RNDU}) {
          const mpq_class c = to_mpq_rounded(bd.m / r, q, dir);
          for (int sign : {1, -1}) {
            const mpq_class sc = sign * c, sm = sign * bd.m;
            const int side = b == 0 ? side_of_pi_times(sc, sm) : (Q23(sc) * radical[b] - Q23(sm)).sign();
            const bool away = side * sign > 0;  // farther from zero than m
            (away ? above : below) += 1;
            const TestValue x = b == 0 ? TestValue{Q23(sc)} : TestValue{Q23(sc) * radical[b], false};
            SCOPED_TRACE("radical " + std::to_string(radicand[b]) + ", m = " + bd.m.get_str() + ", q = " + std::to_string(q) + ", sign " +
                         std::to_string(sign));
            if (bd.dec_away.empty()) {
              EXPECT_EQ(x.to_double(), sign * (away ? bd.away : bd.toward));
            } else {
              EXPECT_EQ(x.decimal(1), (sign < 0 ? "-" : "") + (away ? bd.dec_away : bd.dec_toward));
            }
          }
        }
      }
    }
  }
  EXPECT_GT(above, 5000);  // both sides of the boundaries occur often
  EXPECT_GT(below, 5000);
}

TEST(Q23Interval, ContainsTheValueAndIsAtMostOneUlpWide) {
  auto xs = random_elements(300, seed + 18);
  for (const auto& nc : near_cancelling()) xs.push_back(nc.value);
  xs.push_back(Q23::rational(1, 3));
  for (const Q23& x : xs) {
    const auto [lo, hi] = x.to_interval();
    ASSERT_LE(lo, hi) << x;
    if (lo == hi) {
      EXPECT_EQ(Q23(mpq_class(lo)), x) << "point interval for a value that is not a double: " << x;
      continue;
    }
    EXPECT_EQ(std::nextafter(lo, std::numeric_limits<double>::infinity()), hi) << x;
    // lo <= x <= hi, decided by an oracle whose error is far below the distance to the bounds
    const auto o = accurate_oracle(x, 200, 300);
    mpfr_t t;
    mpfr_init2(t, o->prec());
    mpfr_sub(t, o->value(), o->error(), MPFR_RNDD);
    EXPECT_GE(mpfr_cmp_d(t, lo), 0) << x;
    mpfr_add(t, o->value(), o->error(), MPFR_RNDU);
    EXPECT_LE(mpfr_cmp_d(t, hi), 0) << x;
    mpfr_clear(t);
    // and the interval holds the correctly rounded double
    EXPECT_TRUE(x.to_double() == lo || x.to_double() == hi) << x;
  }
  EXPECT_EQ(Q23().to_interval(), std::make_pair(0.0, 0.0));
}

}  // namespace
}  // namespace grainproof::exact
