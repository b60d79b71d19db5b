// Bagi's space cells of the exact HCP: the subdivision of CGAL's Delaunay holes into space cells, their
// translation classes and complementary area vectors (see space_cells.hpp). No CGAL here: the holes come
// from space_cells_cgal.cpp.
#include "theory/hcp/space_cells.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "theory/hcp/space_cells_internal.hpp"

namespace grainproof::theory {

namespace space_cells_internal {

bool tet_less(const Tet& a, const Tet& b) { return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), V3Less{}); }

Tet sorted(Tet t) {
  std::sort(t.begin(), t.end(), V3Less{});
  return t;
}

std::string vec_str(const V3& v) { return "(" + v[0].str() + ", " + v[1].str() + ", " + v[2].str() + ")"; }

// ---- lattice coordinates -------------------------------------------------------------------------------

namespace {

long integer_of(const Q23& x, const V3& p) {
  if (!x.is_rational() || x.coeff(Q23::one).get_den() != 1)
    throw std::invalid_argument("lattice coordinates: position " + vec_str(p) + " is not an HCP lattice site");
  return x.coeff(Q23::one).get_num().get_si();
}

}  // namespace

Coords lattice_coords(const V3& p) {
  // z = (2k + s) sqrt(6)/3, y = j sqrt(3)/2 + s sqrt(3)/6, x = i + j/2 + s/2 (lattice.hpp)
  static const Q23 z_scale = Q23::sqrt6() / Q23(2), y_scale = Q23(2) * Q23::sqrt3() / Q23(3);
  const long w = integer_of(p[2] * z_scale, p);
  const long s = ((w % 2) + 2) % 2;
  const long k = (w - s) / 2;
  const long j = integer_of(p[1] * y_scale - Q23::rational(s, 3), p);
  const long i = integer_of(p[0] - Q23::rational(j, 2) - Q23::rational(s, 2), p);
  return {i, j, k, s};
}

Layer layer_of(const V3& p) { return lattice_coords(p)[3] == 0 ? Layer::A : Layer::B; }

V3 translation(long t0, long t1, long t2) { return hcp_a1() * Q23(t0) + hcp_a2() * Q23(t1) + hcp_c() * Q23(t2); }

const std::array<V3, 16>& numbered() {
  static const std::array<V3, 16> s = thesis_spheres(Layer::A);
  return s;
}

int sphere_number(const V3& p) {
  for (int q = 1; q <= 15; ++q)
    if (numbered()[static_cast<std::size_t>(q)] == p) return q;
  return 0;
}

// ---- subdivision names ---------------------------------------------------------------------------------

V3 direction(const Diagonal& d) { return numbered()[static_cast<std::size_t>(d.b_end)] - numbered()[static_cast<std::size_t>(d.a_end)]; }

const std::string& subdivision_rule() {
  static const std::string r = "'cgal', 'thesis' or 'upper:<u>,lower:<l>' with u one of 1-14, 2-10, 7-8 and l one of 1-15, 2-13, 7-11";
  return r;
}

int diagonal_index(const std::array<Diagonal, 3>& list, std::string_view name, std::string_view which, std::string_view subdivision) {
  for (std::size_t q = 0; q < list.size(); ++q)
    if (name == list[q].name) return static_cast<int>(q);
  throw std::invalid_argument("space_cells: subdivision '" + std::string(subdivision) + "': " + std::string(which) + " diagonal '" +
                              std::string(name) + "' must be one of " + list[0].name + ", " + list[1].name + ", " + list[2].name);
}

}  // namespace space_cells_internal

