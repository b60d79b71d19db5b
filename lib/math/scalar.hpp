// The scalar types grainproof computes in (a scene's `precision`), and the few helpers that differ.
//   double  : IEEE binary64, 53-bit significand (eps 1.1e-16)
//   quad    : boost::multiprecision::float128 (libquadmath __float128), 113 bits (eps 9.6e-35)
//   mpfr50  : boost::multiprecision::mpfr_float_50, 50 decimal digits (~168 bits, eps ~1e-50)
// One templated engine (engine.hpp) is instantiated for each of them; nothing else is copied per type.
#pragma once

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/mpfr.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace grainproof::math {

using quad = boost::multiprecision::float128;
using mpfr50 = boost::multiprecision::mpfr_float_50;

enum class Precision { double_, quad, mpfr50 };

inline const char* precision_name(Precision p) {
  switch (p) {
    case Precision::double_:
      return "double";
    case Precision::quad:
      return "quad";
    case Precision::mpfr50:
      return "mpfr50";
  }
  return "?";
}

template <class T>
struct ScalarTraits;
template <>
struct ScalarTraits<double> {
  static constexpr Precision precision = Precision::double_;
};
template <>
struct ScalarTraits<quad> {
  static constexpr Precision precision = Precision::quad;
};
template <>
struct ScalarTraits<mpfr50> {
  static constexpr Precision precision = Precision::mpfr50;
};

template <class T>
double to_double(const T& x) {
  return static_cast<double>(x);
}

template <class T>
T pi() {
  return boost::math::constants::pi<T>();
}

template <class T>
bool is_finite(const T& x) {
  using boost::multiprecision::isfinite;
  using std::isfinite;
  return isfinite(x);
}

// Machine epsilon of T (unit round-off is half of it).
template <class T>
T epsilon() {
  return std::numeric_limits<T>::epsilon();
}

}  // namespace grainproof::math
