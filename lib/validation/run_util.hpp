// Small helpers of the validation runner's parts: stage timing, all digits of a number, thinned series.
#pragma once

#include <chrono>
#include <cstddef>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "lib/validation/runner.hpp"

namespace grainproof::validation {

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// All digits of the run's precision.
template <class T>
std::string digits_of(const T& x) {
  std::ostringstream os;
  os << std::setprecision(std::numeric_limits<T>::digits10 + 2) << x;
  return os.str();
}

// At most `keep` rows of a series, evenly spaced, the first and the last kept (a report plots them).
inline Series thinned(Series s, std::size_t keep = 201) {
  if (s.rows.size() <= keep) return s;
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < keep; ++i) out.push_back(s.rows[i * (s.rows.size() - 1) / (keep - 1)]);
  s.rows = std::move(out);
  return s;
}

}  // namespace grainproof::validation