namespace {

using namespace space_cells_internal;

// ---- space cells ---------------------------------------------------------------------------------------

// eqs. (15)-(16): b^k = outward area vector of the face opposite node k, a^k = -b^k / D with D = 3.
SpaceCell make_cell(const Tet& t) {
  SpaceCell c;
  c.node = t;
  for (std::size_t k = 0; k < 4; ++k) c.label[k] = lattice_label(t[k]);
  math::Mat3<Q23> e;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) e(i, j) = t[i + 1][j] - t[0][j];
  c.volume = abs(math::determinant(e)) / Q23(6);
  if (c.volume.is_zero()) throw std::logic_error("space cell " + c.key() + " is flat");
  for (std::size_t k = 0; k < 4; ++k) {
    std::array<std::size_t, 3> f{};
    for (std::size_t q = 0, n = 0; q < 4; ++q)
      if (q != k) f[n++] = q;
    V3 b = math::cross(t[f[1]] - t[f[0]], t[f[2]] - t[f[0]]) / Q23(2);
    if (math::dot(b, t[f[0]] - t[k]).sign() < 0) b = -b;  // outward: away from node k
    c.b[k] = b;
    c.a[k] = -b / Q23(3);
  }
  return c;
}

struct EdgeRing {
  V3 d;
  std::vector<SpaceCell> cells;                 // the cells around the edge (translates of unit cells)
  std::optional<std::pair<V3, int>> open_face;  // a node w whose face m-n-w is not in exactly two cells
};

// The cells around edge m-n of the infinite periodic system -- every translate of a unit cell that contains
// both nodes -- with eq. (20) d^{mn} = (1/4) sum_t (a^{m(t)} - a^{n(t)}), and whether they close up: every
// other node w of those cells (every face m-n-w around the edge) must belong to exactly two of them.
EdgeRing ring_of(const SpaceCellSystem& sys, const V3& m, const V3& n) {
  const Coords cm = lattice_coords(m), cn = lattice_coords(n);
  EdgeRing r;
  std::map<V3, int, V3Less> wing;
  for (std::size_t ui = 0; ui < sys.unit_cells.size(); ++ui) {
    const SpaceCell& u = sys.unit_cells[ui];
    const auto& cu = sys.unit_cell_sites[ui];
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = 0; j < 4; ++j) {
        if (i == j || cu[i][3] != cm[3] || cu[j][3] != cn[3]) continue;
        bool same = true;
        for (std::size_t q = 0; q < 3; ++q) same = same && cu[j][q] - cu[i][q] == cn[q] - cm[q];
        if (!same) continue;
        // the translate of u that puts node i on m (and so node j on n)
        SpaceCell c = u;
        const V3 t = translation(cm[0] - cu[i][0], cm[1] - cu[i][1], cm[2] - cu[i][2]);
        for (std::size_t k = 0; k < 4; ++k) {
          c.node[k] += t;
          c.label[k] = lattice_label(c.node[k]);
        }
        r.d += (c.a[i] - c.a[j]) / Q23(4);
        for (std::size_t k = 0; k < 4; ++k)
          if (k != i && k != j) ++wing[c.node[k]];
        r.cells.push_back(std::move(c));
      }
  }
  for (const auto& [w, count] : wing)
    if (count != 2) r.open_face = std::make_pair(w, count);
  return r;
}

// ring_of, throwing unless m-n is an edge whose ring of cells is closed.
EdgeRing closed_ring(const SpaceCellSystem& sys, const V3& m, const V3& n, std::string_view what) {
  EdgeRing r = ring_of(sys, m, n);
  const std::string edge = lattice_label(m) + "-" + lattice_label(n);
  if (r.cells.empty())
    throw std::invalid_argument(std::string(what) + ": " + edge + " is no edge of subdivision '" + sys.subdivision + "'");
  if (r.open_face)
    throw std::logic_error(std::string(what) + ": the cells around edge " + edge + " do not close up (face with " +
                           lattice_label(r.open_face->first) + " in " + std::to_string(r.open_face->second) + " cells)");
  return r;
}

std::vector<std::pair<int, int>> naming_candidates() {
  // Table 18 order, then the other diagonals, then every pair of numbered spheres.
  std::vector<std::pair<int, int>> c{{1, 2},  {1, 3},  {1, 4},  {1, 8},  {1, 9},  {1, 10}, {1, 14}, {10, 14}, {8, 10},
                                     {9, 10}, {1, 11}, {1, 12}, {1, 13}, {1, 15}, {2, 10}, {7, 8},  {2, 13},  {7, 11}};
  for (int m = 1; m <= 15; ++m)
    for (int n = m + 1; n <= 15; ++n) c.emplace_back(m, n);
  return c;
}

