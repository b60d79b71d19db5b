// The exact volume of a sphere inside an axis-aligned box, in closed form, and of a two-sphere overlap lens
// inside a box. These replace the thesis' branch-vector slicing of sec. 4.4.2 (TAV), which only estimates
// the part of a sphere inside a cell.
//
// Sphere and box (closed form, no quadrature). In units of the radius with the center at the origin, the
// box is clipped to [-1, 1]^3 and every axis interval is split at 0 and reflected into [0, 1]; the volume is
// then an inclusion-exclusion over the corners of those octant boxes,
//   V = sum_{i,j,k} w_i w_j w_k Q(x_i, y_j, z_k),   Q(a, b, c) = |{x > a, y > b, z > c} n unit ball|,
// where Q is the orthant ("spherical corner") volume with a closed form: for 0 <= a <= b <= c with
// a^2 + b^2 + c^2 < 1 and zm = sqrt(1 - a^2 - b^2),  Q = G(zm) - G(c),  G the antiderivative in z of the area
// of the disk corner {x > a, y > b, x^2 + y^2 < 1 - z^2} (sector minus two triangles; G by parts, written out
// at orthant_volume() below; the test checks Q against an independent quadrature). Q(0, 0, c) is a quarter
// of the cap pi h^2 (3 - h) / 3, h = 1 - c. A box inside the sphere returns its own volume (the
// product of its widths) and a sphere inside the box (4/3) pi r^3, exactly as computed; a box that misses the
// sphere, only touches it (tangent face), or has a zero width returns exactly 0. The result is clamped to
// [0, min(box volume, sphere volume)], so it is never NaN and never above the box volume.
//
// Accuracy. Every Q is a difference of two sums of O(1) terms, so one evaluation in a type with unit
// round-off u has an absolute error below E_Q u (unit ball; E_Q = 64, 16 times the largest error, 4 u, that
// the test observes in 2e6 random and adversarial corners against the same form in float128); a cap term
// has a relative error below 16 u (5.5 u to first order; 4 u observed). With the first-order effect of
// rounding the box faces into unit-ball coordinates (<= 2 u per face times the face area <= pi),
// `error_bound` is
//   r^3 u (sum_terms |w| E_term + 12 pi) + 3 u V.
// The bound is absolute: for a small intersection of a large sphere (a thin cap, a tiny box straddling the
// surface) it is large relative to V. sphere_box_volume() in volume_fraction.hpp then re-evaluates the same
// closed form in float128 and in MPFR (100 digits) from the exact inputs until the bound meets the
// requested relative/absolute tolerance ("certified" in that sense: a rounding-error bound, not interval
// arithmetic).
//
// Lens and box (adaptive quadrature along the contact normal). A lens is the union of two caps, each a
// stack of disks normal to the branch vector; the area of a disk inside the box is exact (the box cut by
// the disk's plane is a convex polygon; the disk-polygon area is a sum of triangles and sectors), and the
// integral over the cap height, split where the section changes shape, is an adaptive Gauss-Kronrod (7, 15)
// rule whose estimated error meets max(rel_tol x lens volume, abs_tol) (an estimate, not a bound). Exact shortcuts: the whole lens when its
// bounding box is inside the box, 0 when outside, and sphere i n box when the box lies inside sphere j.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "lib/math/vec.hpp"

namespace grainproof::analysis {

// An axis-aligned box [low, high] (low <= high per axis; a zero width is allowed and has no volume).
template <class T>
struct AlignedBox {
  math::Vec3<T> low{T(0), T(0), T(0)};
  math::Vec3<T> high{T(0), T(0), T(0)};

  T width(std::size_t k) const { return high[k] - low[k]; }
  T volume() const { return width(0) * width(1) * width(2); }
  math::Vec3<T> center() const { return (low + high) / T(2); }

