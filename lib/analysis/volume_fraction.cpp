// Volume fraction of a box, center sub-cells and the moving average (volume_fraction.hpp), and the
// precision escalation of the sphere-box closed form.
#include "lib/analysis/volume_fraction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/mpfr.hpp>

namespace grainproof::analysis {

namespace {

using quad = boost::multiprecision::float128;
using mpfr50 = boost::multiprecision::mpfr_float_50;
using mpfr100 = boost::multiprecision::mpfr_float_100;

// Exact conversions into a wider type.
template <class W>
W widen(double x) {
  return W(x);
}
template <class W>
W widen(const quad& x) {  // W = mpfr100: three doubles hold the 113-bit significand exactly
  const double hi = static_cast<double>(x);
  const quad r1 = x - quad(hi);
  const double mid = static_cast<double>(r1);
  const double lo = static_cast<double>(r1 - quad(mid));
  return W(hi) + W(mid) + W(lo);
}
template <class W>
W widen(const mpfr50& x) {
  return W(x);
}
template <class W, class T>
math::Vec3<W> widen(const math::Vec3<T>& v) {
  return {widen<W>(v[0]), widen<W>(v[1]), widen<W>(v[2])};
}

template <class T, class W>
T narrow(const W& x) {
  if constexpr (std::is_same_v<T, W>) {
    return x;
  } else if constexpr (std::is_same_v<T, double>) {
    return static_cast<double>(x);
  } else {
    return x.template convert_to<T>();
  }
}

// Evaluates the closed form in W; true if the bound meets the tolerance.
template <class W, class T>
bool evaluate_in(const math::Vec3<T>& c, const T& r, const AlignedBox<T>& box, const T& rel_tol, const T& abs_tol, VolumeBound<T>& out) {
  AlignedBox<W> b{widen<W>(box.low), widen<W>(box.high)};
  const VolumeBound<W> v = sphere_box_volume_in<W>(widen<W>(c), widen<W>(r), b);
  using std::min;
  out.volume = min(narrow<T>(v.volume), box.volume());  // rounding into T must not lift it above the box volume
  out.bits = v.bits;
  // + the rounding of the result into T
  out.error_bound = narrow<T>(v.error_bound) + (std::is_same_v<T, W> ? T(0) : detail::unit_roundoff<T>() * out.volume);
  using std::max;
  return out.error_bound <= max(T(rel_tol * out.volume), abs_tol);
}

template <class T>
std::string num(const T& x) {
  return std::to_string(static_cast<double>(x));
}

}  // namespace

template <class T>
VolumeBound<T> sphere_box_volume(const math::Vec3<T>& center, const T& radius, const AlignedBox<T>& box, const T& rel_tol,
                                 const T& abs_tol) {
  VolumeBound<T> out;
  if (evaluate_in<T>(center, radius, box, rel_tol, abs_tol, out)) return out;
  if constexpr (std::is_same_v<T, double>)
    if (evaluate_in<quad>(center, radius, box, rel_tol, abs_tol, out)) return out;
  evaluate_in<mpfr100>(center, radius, box, rel_tol, abs_tol, out);
  return out;
}

namespace {

// A sphere or periodic image that reaches into the box.
template <class T>
struct Piece {
  math::Vec3<T> center;
  T radius;
};

// Neumaier's compensated sum.
template <class T>
struct Sum {
  T s{0}, c{0};
  void add(const T& x) {
    using std::abs;
    const T t = s + x;
    if (abs(s) >= abs(x))
      c += (s - t) + x;
    else
      c += (x - t) + s;
    s = t;
  }
  T value() const { return s + c; }
};

template <class T>
void validate_cell_box(const AlignedBox<T>& box, const char* what) {
  box.validate(what);
  static const char* axis[3] = {"x", "y", "z"};
  for (std::size_t k = 0; k < 3; ++k)
    if (!(box.width(k) > T(0)))
      throw std::invalid_argument(std::string(what) + ": width along " + axis[k] + " = " + num(box.width(k)) +
                                  " (need a positive width: the volume fraction of an empty box is undefined)");
}

// Every overlapping pair among the pieces (cell grid of edge 2 r_max; O(n log n)).
template <class T, class F>
void for_each_overlapping_pair(const std::vector<Piece<T>>& pieces, const AlignedBox<T>& box, F&& f) {
  if (pieces.size() < 2) return;
  T rmax(0);
  for (const auto& p : pieces) rmax = std::max(rmax, p.radius);
  const T h = T(2) * rmax;
  math::Vec3<T> origin = box.low;
  for (std::size_t k = 0; k < 3; ++k) origin[k] -= T(2) * h;
  auto cell = [&](const math::Vec3<T>& x) {
    std::array<std::int64_t, 3> c{};
    for (std::size_t k = 0; k < 3; ++k) {
      using std::floor;
      c[k] = static_cast<std::int64_t>(static_cast<double>(T(floor((x[k] - origin[k]) / h))));
    }
    return c;
  };
  auto key = [](const std::array<std::int64_t, 3>& c) {
    return (static_cast<std::uint64_t>(c[0]) << 42) ^ (static_cast<std::uint64_t>(c[1]) << 21) ^ static_cast<std::uint64_t>(c[2]);
  };
  std::vector<std::pair<std::uint64_t, std::size_t>> order(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) order[i] = {key(cell(pieces[i].center)), i};
  std::sort(order.begin(), order.end());
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const auto ci = cell(pieces[i].center);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const std::array<std::int64_t, 3> cj{ci[0] + dx, ci[1] + dy, ci[2] + dz};
          if (cj[0] < 0 || cj[1] < 0 || cj[2] < 0) continue;
          const std::uint64_t kj = key(cj);
          auto it = std::lower_bound(order.begin(), order.end(), std::make_pair(kj, std::size_t(0)));
          for (; it != order.end() && it->first == kj; ++it) {
            const std::size_t j = it->second;
            if (j <= i) continue;
            const math::Vec3<T> d = pieces[j].center - pieces[i].center;
            const T s = pieces[i].radius + pieces[j].radius;
            if (math::dot(d, d) < s * s) f(i, j);
          }
        }
  }
}

}  // namespace