// The subdivision's name resolved to one diagonal per class (or CGAL's own choice).
struct ResolvedSubdivision {
  bool use_cgal = false;
  int ui = -1, li = -1;  // indices into upper_diagonals and lower_diagonals
};

ResolvedSubdivision resolve_subdivision(const DelaunayHoles& holes, std::string_view subdivision) {
  ResolvedSubdivision r;
  r.use_cgal = subdivision == "cgal";
  std::string_view spec = subdivision == "thesis" ? std::string_view("upper:1-14,lower:1-15") : subdivision;
  if (r.use_cgal) {
    if (!holes.cgal_translation_consistent) throw std::logic_error("space_cells: CGAL's subdivision is not translation consistent");
    r.ui = diagonal_index(upper_diagonals, holes.cgal_upper_diagonal, "upper", subdivision);
    r.li = diagonal_index(lower_diagonals, holes.cgal_lower_diagonal, "lower", subdivision);
  } else {
    const auto comma = spec.find(',');
    if (spec.substr(0, 6) != "upper:" || comma == std::string_view::npos || spec.substr(comma + 1, 6) != "lower:")
      throw std::invalid_argument("space_cells: subdivision '" + std::string(subdivision) + "' is not " + subdivision_rule());
    r.ui = diagonal_index(upper_diagonals, spec.substr(6, comma - 6), "upper", subdivision);
    r.li = diagonal_index(lower_diagonals, spec.substr(comma + 7), "lower", subdivision);
  }
  return r;
}

// The tetrahedral holes as they are; each octahedron re-split into 4 tetrahedra around its diagonal along
// up_dir (upper) or low_dir (lower), or CGAL's own; sorted.
std::vector<Tet> subdivided_tets(const DelaunayHoles& holes, bool use_cgal, const V3& up_dir, const V3& low_dir) {
  std::vector<Tet> tets = holes.tetrahedral_holes;
  for (const auto& o : holes.octahedra) {
    const V3& dir = o.upper ? up_dir : low_dir;
    int pick = use_cgal ? o.cgal_diagonal : -1;
    for (std::size_t q = 0; q < 3 && pick < 0; ++q)
      if (o.diagonal[q].second - o.diagonal[q].first == dir) pick = static_cast<int>(q);
    if (pick < 0) throw std::logic_error("space_cells: octahedron at " + vec_str(o.center) + " lacks the diagonal");
    const auto& [p, q] = o.diagonal[static_cast<std::size_t>(pick)];
    std::vector<V3> equator;
    for (const auto& v : o.vertex)
      if (!(v == p) && !(v == q)) equator.push_back(v);
    int made = 0;
    for (std::size_t i = 0; i < equator.size(); ++i)
      for (std::size_t j = i + 1; j < equator.size(); ++j)
        if (math::norm2(equator[i] - equator[j]) == Q23(1)) {
          tets.push_back(sorted({p, q, equator[i], equator[j]}));
          ++made;
        }
    if (made != 4) throw std::logic_error("space_cells: octahedron equator is not a 4-cycle");
  }
  std::sort(tets.begin(), tets.end(), tet_less);
  return tets;
}

using EdgeClasses = std::map<std::array<Coords, 2>, std::pair<V3, V3>>;  // class -> first edge seen

