// The edges of a tessellation, each once per translation class (lib/tessellation/tessellation.hpp).
#include <algorithm>
#include <stdexcept>
#include <string>

#include "lib/tessellation/tessellation.hpp"

namespace grainproof::tessellation {

namespace {

Image minus(const Image& a, const Image& b) {
  return {std::int8_t(a[0] - b[0]), std::int8_t(a[1] - b[1]), std::int8_t(a[2] - b[2])};
}
Image negate(const Image& a) { return {std::int8_t(-a[0]), std::int8_t(-a[1]), std::int8_t(-a[2])}; }

}  // namespace

EdgeTable edge_table(const Tessellation& t, const std::vector<char>& use_cell) {
  if (!use_cell.empty() && use_cell.size() != t.cells.size())
    throw std::invalid_argument("edge_table: use_cell has " + std::to_string(use_cell.size()) + " entries for " +
                                std::to_string(t.cells.size()) + " cells (one per cell or none)");
  EdgeTable e;
  e.cell_edge.resize(t.cells.size());
  e.cell_edge_sign.resize(t.cells.size());
  // Adjacency of the edge's first sphere m: (n, r, edge index), searched linearly (about 14 per sphere).
  struct Entry {
    std::uint32_t n;
    Image r;
    std::uint32_t index;
  };
  std::vector<std::vector<Entry>> adjacency(t.spheres);
  e.edges.reserve(t.cells.size() * 7 / 6 + 16);
  for (std::size_t c = 0; c < t.cells.size(); ++c) {
    if (!use_cell.empty() && !use_cell[c]) continue;
    const Cell& cell = t.cells[c];
    for (std::size_t k = 0; k < 6; ++k) {
      const Node& a = cell[cell_edges[k][0]];
      const Node& b = cell[cell_edges[k][1]];
      Edge edge{a.sphere, b.sphere, minus(b.image, a.image)};
      std::int8_t sign = 1;
      if (a.sphere > b.sphere || (a.sphere == b.sphere && edge.r < Image{0, 0, 0})) {
        edge = Edge{b.sphere, a.sphere, negate(edge.r)};
        sign = -1;
      }
      auto& adj = adjacency[edge.m];
      auto it = std::find_if(adj.begin(), adj.end(), [&](const Entry& x) { return x.n == edge.n && x.r == edge.r; });
      std::uint32_t index;
      if (it == adj.end()) {
        index = std::uint32_t(e.edges.size());
        adj.push_back(Entry{edge.n, edge.r, index});
        e.edges.push_back(edge);
        e.on_hull.push_back(0);
        e.cells_around.push_back(0);
      } else {
        index = it->index;
      }
      e.cell_edge[c][k] = index;
      e.cell_edge_sign[c][k] = sign;
      ++e.cells_around[index];
    }
    if (const std::uint8_t hull = t.hull_faces.empty() ? 0 : t.hull_faces[c])
      for (std::size_t k = 0; k < 6; ++k) {
        // The edge i-j lies in the faces opposite nodes k and l.
        const int nk = cell_edges[k][2], nl = cell_edges[k][3];
        if ((hull >> nk) & 1u || (hull >> nl) & 1u) e.on_hull[e.cell_edge[c][k]] = 1;
      }
  }
  return e;
}

}  // namespace grainproof::tessellation