  // Throws std::invalid_argument naming `what`, the axis, the values and the rule.
  void validate(const std::string& what) const {
    using std::isfinite;
    static const char* axis[3] = {"x", "y", "z"};
    for (std::size_t k = 0; k < 3; ++k) {
      const bool finite = isfinite(static_cast<double>(low[k])) && isfinite(static_cast<double>(high[k]));
      if (!finite)
        throw std::invalid_argument(what + ": " + axis[k] + " bounds " + std::to_string(static_cast<double>(low[k])) + ", " +
                                    std::to_string(static_cast<double>(high[k])) + " must be finite");
      if (high[k] < low[k])
        throw std::invalid_argument(what + ": low " + axis[k] + " = " + std::to_string(static_cast<double>(low[k])) + " > high " + axis[k] +
                                    " = " + std::to_string(static_cast<double>(high[k])) + " (need low <= high)");
    }
  }
};

// A volume and a bound on its absolute error. `bits`: significand bits of the arithmetic that produced it.
template <class T>
struct VolumeBound {
  T volume{0};
  T error_bound{0};
  int bits = std::numeric_limits<T>::digits;
};

namespace detail {

template <class T>
T pi_of() {
  return boost::math::constants::pi<T>();
}
template <class T>
T unit_roundoff() {
  return std::numeric_limits<T>::epsilon() / T(2);
}

// Spherical cap of height h of a sphere of radius r: pi h^2 (3 r - h) / 3.
template <class T>
T cap_volume(const T& r, const T& h) {
  return pi_of<T>() * h * h * (T(3) * r - h) / T(3);
}

// The disk corner at height z, rho^2 = 1 - z^2, Y_s = sqrt(rho^2 - s^2), is a sector minus two triangles:
//   K(z) = a b - (a Y_a + b Y_b)/2 + rho^2/2 (pi/2 - asin(a/rho) - asin(b/rho)),
// and G(z) = a b z + pi/4 (z - z^3/3) - T_a(z) - T_b(z) has dG/dz = K (the asin terms integrated by parts:
// d/dz asin(s/rho) = s z / (rho^2 Y_s), and int dz / ((1 - z^2) Y_s) = atan(s z / Y_s) / s). T_s is the part of
// G that belongs to one cutting plane s (a or b):
//   T_s(z) = s z Y / 3 + s (3 - s^2) / 6 atan2(z, Y) + (z - z^3/3) / 2 atan2(s, Y) - atan2(s z, Y) / 3.
template <class T>
T orthant_plane_term(const T& s, const T& z, const T& Y) {
  using std::atan2;
  const T w = z - z * z * z / T(3);
  return s * z * Y / T(3) + s * (T(3) - s * s) / T(6) * atan2(z, Y) + w / T(2) * atan2(s, Y) - atan2(s * z, Y) / T(3);
}

// Q(a, b, c) = |{x > a, y > b, z > c} n unit ball| for 0 <= a, b, c <= 1 (any order). `cap` is set when the
// cap formula was used (two of a, b, c zero), whose error is relative rather than absolute.
template <class T>
T orthant_volume(T a, T b, T c, bool& cap) {
  using std::max;
  using std::sqrt;
  cap = false;
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);  // a <= b <= c
  if (!(a * a + b * b + c * c < T(1))) return T(0);
  if (b == T(0)) {  // a = b = 0: a quarter of the cap of height 1 - c
    cap = true;
    const T h = T(1) - c;
    return cap_volume(T(1), h) / T(4);
  }
  // G(zm) with Y_a(zm) = b and Y_b(zm) = a exactly (no cancellation in 1 - a^2 - zm^2), and the pi/4 terms,
  // which cancel against atan2(a, b) + atan2(b, a) = pi/2:
  //   G(zm) = a b zm / 3 - a (3 - a^2)/6 atan2(zm, b) - b (3 - b^2)/6 atan2(zm, a) + (atan2(a zm, b) + atan2(b zm, a))/3.
  using std::atan2;
  const T one_a2 = (T(1) - a) * (T(1) + a);
  const T zm = sqrt(max(T(0), T(one_a2 - b * b)));
  const T g_top = a * b * zm / T(3) - a * (T(3) - a * a) / T(6) * atan2(zm, b) - b * (T(3) - b * b) / T(6) * atan2(zm, a) +
                  (atan2(a * zm, b) + atan2(b * zm, a)) / T(3);
  // G(c) = a b c + pi/4 (c - c^3/3) - T_a(c) - T_b(c)
  const T Ya = sqrt(max(T(0), T(one_a2 - c * c)));
  const T Yb = sqrt(max(T(0), T((T(1) - b) * (T(1) + b) - c * c)));
  const T g_c = a * b * c + pi_of<T>() / T(4) * (c - c * c * c / T(3)) - orthant_plane_term(a, c, Ya) - orthant_plane_term(b, c, Yb);
  return max(T(0), T(g_top - g_c));
}

// The signed corner weights of one axis after clipping to [-1, 1], splitting at 0 and reflecting into [0, 1]:
// the interval [p, q] of [0, 1] contributes +1 at p and -1 at q; values 1 are dropped (Q = 0 there).
template <class T>
struct AxisCorners {
  std::array<T, 3> value{};
  std::array<int, 3> weight{};
  int n = 0;
  void add(const T& v, int w) {
    if (!(v < T(1))) return;
    for (int i = 0; i < n; ++i)
      if (value[i] == v) {
        weight[i] += w;
        return;
      }
    value[n] = v;
    weight[n] = w;
    ++n;
  }
  static AxisCorners of(const T& lo, const T& hi) {  // -1 <= lo < hi <= 1
    AxisCorners a;
    if (lo >= T(0)) {
      a.add(lo, +1);
      a.add(hi, -1);
    } else if (hi <= T(0)) {
      a.add(-hi, +1);
      a.add(-lo, -1);
    } else {
      a.add(T(0), +2);
      a.add(-lo, -1);
      a.add(hi, -1);
    }
    return a;
  }
};

constexpr int orthant_error_constant = 64;  // E_Q: absolute error of one Q in units of u (unit ball)
constexpr int cap_error_constant = 16;      // relative error of one cap term in units of u

}  // namespace detail

