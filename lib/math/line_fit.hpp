// Ordinary least squares of a straight line, the one fit grainproof uses (EMT slopes, stress-strain slopes,
// report figures). Closed form over centered sums (no normal equations: their condition number is the square).
#pragma once

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainproof::math {

template <class T>
struct LinearFit {
  T slope{0}, intercept{0};
  T slope_stderr{0}, intercept_stderr{0};  // standard uncertainties (residual variance with n - 2 dof)
  T residual_rms{0};
  std::size_t n = 0;
};

// Ordinary least squares y = intercept + slope x. Throws if n < 3 or all x are equal.
template <class T>
LinearFit<T> fit_line(const std::vector<T>& x, const std::vector<T>& y) {
  using std::sqrt;
  if (x.size() != y.size())
    throw std::invalid_argument("fit: " + std::to_string(x.size()) + " strains for " + std::to_string(y.size()) + " stresses");
  const std::size_t n = x.size();
  if (n < 3) throw std::invalid_argument("fit: " + std::to_string(n) + " points in the linear range (needs >= 3 for an uncertainty)");
  T xm(0), ym(0);
  for (std::size_t k = 0; k < n; ++k) {
    xm += x[k];
    ym += y[k];
  }
  xm /= T(static_cast<long>(n));
  ym /= T(static_cast<long>(n));
  T sxx(0), sxy(0);
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (x[k] - xm) * (x[k] - xm);
    sxy += (x[k] - xm) * (y[k] - ym);
  }
  if (!(sxx > T(0))) throw std::invalid_argument("fit: all strains in the linear range are equal (no slope)");
  LinearFit<T> f;
  f.n = n;
  f.slope = sxy / sxx;
  f.intercept = ym - f.slope * xm;
  T ssr(0);
  for (std::size_t k = 0; k < n; ++k) {
    const T r = y[k] - f.intercept - f.slope * x[k];
    ssr += r * r;
  }
  const T s2 = ssr / T(static_cast<long>(n - 2));
  f.slope_stderr = sqrt(s2 / sxx);
  f.intercept_stderr = sqrt(s2 * (T(1) / T(static_cast<long>(n)) + xm * xm / sxx));
  f.residual_rms = sqrt(ssr / T(static_cast<long>(n)));
  return f;
}

}  // namespace grainproof::math
