// The elastic modulus tensor from stress-strain slopes (sec. 5.2.4, "The EMT from several snapshots"):
// a strain-controlled run moves one strain component J (a wall compression gives a normal one, a shear run
// a shear one); column J of C is the slope d sigma_I / d eps_J of each stress component over the linear
// range, by ordinary least squares, with its standard uncertainty
//   s_b = sqrt( sum r^2 / (n - 2) / sum (eps - mean eps)^2 ).
// Strains in Voigt form carry engineering shear (eps_4 = 2 eps_23, ...), stresses are tensors, tension
// positive (stress.hpp), so a compression (eps < 0, sigma < 0) gives positive slopes.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/analysis/scalar_ops.hpp"
#include "lib/math/line_fit.hpp"
#include "lib/math/voigt.hpp"

namespace grainproof::analysis {

// One snapshot of a strain-controlled run.
template <class T>
struct StressStrainSample {
  std::array<T, 6> strain{};  // Voigt, engineering shear
  math::Mat3<T> stress;       // tension positive
};

// The linear range: the samples whose controlled strain eps_J lies in [lo, hi] (default: all).
template <class T>
struct StrainRange {
  std::optional<T> lo, hi;
};

template <class T>
struct EmtColumn {
  std::size_t J = 0;                      // the controlled Voigt strain component
  std::array<math::LinearFit<T>, 6> fit;  // fit[I]: sigma_I against eps_J
};

// Column J of C from a run where only eps_J changes. Throws if J > 5, or if another strain component moves
// by more than `other_tolerance` times the range of eps_J (the column would mix two strains).
template <class T>
EmtColumn<T> emt_column(std::size_t J, const std::vector<StressStrainSample<T>>& run, const StrainRange<T>& range = {},
                        double other_tolerance = 1e-9) {
  if (J > 5) throw std::invalid_argument("emt slopes: strain component J = " + std::to_string(J) + " must be 0..5 (Voigt)");
  std::vector<const StressStrainSample<T>*> used;
  for (const auto& s : run)
    if ((!range.lo || s.strain[J] >= *range.lo) && (!range.hi || s.strain[J] <= *range.hi)) used.push_back(&s);
  std::vector<T> x;
  for (const auto* s : used) x.push_back(s->strain[J]);
  T xmin = x.empty() ? T(0) : x[0], xmax = xmin;
  for (const auto& v : x) {
    xmin = std::min<T>(xmin, v);
    xmax = std::max<T>(xmax, v);
  }
  for (std::size_t K = 0; K < 6; ++K) {
    if (K == J || used.empty()) continue;
    T kmin = used[0]->strain[K], kmax = kmin;
    for (const auto* s : used) {
      kmin = std::min<T>(kmin, s->strain[K]);
      kmax = std::max<T>(kmax, s->strain[K]);
    }
    if (as_double(kmax - kmin) > other_tolerance * as_double(xmax - xmin))
      throw std::invalid_argument("emt slopes: strain component " + std::to_string(K) + " changes by " +
                                  std::to_string(as_double(kmax - kmin)) + " in a run controlling component " + std::to_string(J) +
                                  " (one column per run needs the other strains fixed)");
  }
  EmtColumn<T> col;
  col.J = J;
  for (std::size_t I = 0; I < 6; ++I) {
    const auto [i, j] = math::voigt_pairs[I];
    std::vector<T> y;
    for (const auto* s : used) y.push_back(s->stress(i, j));
    col.fit[I] = math::fit_line(x, y);
  }
  return col;
}

// C and its standard uncertainties from the columns measured (missing columns stay zero, known[J] false).
template <class T>
struct EmtFromSlopes {
  math::Voigt6<T> C, uncertainty;
  std::array<bool, 6> known{};
};
template <class T>
EmtFromSlopes<T> assemble_emt(const std::vector<EmtColumn<T>>& columns) {
  EmtFromSlopes<T> out;
  for (const auto& col : columns) {
    if (out.known[col.J]) throw std::invalid_argument("emt slopes: column " + std::to_string(col.J) + " given twice");
    out.known[col.J] = true;
    for (std::size_t I = 0; I < 6; ++I) {
      out.C(I, col.J) = col.fit[I].slope;
      out.uncertainty(I, col.J) = col.fit[I].slope_stderr;
    }
  }
  return out;
}

}  // namespace grainproof::analysis
