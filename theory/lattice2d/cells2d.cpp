#include "theory/lattice2d/cells2d.hpp"

#include <algorithm>
#include <stdexcept>

namespace grainproof::theory::lattice2d {

std::string_view name(Diagonal d) { return d == Diagonal::ne ? "ne" : "nw"; }

Triangle triangle_geometry(const V2& p0, const V2& p1, const V2& p2) {
  Triangle t;
  const Q23 twice = cross(p1 - p0, p2 - p0);
  if (twice.sign() == 0) throw std::invalid_argument("triangle_geometry: the three nodes are collinear");
  t.node = twice.sign() > 0 ? std::array<V2, 3>{p0, p1, p2} : std::array<V2, 3>{p0, p2, p1};
  t.area = abs(twice) / Q23(2);
  for (std::size_t k = 0; k < 3; ++k) {
    // eq. (15): the edge opposite node k runs from node k+1 to node k+2 (counter-clockwise), so its outward normal
    // times its length is the edge vector turned clockwise by 90 degrees.
    const V2 e = t.node[(k + 2) % 3] - t.node[(k + 1) % 3];
    t.b[k] = {e.y, -e.x};
    t.a[k] = t.b[k] * Q23::rational(-1, 2);  // eq. (16), D = 2
  }
  return t;
}

std::array<Triangle, 2> cell_triangles(Lattice lattice, Diagonal diagonal) {
  const V2 o{Q23(0), Q23(0)}, a1 = primitive_a1(lattice), a2 = primitive_a2(lattice);
  if (lattice == Lattice::square2d && diagonal == Diagonal::ne)
    return {triangle_geometry(o, a1, a1 + a2), triangle_geometry(o, a1 + a2, a2)};
  return {triangle_geometry(o, a1, a2), triangle_geometry(a1, a1 + a2, a2)};
}

V2 circumcentre(const Triangle& t) {
  const V2 b = t.node[1] - t.node[0], c = t.node[2] - t.node[0];
  const Q23 d = Q23(2) * cross(b, c);
  const Q23 bb = norm2(b), cc = norm2(c);
  return t.node[0] + V2{(c.y * bb - b.y * cc) / d, (b.x * cc - c.x * bb) / d};
}

namespace {
const V2 origin{Q23(0), Q23(0)};

// The translates of the cell's two triangles by i a1 + j a2, |i|, |j| <= 2, that have the origin as a node.
std::vector<Triangle> triangles_at_origin(Lattice lattice, Diagonal diagonal) {
  std::vector<Triangle> out;
  const auto cell = cell_triangles(lattice, diagonal);
  const V2 a1 = primitive_a1(lattice), a2 = primitive_a2(lattice);
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) {
      const V2 shift = a1 * Q23(i) + a2 * Q23(j);
      for (const Triangle& t : cell) {
        const Triangle s = triangle_geometry(t.node[0] + shift, t.node[1] + shift, t.node[2] + shift);
        if (std::find(s.node.begin(), s.node.end(), origin) != s.node.end()) out.push_back(s);
      }
    }
  return out;
}

int node_index(const Triangle& t, const V2& p) {
  for (int k = 0; k < 3; ++k)
    if (t.node[static_cast<std::size_t>(k)] == p) return k;
  return -1;
}

bool ccw_less(const V2& a, const V2& b) {
  const bool ua = is_own_contact(a), ub = is_own_contact(b);
  if (ua != ub) return ua;
  return cross(a, b).sign() > 0;
}
}  // namespace

std::vector<V2> delaunay_neighbours(Lattice lattice, Diagonal diagonal) {
  std::vector<V2> out = contact_neighbours(lattice), other;
  for (const Triangle& t : triangles_at_origin(lattice, diagonal))
    for (const V2& p : t.node) {
      if (p == origin || std::find(out.begin(), out.end(), p) != out.end() || std::find(other.begin(), other.end(), p) != other.end())
        continue;
      other.push_back(p);
    }
  std::sort(other.begin(), other.end(), ccw_less);
  out.insert(out.end(), other.begin(), other.end());
  return out;
}

std::vector<EdgeVectors> edge_vectors(Lattice lattice, Diagonal diagonal) {
  const auto triangles = triangles_at_origin(lattice, diagonal);
  const auto neighbours = delaunay_neighbours(lattice, diagonal);
  std::vector<EdgeVectors> out;
  for (std::size_t e = 0; e < neighbours.size(); ++e) {
    EdgeVectors ev;
    ev.label = "1-" + std::to_string(e + 2);
    ev.branch = neighbours[e];
    const Q23 length = sqrt_exact(norm2(ev.branch));
    ev.contact = length == Q23(1);
    std::vector<V2> centres;
    for (const Triangle& t : triangles) {
      const int m = node_index(t, origin), n = node_index(t, ev.branch);
      if (n < 0) continue;
      ev.complementary += t.a[static_cast<std::size_t>(m)] - t.a[static_cast<std::size_t>(n)];  // eq. (20)
      centres.push_back(circumcentre(t));
    }
    if (centres.size() != 2) throw std::logic_error("edge_vectors: edge " + ev.label + " is not shared by two triangles");
    ev.complementary = ev.complementary / Q23(3);  // 1/(D+1)
    ev.dual_length = sqrt_exact(norm2(centres[1] - centres[0]));
    if (dot(centres[1] - centres[0], ev.branch).sign() != 0)
      throw std::logic_error("edge_vectors: the Voronoi edge of " + ev.label + " is not perpendicular to its branch");
    ev.dual = ev.branch * (ev.dual_length / length);  // eq. (49), n_{1->j} outward of cell 1
    ev.contact_area = dot(ev.branch, ev.dual) / Q23(2);
    out.push_back(ev);
  }
  return out;
}

CellIdentities cell_identities(Lattice lattice, Diagonal diagonal) {
  CellIdentities id;
  for (const EdgeVectors& ev : edge_vectors(lattice, diagonal)) {
    if (!is_own_contact(ev.branch)) continue;
    id.bagi_sum_l_outer_d += outer(-ev.branch, ev.complementary);  // (x_1 - x_j) (x) d^{1j}
    id.satake_sum_l_outer_h += outer(ev.branch, ev.dual);
    id.satake_sum_contact_areas += ev.contact_area;
  }
  for (const Triangle& t : cell_triangles(lattice, diagonal)) id.triangle_area_sum += t.area;
  return id;
}

}  // namespace grainproof::theory::lattice2d
