// The exact Delaunay cells of the HCP around sphere 1, their centers (eqs. 47, 192) and the octahedron
// splits (see dirichlet.hpp).
#include "theory/hcp/dirichlet.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "theory/hcp/dirichlet_internal.hpp"

namespace grainproof::theory {

namespace {

using dirichlet_internal::det3;
using dirichlet_internal::is_zero;
using dirichlet_internal::str;

// The turn by 120 degrees about the z axis.
V3 rotate_120(const V3& v) {
  const Q23 c = Q23::rational(-1, 2), s = Q23::sqrt3() / Q23(2);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]};
}

// Lattice sites (offsets from the sphere of `layer` at the origin) with |p|^2 <= 8, the origin excluded.
// hcp_patch(6, 6, 3) holds the whole ball: |j| sqrt3/2 <= 2.83 + 0.29 needs |j| <= 3, |i| <= 4 follows,
// and |k| 2 sqrt(2/3) <= 2.83 + 0.82 needs |k| <= 2.
const std::vector<V3>& lattice_ball(Layer layer) {
  auto build = [](Layer l) {
    const V3 center = l == Layer::A ? V3{} : hcp_b_offset();
    std::vector<V3> out;
    for (const auto& s : hcp_patch(6, 6, 3)) {
      const V3 p = s.position - center;
      const Q23 r2 = math::norm2(p);
      if (!r2.is_zero() && r2 <= Q23(8)) out.push_back(p);
    }
    return out;
  };
  static const std::vector<V3> a = build(Layer::A), b = build(Layer::B);
  return layer == Layer::A ? a : b;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------

std::array<V3, 20> delaunay_spheres(Layer layer) {
  const auto t = thesis_spheres(layer);
  std::array<V3, 20> s;
  for (std::size_t i = 0; i < 16; ++i) s[i] = t[i];
  s[16] = rotate_120(s[14]);
  s[17] = rotate_120(s[16]);
  s[18] = rotate_120(s[15]);
  s[19] = rotate_120(s[18]);
  return s;
}

DirichletCenterTerms dirichlet_center_terms(const std::array<V3, 4>& x, const std::array<Q23, 4>& radii) {
  for (std::size_t i = 0; i < 4; ++i)
    if (radii[i].sign() < 0)
      throw std::invalid_argument("dirichlet_center: radii[" + std::to_string(i) + "] = " + radii[i].str() +
                                  "; a sphere radius must be >= 0");
  const Q23 vol6 = det3(x[1] - x[0], x[2] - x[0], x[3] - x[0]);
  if (vol6.is_zero())
    throw std::invalid_argument("dirichlet_center: nodes " + str(x[0]) + ", " + str(x[1]) + ", " + str(x[2]) + ", " + str(x[3]) +
                                " are coplanar (volume 0); eq. (47) needs a tetrahedron");
  DirichletCenterTerms t;
  t.volume = abs(vol6) / Q23(6);
  V3 sum;
  for (std::size_t k = 0; k < 4; ++k) {
    std::array<std::size_t, 3> o{};
    for (std::size_t i = 0, m = 0; i < 4; ++i)
      if (i != k) o[m++] = i;
    V3 b = math::cross(x[o[1]] - x[o[0]], x[o[2]] - x[o[0]]) / Q23(2);
    if (math::dot(b, x[k] - x[o[0]]).sign() > 0) b = -b;  // outward: away from node k
    t.b[k] = b;
    t.c[k] = (radii[k] * radii[k] - math::dot(x[k], x[k])) / Q23(2);  // eq. (46)
    sum += b * t.c[k];
  }
  t.center = sum / (Q23(3) * t.volume);  // eq. (47)
  return t;
}

V3 dirichlet_center(const std::array<V3, 4>& nodes, const std::array<Q23, 4>& radii) { return dirichlet_center_terms(nodes, radii).center; }

V3 tetrahedron_circumcenter(const std::array<V3, 4>& x) {
  Mat3Q a;
  math::Mat<Q23, 3, 1> rhs;
  for (std::size_t k = 1; k < 4; ++k) {
    for (std::size_t j = 0; j < 3; ++j) a(k - 1, j) = Q23(2) * (x[k][j] - x[0][j]);
    rhs(k - 1, 0) = math::norm2(x[k]) - math::norm2(x[0]);
  }
  if (math::determinant(a).is_zero())
    throw std::invalid_argument("tetrahedron_circumcenter: nodes " + str(x[0]) + ", " + str(x[1]) + ", " + str(x[2]) + ", " + str(x[3]) +
                                " are coplanar; no unique circumcenter");
  const auto d = math::solve_exact(a, rhs);
  return {d(0, 0), d(1, 0), d(2, 0)};
}

Q23 thesis_radius_over_l() {
  const Q23 a = Q23::rational(107, 100000), delta = Q23::rational(1, 1000000);  // sec. 5.3.3, metres
  return a / (Q23(2) * a - delta);
}

V3 diagonal_intersection(const V3& p, const V3& q, const V3& r, const V3& s) {
  const V3 d1 = q - p, d2 = s - r, w = r - p;
  const V3 n = math::cross(d1, d2);
  if (is_zero(n))
    throw std::invalid_argument("diagonal_intersection: lines " + str(p) + "-" + str(q) + " and " + str(r) + "-" + str(s) +
                                " are parallel");
  if (!math::dot(w, n).is_zero())
    throw std::invalid_argument("diagonal_intersection: lines " + str(p) + "-" + str(q) + " and " + str(r) + "-" + str(s) +
                                " are skew; they do not meet");
  const Q23 t = math::dot(math::cross(w, d2), n) / math::norm2(n);
  return p + d1 * t;
}

std::map<std::string, DelaunayCell> delaunay_cells_around(Layer layer, const Q23& radius) {
  const auto s = delaunay_spheres(layer);
  const auto& ball = lattice_ball(layer);
  const std::array<Q23, 4> radii{radius, radius, radius, radius};
  std::map<std::string, DelaunayCell> out;
  for (int i = 2; i <= 19; ++i)
    for (int j = i + 1; j <= 19; ++j)
      for (int k = j + 1; k <= 19; ++k) {
        const std::array<V3, 4> nodes{s[1], s[static_cast<std::size_t>(i)], s[static_cast<std::size_t>(j)], s[static_cast<std::size_t>(k)]};
        if (det3(nodes[1] - nodes[0], nodes[2] - nodes[0], nodes[3] - nodes[0]).is_zero()) continue;
        const V3 d = dirichlet_center(nodes, radii);
        const Q23 r2 = math::norm2(d - s[1]);
        bool empty = true;
        for (std::size_t m = 2; m <= 19 && empty; ++m) empty = !(math::norm2(s[m] - d) < r2);
        if (!empty) continue;
        // A site strictly inside lies within 2 sqrt(r2) of sphere 1: the ball |p|^2 <= 8 must hold it.
        if (Q23(4) * r2 > Q23(8))
          throw std::logic_error("delaunay_cells_around: candidate circumradius^2 " + r2.str() + " exceeds the lattice ball");
        std::size_t on_sphere = 0;
        for (const auto& p : ball) {
          const Q23 e = math::norm2(p - d);
          if (e < r2) empty = false;
          if (e == r2) ++on_sphere;
          if (!empty) break;
        }
        if (!empty) continue;
        DelaunayCell cell;
        for (int m = 1; m <= 19; ++m)
          if (math::norm2(s[static_cast<std::size_t>(m)] - d) == r2) cell.spheres.push_back(m);
        if (on_sphere + 1 != cell.spheres.size())  // + 1: sphere 1 itself is not in the ball list
          throw std::logic_error("delaunay_cells_around: a co-spherical site lies outside spheres 1..19");
        for (std::size_t m = 0; m < cell.spheres.size(); ++m) cell.key += (m ? "-" : "") + std::to_string(cell.spheres[m]);
        if (out.count(cell.key)) continue;
        cell.radius2 = r2;
        if (cell.spheres.size() == 4) {
          cell.kind = "tetrahedron";
          cell.center = d;  // eq. (47)
        } else if (cell.spheres.size() == 6) {
          cell.kind = "octahedron";
          for (std::size_t a = 0; a < 6; ++a)
            for (std::size_t b = a + 1; b < 6; ++b)
              if (math::norm2(s[static_cast<std::size_t>(cell.spheres[a])] - s[static_cast<std::size_t>(cell.spheres[b])]) == Q23(4) * r2)
                cell.diagonals.emplace_back(cell.spheres[a], cell.spheres[b]);
          if (cell.diagonals.size() != 3) throw std::logic_error("delaunay_cells_around: octahedron " + cell.key + " lacks 3 diagonals");
          auto at = [&](int m) { return s[static_cast<std::size_t>(m)]; };
          cell.center = diagonal_intersection(at(cell.diagonals[0].first), at(cell.diagonals[0].second), at(cell.diagonals[1].first),
                                              at(cell.diagonals[1].second));  // eq. (192)
        } else {
          throw std::logic_error("delaunay_cells_around: cell " + cell.key + " is neither a tetrahedron nor an octahedron");
        }
        out[cell.key] = std::move(cell);
      }
  return out;
}

std::vector<std::array<int, 4>> octahedron_split(const DelaunayCell& oct, int p, int q) {
  const auto is_pair = [](const std::pair<int, int>& d, int a, int b) {
    return (d.first == a && d.second == b) || (d.first == b && d.second == a);
  };
  auto it = std::find_if(oct.diagonals.begin(), oct.diagonals.end(), [&](const auto& d) { return is_pair(d, p, q); });
  if (oct.kind != "octahedron" || it == oct.diagonals.end()) {
    std::ostringstream os;
    os << "octahedron_split: (p, q) = (" << p << ", " << q << ") is not a diagonal of " << oct.kind << " " << oct.key
       << "; its diagonals are";
    for (const auto& d : oct.diagonals) os << " " << d.first << "-" << d.second;
    throw std::invalid_argument(os.str());
  }
  // The equator: the other two diagonals e0-e2 and e1-e3; e_i, e_{i+1} are neighbours on the square.
  std::vector<std::pair<int, int>> others;
  for (const auto& d : oct.diagonals)
    if (!is_pair(d, p, q)) others.push_back(d);
  const std::array<int, 4> e{others[0].first, others[1].first, others[0].second, others[1].second};
  std::vector<std::array<int, 4>> tets;
  for (std::size_t i = 0; i < 4; ++i) {
    std::array<int, 4> t{p, q, e[i], e[(i + 1) % 4]};
    std::sort(t.begin(), t.end());
    tets.push_back(t);
  }
  return tets;
}

}  // namespace grainproof::theory
