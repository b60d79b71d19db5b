// The edges of a tessellation, each once per translation class (lib/tessellation/tessellation.hpp).
#include <algorithm>
#include <stdexcept>
#include <string>

#include "lib/tessellation/huge_page_allocator.hpp"
#include "lib/tessellation/tessellation.hpp"

namespace grainproof::tessellation {

namespace {

Image minus(const Image& a, const Image& b) { return {std::int8_t(a[0] - b[0]), std::int8_t(a[1] - b[1]), std::int8_t(a[2] - b[2])}; }
Image negate(const Image& a) { return {std::int8_t(-a[0]), std::int8_t(-a[1]), std::int8_t(-a[2])}; }

}  // namespace

EdgeTable edge_table(const Tessellation& t, const std::vector<char>& use_cell) {
  if (!use_cell.empty() && use_cell.size() != t.cells.size())
    throw std::invalid_argument("edge_table: use_cell has " + std::to_string(use_cell.size()) + " entries for " +
                                std::to_string(t.cells.size()) + " cells (one per cell or none)");
  EdgeTable e;
  e.cell_edge.resize(t.cells.size());
  e.cell_edge_sign.resize(t.cells.size());
  // Adjacency of the edge's first sphere m: (n, r, edge index), searched linearly (about 7 edges have a given
  // first sphere). A flat table of `slots` entries per sphere (one or two cache lines, the spheres in order,
  // huge pages) instead of a vector per sphere; the rare sphere with more edges continues in `overflow`.
  struct Entry {
    std::uint32_t n;
    Image r;
    std::uint32_t index;
  };
  constexpr std::size_t slots = 8;
  std::vector<Entry, HugePageAllocator<Entry>> table(t.spheres * slots);
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> used(t.spheres, 0);  // edges per first sphere
  std::vector<std::vector<Entry>> overflow;                                         // allocated on first use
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
      const Entry* row = table.data() + std::size_t(edge.m) * slots;
      const std::size_t k_used = used[edge.m];
      const auto same = [&](const Entry& x) { return x.n == edge.n && x.r == edge.r; };
      const Entry* hit = std::find_if(row, row + std::min(k_used, slots), same);
      if (hit == row + std::min(k_used, slots)) {
        hit = nullptr;
        if (k_used > slots) {
          const auto& more = overflow[edge.m];
          const auto it = std::find_if(more.begin(), more.end(), same);
          if (it != more.end()) hit = &*it;
        }
      }
      std::uint32_t index;
      if (hit == nullptr) {
        index = std::uint32_t(e.edges.size());
        const Entry entry{edge.n, edge.r, index};
        if (k_used < slots) {
          table[std::size_t(edge.m) * slots + k_used] = entry;
        } else {
          if (overflow.empty()) overflow.resize(t.spheres);
          overflow[edge.m].push_back(entry);
        }
        used[edge.m] = std::uint32_t(k_used + 1);
        e.edges.push_back(edge);
        e.on_hull.push_back(0);
        e.cells_around.push_back(0);
      } else {
        index = hit->index;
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
