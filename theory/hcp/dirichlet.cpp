#include "theory/hcp/dirichlet.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "theory/hcp/contacts.hpp"
#include "theory/hcp/dirichlet_internal.hpp"

namespace grainproof::theory {

namespace dirichlet_internal {

Q23 det3(const V3& a, const V3& b, const V3& c) { return math::dot(a, math::cross(b, c)); }

std::string str(const V3& v) { return "(" + v[0].str() + ", " + v[1].str() + ", " + v[2].str() + ")"; }

bool is_zero(const V3& v) { return v[0].is_zero() && v[1].is_zero() && v[2].is_zero(); }

}  // namespace dirichlet_internal

namespace {

using dirichlet_internal::det3;
using dirichlet_internal::is_zero;
using dirichlet_internal::str;

const Q23& sqrt_two_thirds() {
  static const Q23 v = sqrt_exact(Q23::rational(2, 3));  // the layer spacing
  return v;
}

// The layer of a site at offset `x` from a sphere of layer `base`: layers lie sqrt(2/3) apart and
// alternate A, B (eqs. 63-65), so the parity of z / sqrt(2/3) decides.
Layer layer_of(const V3& x, Layer base) {
  const Q23 k = x[2] / sqrt_two_thirds();
  if (!k.is_rational() || k.coeff(Q23::one).get_den() != 1)
    throw std::logic_error("layer_of: z = " + x[2].str() + " is not a whole number of layer spacings");
  const bool odd = mpz_odd_p(k.coeff(Q23::one).get_num_mpz_t()) != 0;
  if (!odd) return base;
  return base == Layer::A ? Layer::B : Layer::A;
}

const DirichletCell& cached_cell(Layer layer) {
  static const DirichletCell a = dirichlet_cell(Layer::A), b = dirichlet_cell(Layer::B);
  return layer == Layer::A ? a : b;
}

// Sorts the indices `idx` of points on a plane counter-clockwise about `normal` (seen from the side the
// normal points to), by exact orientation predicates around the centroid.
void order_ccw(std::vector<std::size_t>& idx, const std::vector<V3>& pts, const V3& normal) {
  if (idx.size() < 3) return;
  V3 c;
  for (auto i : idx) c += pts[i];
  c /= Q23(static_cast<long>(idx.size()));
  const V3 u = pts[idx[0]] - c;
  auto half = [&](const V3& w) {
    const int s = math::dot(normal, math::cross(u, w)).sign();
    return (s > 0 || (s == 0 && math::dot(u, w).sign() > 0)) ? 0 : 1;
  };
  std::sort(idx.begin(), idx.end(), [&](std::size_t i, std::size_t j) {
    const V3 a = pts[i] - c, b = pts[j] - c;
    const int ha = half(a), hb = half(b);
    if (ha != hb) return ha < hb;
    return math::dot(normal, math::cross(a, b)).sign() > 0;
  });
}

bool parallel(const V3& a, const V3& b) { return is_zero(math::cross(a, b)); }

// The area of the face shared by the cells of spheres m and n (numbering `s` of a sphere 1 of layer A).
Q23 shared_face_area(const std::array<V3, 20>& s, int m, int n) {
  const V3 offset = s[static_cast<std::size_t>(n)] - s[static_cast<std::size_t>(m)];
  const auto& cell = cached_cell(layer_of(s[static_cast<std::size_t>(m)], Layer::A));
  for (const auto& f : cell.faces)
    if (f.neighbour == offset) return f.area;
  throw std::logic_error("shared_face_area: spheres " + std::to_string(m) + " and " + std::to_string(n) + " are not nearest neighbours");
}

std::pair<int, int> parse_edge(const std::string& key) {
  const auto dash = key.find('-');
  return {std::stoi(key.substr(0, dash)), std::stoi(key.substr(dash + 1))};
}

}  // namespace

// ---------------------------------------------------------------------------------------------------

std::vector<V3> voronoi_corners(const std::vector<V3>& neighbours) {
  const std::size_t n = neighbours.size();
  std::vector<Q23> offset(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (is_zero(neighbours[i]))
      throw std::invalid_argument("voronoi_corners: neighbours[" + std::to_string(i) +
                                  "] = (0, 0, 0); an offset must be non-zero (it defines the plane x . p = |p|^2/2)");
    offset[i] = math::norm2(neighbours[i]) / Q23(2);
  }
  std::vector<V3> corners;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const V3 &p = neighbours[i], &q = neighbours[j], &r = neighbours[k];
        const Q23 d = det3(p, q, r);
        if (d.is_zero()) continue;  // the three planes share no single point
        // Cramer's rule for the rows p, q, r and right-hand sides offset_i, offset_j, offset_k
        const V3 x = (math::cross(q, r) * offset[i] + math::cross(r, p) * offset[j] + math::cross(p, q) * offset[k]) / d;
        bool inside = true;
        for (std::size_t m = 0; m < n && inside; ++m) inside = math::dot(x, neighbours[m]) <= offset[m];
        if (inside && std::find(corners.begin(), corners.end(), x) == corners.end()) corners.push_back(x);
      }
  return corners;
}

