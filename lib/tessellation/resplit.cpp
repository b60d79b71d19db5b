#include "lib/tessellation/resplit.hpp"
#include "lib/tessellation/huge_page_allocator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <compare>
#include <cstdint>
#include <vector>

namespace grainproof::tessellation {

namespace {

using D3 = std::array<double, 3>;
// The per-cell work arrays (~70 bytes a cell, ~400 MB at 10^6 spheres) are first touched here and dropped at the
// end: huge pages spare most of their page faults (lib/tessellation/huge_page_allocator.hpp).
template <class T>
using WorkVector = std::vector<T, HugePageAllocator<T>>;

D3 sub(const D3& a, const D3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 cross(const D3& a, const D3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

D3 node_position(const Input& in, const Node& n) {
  D3 p = in.position[n.sphere];
  for (std::size_t a = 0; a < 3; ++a) p[a] += double(n.image[a]) * in.box_length[a];
  return p;
}

// Circumcenter and radius of 4 points (relative to the first, for accuracy).
std::pair<D3, double> circumsphere(const std::array<D3, 4>& x) {
  const D3 e1 = sub(x[1], x[0]), e2 = sub(x[2], x[0]), e3 = sub(x[3], x[0]);
  const double det = dot(e1, cross(e2, e3));
  const D3 c23 = cross(e2, e3), c31 = cross(e3, e1), c12 = cross(e1, e2);
  D3 c{};
  for (std::size_t a = 0; a < 3; ++a) c[a] = (dot(e1, e1) * c23[a] + dot(e2, e2) * c31[a] + dot(e3, e3) * c12[a]) / (2 * det);
  const double r = std::sqrt(dot(c, c));
  for (std::size_t a = 0; a < 3; ++a) c[a] += x[0][a];
  return {c, r};
}

struct Key {
  long i, j, k;
  auto operator<=>(const Key&) const = default;
};
// One cell in the bin table, sorted by bin then cell index (the order the cells are met in each bin).
struct Binned {
  Key key;
  std::uint32_t cell;
  auto operator<=>(const Binned&) const = default;
};

// The circumcenters of the cells binned in a grid of width h, sorted so that each bin is one run of `bins`.
class CenterBins {
 public:
  CenterBins(const Input& in, const WorkVector<D3>& center, const WorkVector<double>& radius, double h, double rel_tol)
      : in_(in), center_(center), periodic_(in.boundary == core::Boundary::periodic), h_(h) {
    const std::size_t nc = center.size();
    if (periodic_)
      for (std::size_t a = 0; a < 3; ++a) nb_[a] = std::max<long>(1, static_cast<long>(std::ceil(in.box_length[a] / h)));
    bins_.resize(nc);
    near_.resize(nc);
    for (std::size_t c = 0; c < nc; ++c) {
      const D3 wc = wrapped(center[c]);
      bins_[c] = Binned{key_of(wc, 0, 0, 0), static_cast<std::uint32_t>(c)};
      near_[c] = near_face(wc, rel_tol * radius[c]);
    }
    std::sort(bins_.begin(), bins_.end());
    slot_.resize(nc);
    for (std::size_t p = 0; p < nc; ++p) slot_[bins_[p].cell] = static_cast<std::uint32_t>(p);
  }

  // Calls visit(lo, hi) on each run of `bins` that may hold a cell within the tolerance of cell c.
  template <class Visit>
  void for_each_candidate_run(std::size_t c, Visit&& visit) const {
    if (!near_[c]) {
      // Own bin only: the run of equal keys around this cell's slot.
      auto lo = bins_.begin() + slot_[c], hi = lo;
      while (lo != bins_.begin() && (lo - 1)->key == bins_[slot_[c]].key) --lo;
      while (hi != bins_.end() && hi->key == bins_[slot_[c]].key) ++hi;
      visit(lo, hi);
    } else {
      for (long di = -1; di <= 1; ++di)
        for (long dj = -1; dj <= 1; ++dj)
          for (long dk = -1; dk <= 1; ++dk) {
            const auto [lo, hi] = bin_range(key_of(wrapped(center_[c]), di, dj, dk));
            visit(lo, hi);
          }
    }
  }

  // Minimum-image offset (in box lengths) that takes center b onto center a, and their distance.
  double image_shift(std::size_t a, std::size_t b, std::array<int, 3>& shift) const {
    D3 d = sub(center_[a], center_[b]);
    shift = {0, 0, 0};
    if (periodic_)
      for (std::size_t k = 0; k < 3; ++k) {
        const double m = std::round(d[k] / in_.box_length[k]);
        shift[k] = static_cast<int>(m);
        d[k] -= m * in_.box_length[k];
      }
    return std::sqrt(dot(d, d));
  }

 private:
  D3 wrapped(D3 c) const {
    if (periodic_)
      for (std::size_t a = 0; a < 3; ++a) c[a] -= std::floor(c[a] / in_.box_length[a]) * in_.box_length[a];
    return c;
  }
  Key key_of(const D3& w, long di, long dj, long dk) const {
    std::array<long, 3> q{static_cast<long>(std::floor(w[0] / h_)) + di, static_cast<long>(std::floor(w[1] / h_)) + dj,
                          static_cast<long>(std::floor(w[2] / h_)) + dk};
    if (periodic_)
      for (std::size_t a = 0; a < 3; ++a) q[a] = ((q[a] % nb_[a]) + nb_[a]) % nb_[a];
    return Key{q[0], q[1], q[2]};
  }
  auto bin_range(const Key& k) const {
    const auto lo = std::lower_bound(bins_.begin(), bins_.end(), Binned{k, 0});
    auto hi = lo;
    while (hi != bins_.end() && hi->key == k) ++hi;
    return std::pair{lo, hi};
  }
  // Whether center w lies within d of a face of its bin (or of the periodic box): only then can a cell within
  // d of it lie in another bin. The slack 2x covers the rounding of w / h (~1e-8 h << d).
  bool near_face(const D3& wc, double d) const {
    for (std::size_t a = 0; a < 3; ++a) {
      const double f = wc[a] - std::floor(wc[a] / h_) * h_;
      if (f < 2 * d || h_ - f < 2 * d) return true;
      if (periodic_ && (wc[a] < 2 * d || in_.box_length[a] - wc[a] < 2 * d)) return true;
    }
    return false;
  }

  const Input& in_;
  const WorkVector<D3>& center_;
  bool periodic_;
  double h_;
  std::array<long, 3> nb_{0, 0, 0};
  // The bins as one sorted array (a hash map of vectors costs a few cache misses per probe, 27 probes per
  // cell): cells within the tolerance of each other share a bin unless one lies within it of a bin face.
  WorkVector<Binned> bins_;
  WorkVector<char> near_;           // near_face of the wrapped center, at the cell's tolerance
  WorkVector<std::uint32_t> slot_;  // position of each cell in `bins`
};

using Group = std::vector<std::pair<std::uint32_t, std::array<int, 3>>>;

// The circumspheres of all cells; returns their mean radius.
double circumspheres(const Input& in, const Tessellation& t, WorkVector<D3>& center, WorkVector<double>& radius) {
  const std::size_t nc = t.cells.size();
  double rmean = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    std::array<D3, 4> x;
    for (std::size_t k = 0; k < 4; ++k) x[k] = node_position(in, t.cells[c][k]);
    std::tie(center[c], radius[c]) = circumsphere(x);
    rmean += radius[c];
  }
  rmean /= double(nc);
  return rmean;
}

// The cells whose circumcenter lies within tol of cell c's, each with its image shift onto cell c.
void collect_group(const CenterBins& bins, std::size_t c, double tol, Group& group) {
  group.clear();
  auto visit = [&](auto lo, auto hi) {
    for (auto it = lo; it != hi; ++it) {
      const auto o = it->cell;
      std::array<int, 3> s{};
      if (bins.image_shift(c, o, s) <= tol && std::none_of(group.begin(), group.end(), [&](const auto& g) { return g.first == o; }))
        group.push_back({o, s});
    }
  };
  bins.for_each_candidate_run(c, visit);
}

// The 4 positively oriented cells, as canonical translates, that split the octahedron p, q, ring along p-q.
std::array<Cell, 4> octahedron_cells(const Input& in, const Node& p, const Node& q, const std::array<Node, 4>& ring) {
  std::array<Cell, 4> fresh;
  for (std::size_t k = 0; k < 4; ++k) {
    Cell cell{p, q, ring[k], ring[(k + 1) % 4]};
    const D3 x0 = node_position(in, cell[0]);
    const double o =
        dot(sub(node_position(in, cell[1]), x0), cross(sub(node_position(in, cell[2]), x0), sub(node_position(in, cell[3]), x0)));
    if (o < 0) std::swap(cell[2], cell[3]);
    // canonical translate: the smallest node at image (0, 0, 0)
    const Node best = *std::min_element(cell.begin(), cell.end(), node_less);
    for (auto& n : cell)
      for (std::size_t a = 0; a < 3; ++a) n.image[a] = static_cast<std::int8_t>(n.image[a] - best.image[a]);
    fresh[k] = cell;
  }
  return fresh;
}

// Re-splits the group of 4 cells sharing circumcenter `center` (radius `radius`) when it is an interior octahedron
// whose 3rd and 4th vertex in lexicographic order are opposite; returns whether it did.
bool resplit_octahedron(const Input& in, Tessellation& t, const Group& group, const D3& center, double radius, double rel_tol) {
  bool hull = false;
  for (const auto& g : group) hull = hull || (!t.hull_faces.empty() && t.hull_faces[g.first] != 0);
  if (hull) return false;
  // The 6 vertices, each cell translated onto cell c's copy of the octahedron.
  std::vector<Node> v;
  for (const auto& [o, s] : group)
    for (Node n : t.cells[o]) {
      for (std::size_t a = 0; a < 3; ++a) n.image[a] = static_cast<std::int8_t>(n.image[a] + s[a]);
      if (std::find(v.begin(), v.end(), n) == v.end()) v.push_back(n);
    }
  if (v.size() != 6) return false;
  const double lt = rel_tol * radius;
  auto lex_less = [&](const Node& a, const Node& b) {
    const D3 pa = node_position(in, a), pb = node_position(in, b);
    for (std::size_t k = 0; k < 3; ++k)
      if (std::abs(pa[k] - pb[k]) > lt) return pa[k] < pb[k];
    return false;
  };
  std::stable_sort(v.begin(), v.end(), lex_less);
  const Node p = v[2], q = v[3];
  const D3 xp = node_position(in, p), xq = node_position(in, q);
  auto opposite = [&](const D3& a, const D3& b) {
    D3 m{};
    for (std::size_t k = 0; k < 3; ++k) m[k] = 0.5 * (a[k] + b[k]) - center[k];
    return std::sqrt(dot(m, m)) <= 1e-6 * radius;
  };
  if (!opposite(xp, xq)) return false;
  std::vector<Node> eq;
  for (std::size_t k = 0; k < 6; ++k)
    if (k != 2 && k != 3) eq.push_back(v[k]);
  // ring e0, e1, e2 = opposite of e0, e3
  std::vector<Node> rest;
  int opp = -1;
  for (std::size_t k = 1; k < 4; ++k)
    if (opposite(node_position(in, eq[0]), node_position(in, eq[k]))) opp = static_cast<int>(k);
  if (opp < 0) return false;
  for (std::size_t k = 1; k < 4; ++k)
    if (static_cast<int>(k) != opp) rest.push_back(eq[k]);
  const std::array<Node, 4> ring{eq[0], rest[0], eq[static_cast<std::size_t>(opp)], rest[1]};
  const std::array<Cell, 4> fresh = octahedron_cells(in, p, q, ring);
  for (std::size_t k = 0; k < 4; ++k) {
    t.cells[group[k].first] = fresh[k];
    if (!t.hull_faces.empty()) t.hull_faces[group[k].first] = 0;
  }
  return true;
}

}  // namespace

std::size_t resplit_degenerate_octahedra(const Input& in, Tessellation& t, double rel_tol) {
  const std::size_t nc = t.cells.size();
  if (nc < 4) return 0;
  WorkVector<D3> center(nc);
  WorkVector<double> radius(nc);
  const double rmean = circumspheres(in, t, center, radius);
  // Bins of width h >> the tolerance: equal centers lie in the same or a neighbouring bin.
  const double h = 1e-6 * rmean;
  const CenterBins bins(in, center, radius, h, rel_tol);
  WorkVector<char> done(nc, 0);
  std::size_t resplit = 0;
  Group group;  // reused: one allocation, not one per cell
  for (std::size_t c = 0; c < nc; ++c) {
    if (done[c]) continue;
    collect_group(bins, c, rel_tol * radius[c], group);
    for (const auto& g : group) done[g.first] = 1;
    if (group.size() != 4) continue;
    if (resplit_octahedron(in, t, group, center[c], radius[c], rel_tol)) ++resplit;
  }
  return resplit;
}

}  // namespace grainproof::tessellation