// The closed form evaluated in T (see the header comment), with its rounding-error bound.
// Throws std::invalid_argument for a radius that is not positive and finite or a box with low > high.
template <class T>
VolumeBound<T> sphere_box_volume_in(const math::Vec3<T>& center, const T& radius, const AlignedBox<T>& box) {
  using std::abs;
  using std::isfinite;
  using std::max;
  using std::min;
  if (!(radius > T(0)) || !isfinite(static_cast<double>(radius)))
    throw std::invalid_argument("sphere-box volume: radius = " + std::to_string(static_cast<double>(radius)) +
                                " must be positive and finite");
  box.validate("sphere-box volume: box");
  const T u = detail::unit_roundoff<T>();
  std::array<T, 3> lo, hi;
  bool sphere_inside = true;
  T far2(0);
  for (std::size_t k = 0; k < 3; ++k) {
    if (!(box.high[k] > box.low[k])) return {T(0), T(0)};  // zero width
    lo[k] = (box.low[k] - center[k]) / radius;
    hi[k] = (box.high[k] - center[k]) / radius;
    if (!(lo[k] < T(1)) || !(hi[k] > T(-1))) return {T(0), T(0)};  // disjoint or tangent
    sphere_inside = sphere_inside && lo[k] <= T(-1) && hi[k] >= T(1);
    far2 += max(T(lo[k] * lo[k]), T(hi[k] * hi[k]));
    lo[k] = max(lo[k], T(-1));
    hi[k] = min(hi[k], T(1));
  }
  const T r3 = radius * radius * radius;
  const T ball = T(4) / T(3) * detail::pi_of<T>() * r3;
  if (sphere_inside) return {ball, T(4) * u * ball};
  const T box_volume = box.volume();
  if (far2 <= T(1)) return {box_volume, T(4) * u * box_volume};  // every corner inside the sphere
  const auto cx = detail::AxisCorners<T>::of(lo[0], hi[0]);
  const auto cy = detail::AxisCorners<T>::of(lo[1], hi[1]);
  const auto cz = detail::AxisCorners<T>::of(lo[2], hi[2]);
  T sum(0), err(0);
  for (int i = 0; i < cx.n; ++i)
    for (int j = 0; j < cy.n; ++j)
      for (int k = 0; k < cz.n; ++k) {
        const int w = cx.weight[i] * cy.weight[j] * cz.weight[k];
        if (w == 0) continue;
        bool cap = false;
        const T q = detail::orthant_volume(cx.value[i], cy.value[j], cz.value[k], cap);
        if (q == T(0) && !cap) continue;  // corner outside the ball
        sum += T(w) * q;
        err += T(std::abs(w)) * (cap ? T(detail::cap_error_constant) * q : T(detail::orthant_error_constant));
      }
  T v = max(T(0), T(sum * r3));
  v = min(v, min(box_volume, ball));
  const T bound = r3 * u * (err + T(12) * detail::pi_of<T>()) + T(3) * u * v;
  return {v, bound};
}

// ---------------------------------------------------------------------------------------------------------
// Lens of two overlapping spheres, and its part inside a box.

