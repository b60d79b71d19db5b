// The periodic cell of a snapshot: three cell vectors (the columns of h). An orthorhombic PointSet box gives
// h = diag(L); a strained or sheared snapshot (Lees-Edwards, or a test that applies u = E x to the whole
// periodic system) has h' = (I + E) h. Minimum images are taken in fractional coordinates, which is the
// shortest image for the small strains of the thesis' runs (|E| << 1).
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lib/analysis/dense.hpp"
#include "lib/core/point_set.hpp"
#include "lib/analysis/scalar_ops.hpp"
#include "lib/math/vec.hpp"

namespace grainproof::analysis {

using Image = std::array<int, 3>;  // integer multiples of the three cell vectors

template <class T>
struct Cell {
  bool periodic = false;
  math::Vec3<T> origin{T(0), T(0), T(0)};
  math::Mat3<T> h;      // columns: the cell vectors (zero when not periodic)
  math::Mat3<T> h_inv;  // inverse of h

  // The cell of a PointSet: periodic -> h = diag(box_length); walls/open -> not periodic.
  static Cell of(const core::PointSet<T>& ps) {
    Cell c;
    c.origin = ps.box_low;
    if (ps.boundary != core::Boundary::periodic) return c;
    c.periodic = true;
    for (std::size_t k = 0; k < 3; ++k) {
      if (!(ps.box_length[k] > T(0))) throw std::invalid_argument("cell: box length along axis " + std::to_string(k) + " must be > 0");
      c.h(k, k) = ps.box_length[k];
      c.h_inv(k, k) = T(1) / ps.box_length[k];
    }
    return c;
  }
  // A general periodic cell (columns of h are the cell vectors). Throws if h is singular.
  static Cell general(const math::Vec3<T>& origin, const math::Mat3<T>& h) {
    Cell c;
    c.periodic = true;
    c.origin = origin;
    c.h = h;
    c.h_inv = inverse3(h, "cell: cell vectors h");  // Eigen (dense.hpp)
    return c;
  }
  // The periodic cell of `ps` deformed by the displacement gradient H: h' = (I + H) diag(L).
  static Cell deformed(const core::PointSet<T>& ps, const math::Mat3<T>& H) {
    const Cell c0 = of(ps);
    if (!c0.periodic) throw std::invalid_argument("cell: a deformed cell needs a periodic point set");
    return general(ps.box_low, (math::Mat3<T>::identity() + H) * c0.h);
  }

  T volume() const { return abs_of(math::determinant(h)); }

  math::Vec3<T> shift(const Image& m) const {
    math::Vec3<T> s;
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t k = 0; k < 3; ++k)
        if (m[k] != 0) s[r] += h(r, k) * T(m[k]);
    return s;
  }

  // The minimum image d + h m of a difference vector d; `m` receives the image.
  math::Vec3<T> minimum_image(const math::Vec3<T>& d, Image* m = nullptr) const {
    Image img{0, 0, 0};
    if (periodic) {
      const math::Vec3<T> s = h_inv * d;
      for (std::size_t k = 0; k < 3; ++k) {
        const double n = core::image_count(as_double(s[k]));
        // callers pass differences of wrapped positions (a few cells at most); never convert a huge count
        if (!(std::abs(n) < 1e9))
          throw std::invalid_argument("cell: a difference of " + std::to_string(as_double(s[k])) + " cell vectors along axis " +
                                      std::to_string(k) + " (wrap the positions first: core::wrapped_position)");
        img[k] = -static_cast<int>(n);
      }
    }
    if (m) *m = img;
    return img == Image{0, 0, 0} ? d : d + shift(img);
  }

  // A position brought into the cell: an orthorhombic cell per axis by core::wrapped_coordinate (the one
  // convention of lib/core/point_set.hpp); a general cell by whole cell vectors from the fractional
  // coordinates. A position inside is returned as is.
  math::Vec3<T> wrapped(const math::Vec3<T>& x) const {
    if (!periodic) return x;
    bool diagonal = true;
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t k = 0; k < 3; ++k) diagonal = diagonal && (r == k || h(r, k) == T(0));
    if (diagonal) {
      math::Vec3<T> w;
      for (std::size_t k = 0; k < 3; ++k) w[k] = core::wrapped_coordinate(x[k], origin[k], h(k, k));
      return w;
    }
    using std::floor;
    const math::Vec3<T> s = h_inv * (x - origin);
    math::Vec3<T> n;
    bool inside = true;
    for (std::size_t k = 0; k < 3; ++k) {
      n[k] = floor(s[k]);
      inside = inside && n[k] == T(0);
    }
    return inside ? x : x - h * n;
  }

  // Widths of the cell (distances between opposite faces): V / |a_l x a_m|.
  std::array<double, 3> widths() const {
    std::array<double, 3> w{};
    const double V = as_double(volume());
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t l = (k + 1) % 3, n = (k + 2) % 3;
      const math::Vec3<double> a{as_double(h(0, l)), as_double(h(1, l)), as_double(h(2, l))};
      const math::Vec3<double> b{as_double(h(0, n)), as_double(h(1, n)), as_double(h(2, n))};
      const auto c = math::cross(a, b);
      w[k] = V / std::sqrt(math::dot(c, c));
    }
    return w;
  }
};

}  // namespace grainproof::analysis