// Translation classes of vertices, edges, faces and cells (the cell complex on the 3-torus): sets the class
// counts, the unit cells and the unit volume of sys; returns the edge classes.
EdgeClasses classify_translation_classes(SpaceCellSystem& sys) {
  std::map<V3, Coords, V3Less> coords;
  for (const auto& c : sys.cells)
    for (const auto& p : c.node)
      if (!coords.count(p)) coords.emplace(p, lattice_coords(p));
  std::set<std::array<Coords, 1>> vclass;
  EdgeClasses eclass;
  std::set<std::array<Coords, 3>> fclass;
  std::map<std::array<Coords, 4>, std::size_t> cclass;  // class -> representative cell
  auto numbered_nodes = [](const SpaceCell& c) {
    return std::count_if(c.label.begin(), c.label.end(), [](const std::string& s) { return s[0] != 'A' && s[0] != 'B'; });
  };
  for (std::size_t ci = 0; ci < sys.cells.size(); ++ci) {
    const auto& c = sys.cells[ci];
    std::array<Coords, 4> cc{};
    for (std::size_t k = 0; k < 4; ++k) {
      cc[k] = coords.at(c.node[k]);
      vclass.insert(class_key<1>({cc[k]}));
    }
    const auto key = class_key<4>(cc);
    auto [it, fresh] = cclass.emplace(key, ci);
    if (!fresh && numbered_nodes(c) > numbered_nodes(sys.cells[it->second])) it->second = ci;
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = i + 1; j < 4; ++j) {
        eclass.emplace(class_key<2>({cc[i], cc[j]}), std::make_pair(c.node[i], c.node[j]));
        for (std::size_t k = j + 1; k < 4; ++k) fclass.insert(class_key<3>({cc[i], cc[j], cc[k]}));
      }
  }
  sys.vertex_classes = static_cast<int>(vclass.size());
  sys.edge_classes = static_cast<int>(eclass.size());
  sys.face_classes = static_cast<int>(fclass.size());
  sys.cell_classes = static_cast<int>(cclass.size());
  for (const auto& [key, ci] : cclass) {
    const SpaceCell& c = sys.cells[ci];
    sys.unit_cells.push_back(c);
    sys.unit_cell_sites.push_back({coords.at(c.node[0]), coords.at(c.node[1]), coords.at(c.node[2]), coords.at(c.node[3])});
    sys.unit_volume += c.volume;
  }
  return eclass;
}

// One representative edge per class, named by the thesis numbering where possible.
void add_unit_edges(SpaceCellSystem& sys, const EdgeClasses& eclass) {
  std::set<std::array<Coords, 2>> named;
  auto add_unit_edge = [&](std::string name, const V3& m, const V3& n) {
    const EdgeRing r = closed_ring(sys, m, n, "space_cells");
    UnitEdge e{std::move(name), m, n, layer_of(m), layer_of(n), m - n, r.d, static_cast<int>(r.cells.size())};
    sys.unit_edges.emplace(e.name, e);
  };
  const auto& s = numbered();
  for (const auto& [m, n] : naming_candidates()) {
    const V3& xm = s[static_cast<std::size_t>(m)];
    const V3& xn = s[static_cast<std::size_t>(n)];
    const auto key = class_key<2>({lattice_coords(xm), lattice_coords(xn)});
    if (!eclass.count(key) || !named.insert(key).second) continue;  // no edge, or its class is named
    add_unit_edge(std::to_string(m) + "-" + std::to_string(n), xm, xn);
  }
  // A class not between numbered spheres: named by its branch vector.
  for (const auto& [key, e] : eclass)
    if (named.insert(key).second) add_unit_edge(vec_str(e.first - e.second), e.first, e.second);
}

}  // namespace

LatticeCoords lattice_coordinates(const V3& position) { return lattice_coords(position); }

std::string lattice_label(const V3& position) {
  const Coords c = lattice_coords(position);
  if (const int q = sphere_number(position)) return std::to_string(q);
  return std::string(c[3] == 0 ? "A(" : "B(") + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) + ")";
}

std::string SpaceCell::key() const {
  std::vector<std::string> l(label.begin(), label.end());
  auto numeric = [](const std::string& s) { return !s.empty() && std::isdigit(static_cast<unsigned char>(s[0])); };
  std::sort(l.begin(), l.end(), [&](const std::string& x, const std::string& y) {
    if (numeric(x) != numeric(y)) return numeric(x);
    if (numeric(x)) return std::stoi(x) < std::stoi(y);
    return x < y;
  });
  std::string k;
  for (const auto& s : l) k += (k.empty() ? "" : "-") + s;
  return k;
}