// Volume of the lens B_i n B_j of spheres with radii ri, rj at center distance d: two caps of heights
// h_i = delta (d + r_j - r_i) / (2 d), h_j = delta (d + r_i - r_j) / (2 d), delta = r_i + r_j - d (no cancellation
// in r_i - x_i); the smaller sphere when one contains the other; 0 for d >= r_i + r_j.
template <class T>
T lens_volume(const T& ri, const T& rj, const T& d) {
  using std::abs;
  using std::min;
  const T overlap = ri + rj - d;
  if (!(overlap > T(0))) return T(0);
  if (d <= abs(ri - rj)) {
    const T r = min(ri, rj);
    return T(4) / T(3) * detail::pi_of<T>() * r * r * r;
  }
  const T hi = overlap * (d + rj - ri) / (T(2) * d);
  const T hj = overlap * (d + ri - rj) / (T(2) * d);
  return detail::cap_volume(ri, hi) + detail::cap_volume(rj, hj);
}

namespace detail {

template <class T>
struct Pt2 {
  T u, v;
};

// Signed area of disk(0, rho) n triangle(0, p, q): sectors where the segment pq runs outside the circle,
// a triangle where it runs inside.
template <class T>
T disk_triangle_area(const Pt2<T>& p, const Pt2<T>& q, const T& rho) {
  using std::atan2;
  using std::max;
  using std::min;
  using std::sqrt;
  auto cross = [](const Pt2<T>& a, const Pt2<T>& b) { return a.u * b.v - a.v * b.u; };
  auto dotp = [](const Pt2<T>& a, const Pt2<T>& b) { return a.u * b.u + a.v * b.v; };
  auto sector = [&](const Pt2<T>& a, const Pt2<T>& b) { return rho * rho / T(2) * atan2(cross(a, b), dotp(a, b)); };
  const Pt2<T> d{q.u - p.u, q.v - p.v};
  const T A = dotp(d, d);
  if (!(A > T(0))) return T(0);
  const T B = dotp(p, d);
  const T C = dotp(p, p) - rho * rho;
  const T disc = B * B - A * C;
  if (!(disc > T(0))) return sector(p, q);
  const T s = sqrt(disc);
  const T t1 = (-B - s) / A, t2 = (-B + s) / A;
  if (t2 <= T(0) || t1 >= T(1)) return sector(p, q);
  const T a = max(t1, T(0)), b = min(t2, T(1));
  const Pt2<T> P1{p.u + a * d.u, p.v + a * d.v}, P2{p.u + b * d.u, p.v + b * d.v};
  return sector(p, P1) + cross(P1, P2) / T(2) + sector(P2, q);
}

// Area of the disk with center o and radius rho in the plane spanned by the orthonormal e1, e2, inside the box.
template <class T>
T disk_box_area(const math::Vec3<T>& o, const T& rho, const math::Vec3<T>& e1, const math::Vec3<T>& e2, const AlignedBox<T>& box) {
  using std::sqrt;
  if (!(rho > T(0))) return T(0);
  bool inside = true;
  for (std::size_t k = 0; k < 3; ++k) {
    const T reach = rho * sqrt(e1[k] * e1[k] + e2[k] * e2[k]);
    if (o[k] + reach <= box.low[k] || o[k] - reach >= box.high[k]) return T(0);
    inside = inside && o[k] - reach >= box.low[k] && o[k] + reach <= box.high[k];
  }
  if (inside) return pi_of<T>() * rho * rho;
  // Clip the square [-rho, rho]^2 (counter-clockwise) by the six half-planes of the box.
  std::array<Pt2<T>, 16> poly{}, next{};
  int n = 4;
  poly[0] = {-rho, -rho};
  poly[1] = {rho, -rho};
  poly[2] = {rho, rho};
  poly[3] = {-rho, rho};
  for (std::size_t k = 0; k < 3 && n > 0; ++k)
    for (int side = 0; side < 2 && n > 0; ++side) {
      // side 0: e.x <= high - o ; side 1: -e.x <= o - low
      const T al = side == 0 ? e1[k] : -e1[k];
      const T be = side == 0 ? e2[k] : -e2[k];
      const T ga = side == 0 ? box.high[k] - o[k] : o[k] - box.low[k];
      int m = 0;
      for (int i = 0; i < n; ++i) {
        const Pt2<T>& P = poly[(i + n - 1) % n];
        const Pt2<T>& Q = poly[i];
        const T fp = al * P.u + be * P.v - ga, fq = al * Q.u + be * Q.v - ga;
        if ((fp > T(0)) != (fq > T(0))) {
          const T t = fp / (fp - fq);
          next[m++] = {P.u + t * (Q.u - P.u), P.v + t * (Q.v - P.v)};
        }
        if (!(fq > T(0))) next[m++] = Q;
      }
      n = m;
      std::swap(poly, next);
    }
  T area(0);
  for (int i = 0; i < n; ++i) area += disk_triangle_area(poly[i], poly[(i + 1) % n], rho);
  return std::max(T(0), area);
}

// Adaptive Gauss-Kronrod (7, 15) on [a, b] to an absolute tolerance; adds the error estimate to `err`.
template <class T, class F>
T gauss_kronrod(const F& f, const T& a, const T& b, const T& tol, int depth, T& err) {
  using std::abs;
  static const long double xk[8] = {0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
                                    0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
                                    0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
                                    0.207784955007898467600689403773245L, 0.0L};
  static const long double wk[8] = {0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
                                    0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
                                    0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
                                    0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
  static const long double wg[4] = {0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
                                    0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};
  const T c = (a + b) / T(2), h = (b - a) / T(2);
  const T fc = f(c);
  T k = T(wk[7]) * fc, g = T(wg[3]) * fc;
  for (int i = 0; i < 7; ++i) {
    const T dx = h * T(xk[i]);
    const T fs = f(c - dx) + f(c + dx);
    k += T(wk[i]) * fs;
    if (i % 2 == 1) g += T(wg[i / 2]) * fs;
  }
  k *= h;
  g *= h;
  const T e = abs(k - g);
  if (e <= tol || depth <= 0) {
    err += e;
    return k;
  }
  return gauss_kronrod(f, a, c, tol / T(2), depth - 1, err) + gauss_kronrod(f, c, b, tol / T(2), depth - 1, err);
}

// The cap of height h of sphere (c, r) in direction m (unit), {p in ball : (p - c).m >= r - h}, inside the box:
// the integral over s in [0, h] of the area of the disk at c + (r - s) m with radius^2 = s (2 r - s).
template <class T>
VolumeBound<T> cap_box_volume(const math::Vec3<T>& c, const T& r, const math::Vec3<T>& m, const T& h, const AlignedBox<T>& box,
                              const T& tol) {
  using std::abs;
  using std::sqrt;
  if (!(h > T(0))) return {T(0), T(0)};
  const T full = cap_volume(r, h);
  const T base = sqrt(h * (T(2) * r - h));
  bool inside = true;
  for (std::size_t k = 0; k < 3; ++k) {  // bounding box of the cylinder that holds the cap
    const T mid = c[k] + (r - h / T(2)) * m[k];
    const T half = h / T(2) * abs(m[k]) + base * sqrt(std::max(T(0), T(T(1) - m[k] * m[k])));
    if (mid + half <= box.low[k] || mid - half >= box.high[k]) return {T(0), T(0)};
    inside = inside && mid - half >= box.low[k] && mid + half <= box.high[k];
  }
  if (inside) return {full, T(8) * unit_roundoff<T>() * full};
  // In-plane basis: e1 normal to m and to the axis along which m is smallest.
  std::size_t kmin = 0;
  for (std::size_t k = 1; k < 3; ++k)
    if (abs(m[k]) < abs(m[kmin])) kmin = k;
  math::Vec3<T> ax{T(0), T(0), T(0)};
  ax[kmin] = T(1);
  math::Vec3<T> e1 = math::cross(m, ax);
  e1 /= sqrt(math::dot(e1, e1));
  const math::Vec3<T> e2 = math::cross(m, e1);
  auto area = [&](const T& s) {
    const T rho = sqrt(std::max(T(0), T(s * (T(2) * r - s))));
    return disk_box_area<T>(c + (r - s) * m, rho, e1, e2, box);
  };
  // Break the height range where the section's shape changes, so that no piece of the integrand is missed
  // between nodes and each piece is smooth inside: with t = r - s the distance of the disk's plane from c,
  //   a face x_k = b touches the disk's rim:   (c_k + t m_k - b)^2 = (r^2 - t^2)(1 - m_k^2),
  //   a box edge meets the rim (w = E - c, E on the edge, direction e_j, m_j != 0):
  //     v(t) = w - (w.m / m_j) e_j + t (e_j / m_j - m),  |v(t)|^2 = r^2 - t^2,
  //   the plane passes a box corner:           t = (corner - c).m.
  std::vector<T> cuts{T(0), h};
  auto add_t = [&](const T& t) {
    const T sv = r - t;
    if (sv > T(0) && sv < h) cuts.push_back(sv);
  };
  auto add_roots = [&](const T& qa, const T& qb, const T& qc) {  // qa t^2 + qb t + qc = 0
    if (!(qa != T(0))) return;
    const T disc = qb * qb - T(4) * qa * qc;
    if (disc < T(0)) return;
    const T sq = sqrt(disc);
    add_t(T((-qb - sq) / (T(2) * qa)));
    add_t(T((-qb + sq) / (T(2) * qa)));
  };
  for (std::size_t k = 0; k < 3; ++k)
    for (const T& b : {box.low[k], box.high[k]}) {
      const T D = c[k] - b, w = T(1) - m[k] * m[k];  // (D + t m_k)^2 = (r^2 - t^2) w
      add_roots(T(m[k] * m[k] + w), T(T(2) * D * m[k]), T(D * D - r * r * w));
    }
  for (std::size_t j = 0; j < 3; ++j) {
    if (!(abs(m[j]) > T(0))) continue;
    const std::size_t k1 = (j + 1) % 3, k2 = (j + 2) % 3;
    for (const T& b1 : {box.low[k1], box.high[k1]})
      for (const T& b2 : {box.low[k2], box.high[k2]}) {
        math::Vec3<T> w{T(0), T(0), T(0)};
        w[k1] = b1 - c[k1];
        w[k2] = b2 - c[k2];
        math::Vec3<T> A = w, B = -m;
        A[j] -= math::dot(w, m) / m[j];
        B[j] += T(1) / m[j];
        add_roots(T(math::dot(B, B) + T(1)), T(T(2) * math::dot(A, B)), T(math::dot(A, A) - r * r));
      }
  }
  for (int corner = 0; corner < 8; ++corner) {
    math::Vec3<T> x;
    for (std::size_t k = 0; k < 3; ++k) x[k] = (corner >> k) & 1 ? box.high[k] : box.low[k];
    add_t(math::dot(x - c, m));
  }
  std::sort(cuts.begin(), cuts.end());
  T err(0), v(0);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (!(cuts[i + 1] > cuts[i])) continue;
    v += gauss_kronrod<T>(area, cuts[i], cuts[i + 1], T(tol * (cuts[i + 1] - cuts[i]) / h), 30, err);
  }
  return {std::max(T(0), std::min(v, full)), err + T(16) * unit_roundoff<T>() * full};
}

}  // namespace detail