template <class T>
VolumeFraction<T> volume_fraction(const core::PointSet<T>& ps, const AlignedBox<T>& box, const VolumeFractionOptions& options) {
  using std::ceil;
  using std::floor;
  ps.validate();
  validate_cell_box(box, "volume fraction: box");
  if (!(options.rel_tol > 0.0) || !(options.rel_tol < 1.0))
    throw std::invalid_argument("volume fraction: rel_tol = " + std::to_string(options.rel_tol) + " (need 0 < rel_tol < 1)");
  VolumeFraction<T> out;
  out.box = box;
  out.box_volume = box.volume();
  const T four_thirds_pi = T(4) / T(3) * detail::pi_of<T>();
  const bool periodic = ps.boundary == core::Boundary::periodic;

  std::vector<Piece<T>> cut, touching;
  Sum<T> solid, spheres;
  T whole_volume(0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const T r = ps.radius[i];
    const math::Vec3<T> p = core::wrapped_position(ps, ps.position[i]);  // as is inside the box
    std::array<std::int64_t, 3> m_lo{0, 0, 0}, m_hi{0, 0, 0};
    if (periodic)
      for (std::size_t k = 0; k < 3; ++k) {
        const T L = ps.box_length[k];
        m_lo[k] = static_cast<std::int64_t>(static_cast<double>(T(ceil((box.low[k] - r - p[k]) / L))));
        m_hi[k] = static_cast<std::int64_t>(static_cast<double>(T(floor((box.high[k] + r - p[k]) / L))));
      }
    for (std::int64_t mx = m_lo[0]; mx <= m_hi[0]; ++mx)
      for (std::int64_t my = m_lo[1]; my <= m_hi[1]; ++my)
        for (std::int64_t mz = m_lo[2]; mz <= m_hi[2]; ++mz) {
          math::Vec3<T> c = p;
          if (periodic) {
            c[0] += T(mx) * ps.box_length[0];
            c[1] += T(my) * ps.box_length[1];
            c[2] += T(mz) * ps.box_length[2];
          }
          bool reaches = true, inside = true;
          for (std::size_t k = 0; k < 3; ++k) {
            reaches = reaches && c[k] - r < box.high[k] && c[k] + r > box.low[k];
            inside = inside && c[k] - r >= box.low[k] && c[k] + r <= box.high[k];
          }
          if (!reaches) continue;
          if (inside) {
            const T v = four_thirds_pi * r * r * r;
            solid.add(v);
            whole_volume += v;
            spheres.add(T(1));
            ++out.whole;
          } else {
            cut.push_back({c, r});
          }
          if (options.subtract_lenses) touching.push_back({c, r});
        }
  }
  // Each cut sphere to rel_tol |box| / (2 n_cut): the cut spheres add at most rel_tol/2 to the fraction.
  const T abs_tol = T(options.rel_tol) * out.box_volume / T(2 * std::max<std::size_t>(1, cut.size()));
  T err(0);
  for (const auto& pc : cut) {
    const VolumeBound<T> v = sphere_box_volume<T>(pc.center, pc.radius, box, T(0), abs_tol);
    if (!(v.volume > T(0))) continue;
    solid.add(v.volume);
    spheres.add(v.volume / (four_thirds_pi * pc.radius * pc.radius * pc.radius));
    err += v.error_bound;
    ++out.cut;
  }
  out.solid_volume = solid.value();
  out.spheres = spheres.value();
  const T u = detail::unit_roundoff<T>();
  err += T(4) * u * whole_volume + T(2) * u * out.solid_volume;  // the whole spheres and the compensated sum
  if (options.subtract_lenses) {
    // Each lens to rel_tol |box| / (2 n_pairs): the lenses add at most rel_tol/2 to the fraction's error, as far
    // as the Gauss-Kronrod estimates hold.
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for_each_overlapping_pair(touching, box, [&](std::size_t i, std::size_t j) { pairs.emplace_back(i, j); });
    const T lens_abs_tol = T(options.rel_tol) * out.box_volume / T(2 * std::max<std::size_t>(1, pairs.size()));
    Sum<T> lens;
    for (const auto& [i, j] : pairs) {
      const Piece<T>& a = touching[i];
      const Piece<T>& b = touching[j];
      const VolumeBound<T> v = lens_box_volume(a.center, a.radius, b.center, b.radius, box, T(0), lens_abs_tol);
      if (!(v.volume > T(0))) continue;
      lens.add(v.volume);
      err += v.error_bound;
      ++out.lenses;
    }
    out.lens_volume = lens.value();
  }
  out.fraction = (out.solid_volume - out.lens_volume) / out.box_volume;
  if (options.subtract_lenses) out.fraction = std::min(T(1), std::max(T(0), out.fraction));  // Bonferroni: <= 1
  out.error_bound = err / out.box_volume + T(3) * u * out.fraction;
  return out;
}