const V3& SpaceCell::b_of(std::string_view node_label) const {
  for (std::size_t k = 0; k < 4; ++k)
    if (label[k] == node_label) return b[k];
  throw std::invalid_argument("SpaceCell::b_of: node '" + std::string(node_label) + "' is not a node of cell " + key());
}

const V3& SpaceCell::a_of(std::string_view node_label) const {
  for (std::size_t k = 0; k < 4; ++k)
    if (label[k] == node_label) return a[k];
  throw std::invalid_argument("SpaceCell::a_of: node '" + std::string(node_label) + "' is not a node of cell " + key());
}

std::vector<std::string> translation_consistent_subdivisions() {
  std::vector<std::string> out;
  for (const auto& u : upper_diagonals)
    for (const auto& l : lower_diagonals) out.push_back(std::string("upper:") + u.name + ",lower:" + l.name);
  return out;
}

SpaceCellSystem space_cells(std::string_view subdivision) {
  const DelaunayHoles& holes = delaunay_holes();
  SpaceCellSystem sys;
  sys.subdivision = std::string(subdivision);
  const ResolvedSubdivision r = resolve_subdivision(holes, subdivision);
  sys.upper_diagonal = upper_diagonals[static_cast<std::size_t>(r.ui)].name;
  sys.lower_diagonal = lower_diagonals[static_cast<std::size_t>(r.li)].name;
  const V3 up_dir = direction(upper_diagonals[static_cast<std::size_t>(r.ui)]);
  const V3 low_dir = direction(lower_diagonals[static_cast<std::size_t>(r.li)]);
  const std::vector<Tet> tets = subdivided_tets(holes, r.use_cgal, up_dir, low_dir);
  sys.cells.reserve(tets.size());
  for (const auto& t : tets) sys.cells.push_back(make_cell(t));
  const EdgeClasses eclass = classify_translation_classes(sys);
  add_unit_edges(sys, eclass);
  return sys;
}

V3 complementary_area(const SpaceCellSystem& system, const V3& m, const V3& n) { return closed_ring(system, m, n, "complementary_area").d; }

std::map<std::string, SpaceCell> cells_around_edge(const SpaceCellSystem& system, int m, int n) {
  auto check = [](const char* field, int v) {
    if (v < 1 || v > 15)
      throw std::invalid_argument(std::string("cells_around_edge: ") + field + " = " + std::to_string(v) +
                                  " is not a thesis sphere number (1..15)");
  };
  check("m", m);
  check("n", n);
  const V3& xm = numbered()[static_cast<std::size_t>(m)];
  const V3& xn = numbered()[static_cast<std::size_t>(n)];
  std::map<std::string, SpaceCell> out;
  for (auto& c : closed_ring(system, xm, xn, "cells_around_edge").cells) out.emplace(c.key(), std::move(c));
  return out;
}

M3 edge_identity(const SpaceCellSystem& system) {
  M3 sum;
  for (const auto& [name, e] : system.unit_edges) sum += math::outer(e.branch, e.d);
  return sum;
}

// eq. (21) displacement gradient from the complementary area vectors
M3 bagi_displacement_gradient(const SpaceCellSystem& system, const std::function<V3(const LatticeSite&)>& u) {
  M3 sum;
  for (const auto& [name, e] : system.unit_edges) sum += math::outer(u(LatticeSite{e.m, e.m_layer}) - u(LatticeSite{e.n, e.n_layer}), e.d);
  return sum * system.unit_volume.inverse();
}

M3 bagi_gradient_affine(const SpaceCellSystem& system, const M3& E) {
  return bagi_displacement_gradient(system, [&](const LatticeSite& s) { return E * s.position; });
}

M3 bagi_gradient_internal_shift(const SpaceCellSystem& system, const V3& shift) {
  return bagi_displacement_gradient(system, [&](const LatticeSite& s) { return s.layer == Layer::B ? shift : V3{}; });
}

}  // namespace grainproof::theory
