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

namespace {
// The polygon of the contact graph on the left of the directed edge u -> v: at each vertex the next edge is the
// contact immediately clockwise of the way back (the contacts sorted counter-clockwise, contact_neighbours).
std::vector<V2> left_polygon(const std::vector<V2>& contacts, const V2& u0, const V2& v0) {
  std::vector<V2> poly{u0};
  V2 u = u0, v = v0;
  while (v != u0) {
    poly.push_back(v);
    if (poly.size() > 12) throw std::logic_error("left_polygon: the contact polygon does not close");
    const V2 back = u - v;
    const auto it = std::find(contacts.begin(), contacts.end(), back);
    if (it == contacts.end()) throw std::logic_error("left_polygon: an edge that is not a contact");
    const std::size_t i = static_cast<std::size_t>(it - contacts.begin());
    const V2 next = v + contacts[(i + contacts.size() - 1) % contacts.size()];
    u = v, v = next;
  }
  return poly;
}

V2 vertex_mean(const std::vector<V2>& poly) {
  V2 c;
  for (const V2& p : poly) c += p;
  return c / Q23(static_cast<long>(poly.size()));
}
}  // namespace

std::vector<PolygonVectors> kruyt_rothenburg_vectors(Lattice lattice) {  // eqs. (22)-(23)
  const auto contacts = contact_neighbours(lattice);
  std::vector<PolygonVectors> out;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    PolygonVectors pv;
    pv.label = "1-" + std::to_string(c + 2);
    pv.branch = contacts[c];
    pv.left = left_polygon(contacts, origin, contacts[c]);
    // the polygon on the right of 1 -> j is the one on the left of j -> 1, listed from disk 1
    auto right = left_polygon(contacts, contacts[c], origin);
    std::rotate(right.begin(), right.begin() + 1, right.end());
    pv.right = right;
    pv.g = vertex_mean(pv.right) - vertex_mean(pv.left);
    pv.h = {-pv.g.y, pv.g.x};  // eq. (23): h_i = -e_ij g_j, e_12 = 1
    out.push_back(pv);
  }
  return out;
}

M2 kruyt_rothenburg_sum_l_outer_h(Lattice lattice) {
  M2 sum;
  for (const PolygonVectors& pv : kruyt_rothenburg_vectors(lattice))
    if (is_own_contact(pv.branch)) sum += outer(pv.branch, pv.h);
  return sum;
}

}  // namespace grainproof::theory::lattice2d