template <class T>
AlignedBox<T> packing_box(const core::PointSet<T>& ps) {
  if (ps.boundary == core::Boundary::open)
    throw std::invalid_argument("packing box: the point set has open boundaries and no box (pass the box explicitly)");
  ps.validate();
  return {ps.box_low, ps.box_low + ps.box_length};
}

namespace {
void check_divisions(int divisions) {
  if (divisions < 0 || divisions > 1000000)
    throw std::invalid_argument("sub-cell: divisions = " + std::to_string(divisions) + " (cuts per axis; need 0 <= divisions <= 1e6)");
}
}  // namespace

template <class T>
AlignedBox<T> center_cell(const AlignedBox<T>& whole, int divisions, EvenCenter rule) {
  check_divisions(divisions);
  validate_cell_box(whole, "center cell: packing box");
  const long m = divisions + 1;
  AlignedBox<T> c;
  for (std::size_t k = 0; k < 3; ++k) {
    const T L = whole.width(k);
    if (m % 2 == 0 && rule == EvenCenter::upper) {
      c.low[k] = whole.low[k] + L / T(2);
      c.high[k] = whole.low[k] + L * T(m + 2) / T(2 * m);
    } else {
      c.low[k] = whole.low[k] + L * T(m - 1) / T(2 * m);
      c.high[k] = whole.low[k] + L * T(m + 1) / T(2 * m);
    }
  }
  return c;
}