// |B_i n B_j n box|: the overlap lens of spheres (ci, ri) and (cj, rj) inside the box (see the header
// comment); the error bound includes the Gauss-Kronrod error estimate, asked to meet
// max(rel_tol x lens volume, abs_tol).
template <class T>
VolumeBound<T> lens_box_volume(const math::Vec3<T>& ci, const T& ri, const math::Vec3<T>& cj, const T& rj, const AlignedBox<T>& box,
                               const T& rel_tol = T(1e-10), const T& abs_tol = T(0)) {
  using std::abs;
  using std::sqrt;
  box.validate("lens-box volume: box");
  const math::Vec3<T> b = cj - ci;
  const T d = sqrt(math::dot(b, b));
  if (!(ri + rj - d > T(0))) return {T(0), T(0)};
  // The box inside one sphere: the lens part in the box is the other sphere's part (exact closed form).
  auto box_inside = [&](const math::Vec3<T>& c, const T& r) {
    T far2(0);
    for (std::size_t k = 0; k < 3; ++k) {
      const T lo = box.low[k] - c[k], hi = box.high[k] - c[k];
      far2 += std::max(T(lo * lo), T(hi * hi));
    }
    return far2 <= r * r;
  };
  if (box_inside(cj, rj)) return sphere_box_volume_in(ci, ri, box);
  if (box_inside(ci, ri)) return sphere_box_volume_in(cj, rj, box);
  if (d <= abs(ri - rj)) return ri < rj ? sphere_box_volume_in(ci, ri, box) : sphere_box_volume_in(cj, rj, box);
  const T overlap = ri + rj - d;
  const T hi = overlap * (d + rj - ri) / (T(2) * d);
  const T hj = overlap * (d + ri - rj) / (T(2) * d);
  const math::Vec3<T> n = b / d;
  const T tol = std::max(T(rel_tol * (detail::cap_volume(ri, hi) + detail::cap_volume(rj, hj))), abs_tol) / T(2);
  const auto a = detail::cap_box_volume(ci, ri, n, hi, box, tol);
  const auto c = detail::cap_box_volume(cj, rj, -n, hj, box, tol);
  return {a.volume + c.volume, a.error_bound + c.error_bound};
}

}  // namespace grainproof::analysis