DirichletCell voronoi_cell(const std::vector<V3>& neighbours) {
  DirichletCell cell;
  cell.vertices = voronoi_corners(neighbours);
  if (cell.vertices.size() < 4)
    throw std::invalid_argument("voronoi_cell: neighbours: the half-spaces of " + std::to_string(neighbours.size()) + " offsets have " +
                                std::to_string(cell.vertices.size()) +
                                " corners; a bounded cell needs at least 4 (offsets must surround the origin)");
  V3 closure;
  for (const auto& p : neighbours) {
    DirichletFace f;
    f.neighbour = p;
    f.normal = p / sqrt_exact(math::norm2(p));
    const Q23 offset = math::norm2(p) / Q23(2);
    for (std::size_t v = 0; v < cell.vertices.size(); ++v)
      if (math::dot(cell.vertices[v], p) == offset) f.corners.push_back(v);
    order_ccw(f.corners, cell.vertices, f.normal);
    for (auto v : f.corners) f.polygon.push_back(cell.vertices[v]);
    f.area = f.polygon.size() >= 3 ? polygon_area(f.polygon, f.normal) : Q23(0);
    f.shape = classify_polygon(f.polygon);
    closure += f.normal * f.area;
    cell.faces.push_back(std::move(f));
  }
  if (!is_zero(closure))
    throw std::invalid_argument("voronoi_cell: neighbours: the face area vectors sum to " + str(closure) +
                                ", not 0; the half-spaces do not close a bounded cell");
  cell.volume = cell_volume_pyramids(cell);
  return cell;
}

DirichletCell dirichlet_cell(Layer layer) {
  const auto s = thesis_spheres(layer);
  std::vector<V3> nb;
  for (std::size_t j = 2; j <= 13; ++j) nb.push_back(s[j] - s[1]);  // contact order 1-2 .. 1-13
  return voronoi_cell(nb);
}

V3 polygon_area_vector(const std::vector<V3>& polygon) {
  V3 a;
  for (std::size_t i = 0; i < polygon.size(); ++i) a += math::cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return a / Q23(2);
}

Q23 polygon_area(const std::vector<V3>& polygon, const V3& unit_normal) {
  if (polygon.size() < 3)
    throw std::invalid_argument("polygon_area: polygon has " + std::to_string(polygon.size()) + " vertices; a polygon needs at least 3");
  const V3 a = polygon_area_vector(polygon);
  if (!parallel(a, unit_normal))
    throw std::invalid_argument("polygon_area: area vector " + str(a) + " is not along unit_normal " + str(unit_normal) +
                                "; the polygon must be planar and perpendicular to it");
  const Q23 s = math::dot(a, unit_normal);  // eq. (193): S = |a| for a counter-clockwise polygon
  if (s.sign() <= 0)
    throw std::invalid_argument("polygon_area: signed area " + s.str() + " about unit_normal " + str(unit_normal) +
                                " is not positive; the vertices must run counter-clockwise seen from outside");
  return s;
}

