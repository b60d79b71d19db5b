// Exact numbers of the field Q(sqrt2, sqrt3): x = a + b*sqrt(2) + c*sqrt(3) + d*sqrt(6), a..d rational (GMP).
//
// Every HCP quantity of the thesis (normals, fabric, EMT, cell volumes, Voronoi faces, complementary area
// and dual branch vectors) lies in this field, so the theory is computed with exact equality and exact
// sign. Why a field of our own rather than CGAL's Lazy_exact_nt<CORE::Expr> with sqrt: the field has a
// unique canonical form (four rationals), so equality is structural, printing is canonical, and a value
// can be compared with the SymPy oracle by its coefficients; CORE expressions have neither property.
#pragma once

#include <gmpxx.h>

#include <array>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace grainproof::exact {

class Q23 {
 public:
  // Coefficient index of each basis element 1, sqrt2, sqrt3, sqrt6.
  enum Basis { one = 0, r2 = 1, r3 = 2, r6 = 3 };

  Q23() = default;
  Q23(int v) : c_{mpq_class(v), 0, 0, 0} {}                           // NOLINT(google-explicit-constructor)
  Q23(long v) : c_{mpq_class(v), 0, 0, 0} {}                          // NOLINT(google-explicit-constructor)
  Q23(const mpq_class& v) : c_{v, 0, 0, 0} { c_[0].canonicalize(); }  // NOLINT(google-explicit-constructor)
  Q23(mpq_class a, mpq_class b, mpq_class c, mpq_class d);            // a + b sqrt2 + c sqrt3 + d sqrt6

  static Q23 rational(long num, long den = 1);
  static Q23 sqrt2() { return {0, 1, 0, 0}; }
  static Q23 sqrt3() { return {0, 0, 1, 0}; }
  static Q23 sqrt6() { return {0, 0, 0, 1}; }

  const mpq_class& coeff(int basis) const { return c_[static_cast<std::size_t>(basis)]; }
  bool is_zero() const;
  bool is_rational() const;
  int sign() const;  // exact: -1, 0, +1

  Q23 operator-() const;
  Q23& operator+=(const Q23& o);
  Q23& operator-=(const Q23& o);
  Q23& operator*=(const Q23& o);
  Q23& operator/=(const Q23& o);  // throws std::domain_error on division by zero
  Q23 inverse() const;            // throws std::domain_error for zero

  friend Q23 operator+(Q23 a, const Q23& b) { return a += b; }
  friend Q23 operator-(Q23 a, const Q23& b) { return a -= b; }
  friend Q23 operator*(Q23 a, const Q23& b) { return a *= b; }
  friend Q23 operator/(Q23 a, const Q23& b) { return a /= b; }
  friend bool operator==(const Q23& a, const Q23& b) { return a.c_ == b.c_; }
  friend bool operator!=(const Q23& a, const Q23& b) { return !(a == b); }
  friend bool operator<(const Q23& a, const Q23& b) { return (a - b).sign() < 0; }
  friend bool operator>(const Q23& a, const Q23& b) { return (a - b).sign() > 0; }
  friend bool operator<=(const Q23& a, const Q23& b) { return (a - b).sign() <= 0; }
  friend bool operator>=(const Q23& a, const Q23& b) { return (a - b).sign() >= 0; }

  // The square root if it lies in the field (e.g. sqrt(2/3) = sqrt(6)/3), else nullopt. Non-negative.
  std::optional<Q23> sqrt() const;

  // Canonical radical form: terms in the order 1, sqrt(2), sqrt(3), sqrt(6), each coefficient in lowest
  // terms, e.g. "5*sqrt(2)/12", "1/2 - sqrt(3)/6", "0". parse() reads it back (round trip).
  std::string str() const;
  static Q23 parse(std::string_view text);  // throws std::invalid_argument naming the offending text

  // Decimal correctly rounded to `digits` significant digits (round half to even; MPFR enclosures by
  // directed rounding, precision raised until the rounding is decided, so cancellation costs time, never
  // digits), e.g. "0.353553390593273762200422181052". Throws std::invalid_argument for digits < 1.
  std::string decimal(int digits = 30) const;
  double to_double() const;  // correctly rounded (to nearest, ties to even)
  // Doubles lo <= x <= hi, adjacent (or equal when x is a double).
  std::pair<double, double> to_interval() const;

  // Lexicographic order of the coefficients: a total order for use as a map key (not the numeric order).
  struct CoeffLess {
    bool operator()(const Q23& a, const Q23& b) const;
  };

 private:
  std::array<mpq_class, 4> c_{};
};

std::ostream& operator<<(std::ostream& os, const Q23& x);

// sqrt that must exist in the field: throws std::domain_error naming the value otherwise.
Q23 sqrt_exact(const Q23& x);
inline Q23 abs(const Q23& x) { return x.sign() < 0 ? -x : x; }

// A number pi * x with x in Q(sqrt2, sqrt3): volumes of spheres and volume fractions keep pi symbolic.
struct PiTimes {
  Q23 coefficient;
  std::string str() const;  // "pi*sqrt(2)/6", "pi*(1/2 + sqrt(3)/6)"
  std::string decimal(int digits = 30) const;
  double to_double() const;
};

}  // namespace grainproof::exact