ShiftDirection parse_shift_direction(const std::string& text) {
  if (text == "x") return ShiftDirection::x;
  if (text == "y") return ShiftDirection::y;
  if (text == "z") return ShiftDirection::z;
  if (text == "diagonal" || text == "diag") return ShiftDirection::diagonal;
  throw std::invalid_argument("moving average: shift direction '" + text + "' (need x, y, z or diagonal)");
}

const char* shift_direction_name(ShiftDirection d) {
  switch (d) {
    case ShiftDirection::x:
      return "x";
    case ShiftDirection::y:
      return "y";
    case ShiftDirection::z:
      return "z";
    case ShiftDirection::diagonal:
      return "diagonal";
  }
  return "?";
}

template <class T>
AlignedBox<T> moving_average_cell(const AlignedBox<T>& whole, const MovingAverageOptions& options, int sample) {
  check_divisions(options.divisions);
  if (options.samples < 1) throw std::invalid_argument("moving average: samples = " + std::to_string(options.samples) + " (need >= 1)");
  if (!(options.reach < 1e6))
    throw std::invalid_argument("moving average: reach = " + std::to_string(options.reach) + " (cell edges; need < 1e6)");
  if (sample < 0 || sample >= options.samples)
    throw std::invalid_argument("moving average: sample = " + std::to_string(sample) + " (need 0 <= sample < " +
                                std::to_string(options.samples) + ")");
  AlignedBox<T> c = center_cell(whole, options.divisions, EvenCenter::centered);
  if (options.samples == 1) return c;
  const long m = options.divisions + 1;
  const long K = options.samples;
  for (std::size_t k = 0; k < 3; ++k) {
    const bool shifted = options.direction == ShiftDirection::diagonal || static_cast<std::size_t>(options.direction) == k;
    if (!shifted) continue;
    const T L = whole.width(k);
    if (options.reach < 0) {  // from the first grid cell to the last: low + L (m - 1) s / (m (K - 1))
      c.low[k] = whole.low[k] + L * T((m - 1) * sample) / T(m * (K - 1));
      c.high[k] = whole.low[k] + L * T((m - 1) * sample + (K - 1)) / T(m * (K - 1));
    } else {
      const T shift = T(options.reach) * T(2 * sample - (K - 1)) / T(K - 1) * L / T(m);
      c.low[k] += shift;
      c.high[k] += shift;
    }
  }
  return c;
}

template <class T>
MovingAverage<T> moving_average(const core::PointSet<T>& ps, const AlignedBox<T>& whole, const MovingAverageOptions& options) {
  moving_average_cell(whole, options, 0);  // validates the options
  MovingAverage<T> out;
  T sum(0), err(0);
  for (int s = 0; s < options.samples; ++s) {
    out.samples.push_back(volume_fraction(ps, moving_average_cell(whole, options, s), options.fraction));
    sum += out.samples.back().fraction;
    err += out.samples.back().error_bound;
  }
  out.average = sum / T(out.samples.size());
  out.error_bound = err / T(out.samples.size());
  return out;
}

#define GRAINPROOF_VOLUME_FRACTION(T)                                                                                          \
  template VolumeBound<T> sphere_box_volume<T>(const math::Vec3<T>&, const T&, const AlignedBox<T>&, const T&, const T&);      \
  template VolumeFraction<T> volume_fraction<T>(const core::PointSet<T>&, const AlignedBox<T>&, const VolumeFractionOptions&); \
  template AlignedBox<T> packing_box<T>(const core::PointSet<T>&);                                                             \
  template AlignedBox<T> center_cell<T>(const AlignedBox<T>&, int, EvenCenter);                                                \
  template AlignedBox<T> moving_average_cell<T>(const AlignedBox<T>&, const MovingAverageOptions&, int);                       \
  template MovingAverage<T> moving_average<T>(const core::PointSet<T>&, const AlignedBox<T>&, const MovingAverageOptions&);

GRAINPROOF_VOLUME_FRACTION(double)
GRAINPROOF_VOLUME_FRACTION(quad)
GRAINPROOF_VOLUME_FRACTION(mpfr50)
#undef GRAINPROOF_VOLUME_FRACTION

}  // namespace grainproof::analysis