std::string classify_polygon(const std::vector<V3>& polygon) {
  const std::size_t k = polygon.size();
  if (k < 3) return "degenerate";
  if (k == 3) return "triangle";
  if (k == 5) return "pentagon";
  if (k == 6) return "hexagon";
  if (k > 6) return "polygon";
  std::array<V3, 4> e;
  std::array<Q23, 4> len2;
  for (std::size_t i = 0; i < 4; ++i) {
    e[i] = polygon[(i + 1) % 4] - polygon[i];
    len2[i] = math::norm2(e[i]);
  }
  const Q23 d1 = math::norm2(polygon[2] - polygon[0]), d2 = math::norm2(polygon[3] - polygon[1]);
  const bool p02 = parallel(e[0], e[2]), p13 = parallel(e[1], e[3]);
  const bool equal_sides = len2[0] == len2[1] && len2[1] == len2[2] && len2[2] == len2[3];
  if (p02 && p13) {
    if (equal_sides) return d1 == d2 ? "square" : "rhombus";
    return d1 == d2 ? "rectangle" : "parallelogram";
  }
  if (p02 || p13) return "trapezoid";
  if ((len2[0] == len2[1] && len2[2] == len2[3]) || (len2[1] == len2[2] && len2[3] == len2[0])) return "kite";
  return "quadrilateral";
}

Q23 cell_volume_pyramids(const DirichletCell& cell) {
  Q23 v(0);
  for (const auto& f : cell.faces) {
    const Q23 dist = sqrt_exact(math::norm2(f.neighbour)) / Q23(2);  // the plane x . p = |p|^2/2
    v += dist * f.area / Q23(3);
  }
  return v;
}

Q23 cell_volume_divergence(const DirichletCell& cell) {
  const V3 q = cell.vertices.at(0);
  Q23 v6(0);
  for (const auto& f : cell.faces)
    for (std::size_t i = 1; i + 1 < f.polygon.size(); ++i) v6 += det3(f.polygon[0] - q, f.polygon[i] - q, f.polygon[i + 1] - q);
  return v6 / Q23(6);
}

Q23 cell_surface(const DirichletCell& cell) {
  Q23 s(0);
  for (const auto& f : cell.faces) s += f.area;
  return s;
}

TrapezoidSplit trapezoid_split(const std::vector<V3>& polygon) {
  const std::string shape = classify_polygon(polygon);
  if (shape != "trapezoid") throw std::invalid_argument("trapezoid_split: polygon is a " + shape + ", not a trapezoid");
  // the pair of parallel sides: (v0 v1, v2 v3) or (v1 v2, v3 v0)
  const std::size_t i = parallel(polygon[1] - polygon[0], polygon[3] - polygon[2]) ? 0 : 1;
  V3 a0 = polygon[i], a1 = polygon[i + 1], b0 = polygon[(i + 2) % 4], b1 = polygon[(i + 3) % 4];
  if (math::norm2(a1 - a0) < math::norm2(b1 - b0)) {
    std::swap(a0, b0);
    std::swap(a1, b1);
  }
  TrapezoidSplit t;
  t.long_side = sqrt_exact(math::norm2(a1 - a0));
  const V3 u = (a1 - a0) / t.long_side;
  Q23 s0 = math::dot(b0 - a0, u), s1 = math::dot(b1 - a0, u);  // feet of the perpendiculars on the long side
  if (s1 < s0) std::swap(s0, s1);
  if (s0.sign() < 0 || s1 > t.long_side)
    throw std::invalid_argument(
        "trapezoid_split: a perpendicular foot of the short side lies outside the long side "
        "(obtuse trapezoid); no split into a rectangle and two right triangles");
  t.short_side = s1 - s0;
  t.height = sqrt_exact(math::norm2(b0 - a0) - math::dot(b0 - a0, u) * math::dot(b0 - a0, u));
  t.triangle_bases = {s0, t.long_side - s1};
  t.rectangle_area = t.short_side * t.height;
  t.triangles_area = (t.triangle_bases[0] + t.triangle_bases[1]) * t.height / Q23(2);
  return t;
}

RhombusDimensions rhombus_dimensions(const std::vector<V3>& polygon) {
  const std::string shape = classify_polygon(polygon);
  if (shape != "rhombus" && shape != "square") throw std::invalid_argument("rhombus_dimensions: polygon is a " + shape + ", not a rhombus");
  RhombusDimensions r;
  r.side = sqrt_exact(math::norm2(polygon[1] - polygon[0]));
  Q23 d1 = sqrt_exact(math::norm2(polygon[2] - polygon[0])), d2 = sqrt_exact(math::norm2(polygon[3] - polygon[1]));
  if (d2 < d1) std::swap(d1, d2);
  r.short_diagonal = d1;
  r.long_diagonal = d2;
  r.area = d1 * d2 / Q23(2);
  return r;
}

