// The area fraction of an axis-aligned rectangle of a 2D packing (disks in the x-y plane, issue 12 item 5):
// the exact area of every disk inside the rectangle (closed form, polydisperse), periodic images included.
//
//   |disk(c, r) n [x0, x1] x [y0, y1]| = G(X1, Y1) - G(X0, Y1) - G(X1, Y0) + G(X0, Y0),
// X = clamp(x - c_x, -r, r) (likewise Y), with G(x, y) the signed area of the disk (centered at 0) inside
// [0, x] x [0, y], odd in x and in y; for 0 <= x, y <= r:
//   G = x y                                                      if x^2 + y^2 <= r^2,
//   G = (x sqrt(r^2 - x^2) + y sqrt(r^2 - y^2)) / 2 + r^2 (asin(x/r) + asin(y/r) - pi/2) / 2   otherwise
// (the integral of min(y, sqrt(r^2 - X^2)) over X in [0, x]). G(r, r) = pi r^2 / 4.
// fraction = sum of the disk parts / rectangle area; without overlap correction (as the 3D volume fraction
// without subtract_lenses): the integral of the number of disks covering a point.
// Accuracy: each part is a sum of 4 terms of size <= r^2 with a few roundings each; error_bound is
// 64 eps r^2 per cut disk image plus 4 eps pi r^2 per whole one, over the rectangle's area (a bound on the
// round-off of these closed forms with correctly rounded sqrt/asin to within an ulp, and the sums).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lib/analysis/sphere_box_volume.hpp"
#include "lib/analysis/volume_fraction.hpp"
#include "lib/core/point_set.hpp"
#include "lib/math/scalar.hpp"

namespace grainproof::analysis {

// G(x, y) above: the signed area of disk(0, r) n [0, x] x [0, y], |x|, |y| <= r.
template <class T>
T disk_quadrant_area(const T& x, const T& y, const T& r) {
  using std::asin;
  using std::sqrt;
  const T ax = x < T(0) ? -x : x, ay = y < T(0) ? -y : y;
  const T sign = T((x < T(0)) != (y < T(0)) ? -1 : 1);
  if (ax * ax + ay * ay <= r * r) return sign * ax * ay;
  const T r2 = r * r;
  const T sx = sqrt(std::max(T(0), r2 - ax * ax)), sy = sqrt(std::max(T(0), r2 - ay * ay));
  const T ux = std::min(T(1), ax / r), uy = std::min(T(1), ay / r);
  return sign * ((ax * sx + ay * sy) / T(2) + r2 * (asin(ux) + asin(uy) - math::pi<T>() / T(2)) / T(2));
}

// |disk(center, r) n [low, high]| in the x-y plane (the z components are ignored).
template <class T>
T disk_box_area(const math::Vec3<T>& center, const T& r, const AlignedBox<T>& box) {
  if (!(r > T(0)) || !std::isfinite(static_cast<double>(r)))
    throw std::invalid_argument("disk-box area: radius = " + std::to_string(static_cast<double>(r)) + " must be positive and finite");
  auto clamp = [&](const T& v) { return std::min(r, std::max(-r, v)); };
  const T X0 = clamp(box.low[0] - center[0]), X1 = clamp(box.high[0] - center[0]);
  const T Y0 = clamp(box.low[1] - center[1]), Y1 = clamp(box.high[1] - center[1]);
  if (!(X0 < X1) || !(Y0 < Y1)) return T(0);
  return disk_quadrant_area(X1, Y1, r) - disk_quadrant_area(X0, Y1, r) - disk_quadrant_area(X1, Y0, r) + disk_quadrant_area(X0, Y0, r);
}

// The area fraction of the x-y rectangle of `box` (its z range is ignored) in a 2D point set: the
// VolumeFraction fields with "volume" meaning area (box_volume = the rectangle's area, solid_volume = the
// disks' area inside, spheres = the number of disks inside, whole/cut = disk images wholly inside / cut).
// Throws std::invalid_argument for an invalid point set or a rectangle with low >= high on x or y.
template <class T>
VolumeFraction<T> area_fraction(const core::PointSet<T>& ps, const AlignedBox<T>& box) {
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!(ps.radius[i] > T(0)) || !std::isfinite(static_cast<double>(ps.radius[i])))
      throw std::invalid_argument("area fraction: radius of disk " + std::to_string(i + 1) + " = " +
                                  std::to_string(static_cast<double>(ps.radius[i])) + " must be positive and finite");
  for (std::size_t a = 0; a < 2; ++a)
    if (!(box.low[a] < box.high[a]))
      throw std::invalid_argument(std::string("area fraction: box ") + "xy"[a] + "0 = " + std::to_string(static_cast<double>(box.low[a])) +
                                  " must be < " + "xy"[a] + "1 = " + std::to_string(static_cast<double>(box.high[a])) +
                                  " (a rectangle of positive area)");
  VolumeFraction<T> out;
  out.box = box;
  out.box_volume = (box.high[0] - box.low[0]) * (box.high[1] - box.low[1]);
  const bool periodic = ps.boundary == core::Boundary::periodic;
  const T eps = std::numeric_limits<T>::epsilon();
  T err(0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const T r = ps.radius[i];
    std::array<long, 2> kmin{0, 0}, kmax{0, 0};
    math::Vec3<T> c = ps.position[i];
    if (periodic)
      for (std::size_t a = 0; a < 2; ++a) {
        const T L = ps.box_length[a];
        if (!(L > T(0))) throw std::invalid_argument(std::string("area fraction: periodic box length along ") + "xy"[a] + " must be > 0");
        kmin[a] = static_cast<long>(std::floor(static_cast<double>((box.low[a] - r - c[a]) / L)));
        kmax[a] = static_cast<long>(std::ceil(static_cast<double>((box.high[a] + r - c[a]) / L)));
        if (kmax[a] - kmin[a] > 4096)
          throw std::invalid_argument("area fraction: the rectangle spans more than 4096 periodic boxes along " + std::string(1, "xy"[a]));
      }
    for (long k0 = kmin[0]; k0 <= kmax[0]; ++k0)
      for (long k1 = kmin[1]; k1 <= kmax[1]; ++k1) {
        math::Vec3<T> p = c;
        if (periodic) p[0] += T(k0) * ps.box_length[0], p[1] += T(k1) * ps.box_length[1];
        if (p[0] + r <= box.low[0] || p[0] - r >= box.high[0] || p[1] + r <= box.low[1] || p[1] - r >= box.high[1]) continue;
        const T full = math::pi<T>() * r * r;
        const bool whole = p[0] - r >= box.low[0] && p[0] + r <= box.high[0] && p[1] - r >= box.low[1] && p[1] + r <= box.high[1];
        const T part = whole ? full : disk_box_area(p, r, box);
        out.solid_volume += part;
        out.spheres += part / full;
        err += whole ? T(4) * eps * full : T(64) * eps * r * r;
        ++(whole ? out.whole : out.cut);
      }
  }
  out.fraction = out.solid_volume / out.box_volume;
  out.error_bound = (err + T(2) * eps * out.solid_volume) / out.box_volume;
  return out;
}

}  // namespace grainproof::analysis
