// The result of a tessellation-based strain definition (Bagi, Satake): the full displacement gradient in
// the convention e_ij = du_i/dx_j, its symmetric part, the definition's own volume and what entered.
#pragma once

#include <cstddef>

#include "lib/math/vec.hpp"

namespace grainproof::tessellation {

template <class T>
struct TessellationStrain {
  math::Mat3<T> gradient;   // e_ij = du_i / dx_j (the thesis writes Satake's eq. 56 as h u: the transpose)
  math::Mat3<T> symmetric;  // (e + e^T) / 2
  T volume;                 // the definition's own volume
  std::size_t n_used = 0;   // edges (Bagi: of the used cells; Satake: contacts) that entered
};

// Cascaded (pairwise-like) summation: every 64 additions a level is flushed into the next. Over N terms of
// like sign the round-off grows like 64 log_64(N) eps instead of N eps for a running sum (7e6 edges of a
// 1e6-sphere snapshot: ~250 eps instead of ~1e-9 relative).
template <class V>
class CascadeSum {
 public:
  void add(const V& x) {
    level_[0].sum += x;
    for (std::size_t k = 0; ++level_[k].count == 64 && k + 1 < levels; ++k) {
      level_[k + 1].sum += level_[k].sum;
      level_[k] = Level{};
    }
  }
  V value() const {
    V total = level_[levels - 1].sum;
    for (std::size_t k = levels - 1; k-- > 0;) total += level_[k].sum;
    return total;
  }

 private:
  static constexpr std::size_t levels = 6;  // 64^5 ~ 1e9 terms before the top level runs plain
  struct Level {
    V sum{};
    std::size_t count = 0;
  };
  Level level_[levels];
};

template <class T>
TessellationStrain<T> make_strain(const math::Mat3<T>& sum, const T& volume, std::size_t n_used) {
  TessellationStrain<T> s;
  s.gradient = sum * (T(1) / volume);
  s.symmetric = math::symmetric_part(s.gradient);
  s.volume = volume;
  s.n_used = n_used;
  return s;
}

}  // namespace grainproof::tessellation