// ---------------------------------------------------------------------------------------------------

std::array<V3, 12> dual_branch(Layer layer) {
  const auto& cell = cached_cell(layer);
  std::array<V3, 12> h;
  for (std::size_t c = 0; c < 12; ++c) h[c] = cell.faces[c].normal * cell.faces[c].area;  // eq. (49)
  return h;
}

std::array<Q23, 12> contact_volumes(Layer layer) {
  const auto s = thesis_spheres(layer);
  const auto h = dual_branch(layer);
  std::array<Q23, 12> v;
  for (std::size_t c = 0; c < 12; ++c) v[c] = math::dot(s[c + 2] - s[1], h[c]) / Q23(3);  // eq. (51)
  return v;
}

const std::array<std::string, 12>& table22_edges() {
  static const std::array<std::string, 12> e{"1-2", "1-3", "1-4", "1-8", "1-9", "1-10", "10-14", "8-10", "9-10", "1-11", "1-12", "1-13"};
  return e;
}

std::map<std::string, V3> table22_dual_branch() {
  const auto s = delaunay_spheres(Layer::A);
  std::map<std::string, V3> out;
  for (const auto& key : table22_edges()) {
    const auto [m, n] = parse_edge(key);
    const V3 d = s[static_cast<std::size_t>(m)] - s[static_cast<std::size_t>(n)];
    out[key] = d * (shared_face_area(s, m, n) / sqrt_exact(math::norm2(d)));  // eq. (193) h = S n, n along x_m - x_n
  }
  return out;
}

std::map<std::string, Q23> table22_contact_volumes() {
  const auto s = delaunay_spheres(Layer::A);
  std::map<std::string, Q23> out;
  for (const auto& [key, h] : table22_dual_branch()) {
    const auto [m, n] = parse_edge(key);
    out[key] = math::dot(s[static_cast<std::size_t>(m)] - s[static_cast<std::size_t>(n)], h) / Q23(3);  // eq. (197)
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------

std::vector<SatakeContact> satake_periodic_contacts() {
  const auto s = delaunay_spheres(Layer::A);
  std::vector<SatakeContact> out;
  for (const auto& key : table22_edges()) {
    const auto [m, n] = parse_edge(key);
    SatakeContact c;
    c.key = key;
    c.from = m;
    c.to = n;
    c.from_layer = layer_of(s[static_cast<std::size_t>(m)], Layer::A);
    c.to_layer = layer_of(s[static_cast<std::size_t>(n)], Layer::A);
    c.branch = s[static_cast<std::size_t>(n)] - s[static_cast<std::size_t>(m)];
    c.dual_branch = c.branch * (shared_face_area(s, m, n) / sqrt_exact(math::norm2(c.branch)));  // eq. (49)
    c.volume = math::dot(c.branch, c.dual_branch) / Q23(3);                                      // eq. (51)
    out.push_back(std::move(c));
  }
  return out;
}

Mat3Q satake_branch_dual_sum() {
  Mat3Q t;
  for (const auto& c : satake_periodic_contacts()) t += math::outer(c.branch, c.dual_branch);
  return t;
}

Q23 satake_volume() {
  Q23 v(0);
  for (const auto& c : satake_periodic_contacts()) v += c.volume;  // eq. (198)
  return v;
}

Mat3Q satake_strain(const DisplacementField& u) {
  const auto s = delaunay_spheres(Layer::A);
  Mat3Q eps;
  Q23 volume(0);
  for (const auto& c : satake_periodic_contacts()) {
    const V3 uc = u(s[static_cast<std::size_t>(c.to)], c.to_layer) - u(s[static_cast<std::size_t>(c.from)], c.from_layer);
    eps += math::outer(uc, c.dual_branch);
    volume += c.volume;
  }
  return eps * (Q23(1) / volume);  // eq. (56)
}

Mat3Q satake_strain_of_internal_shift(const V3& shift) {
  return satake_strain([&](const V3&, Layer layer) { return layer == Layer::B ? shift : V3{}; });
}

}  // namespace grainproof::theory
