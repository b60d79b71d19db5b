// exact_hcp_lattice (explain.hpp): the exact HCP sites of a snapshot, for the exact columns of an explanation.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "lib/explain/explain.hpp"
#include "lib/analysis/cell.hpp"
#include "lib/explain/explain_format.hpp"
#include "theory/hcp/space_cells.hpp"

namespace grainproof::explain {

using namespace detail;
using analysis::Cell;
using core::Boundary;

std::optional<ExactLattice> exact_hcp_lattice(const tessellation::Frame<double>& f, const core::PointSet<double>& ps, std::size_t center,
                                              double rel_tol) {
  const std::size_t N = ps.size();
  if (N < 2) return std::nullopt;
  const Cell<double> cell = Cell<double>::of(ps);
  double l = INFINITY;
  for (std::size_t p = 0; p < N; ++p)
    if (p != center) l = std::min(l, norm(cell.minimum_image(f.x[p] - f.x[center])));
  if (!(l > 0) || !std::isfinite(l)) return std::nullopt;
  for (int layer = 0; layer < 2; ++layer) {
    ExactLattice e;
    e.l = l;
    e.origin = f.x[center] - (layer ? to_d(theory::hcp_b_offset()) * l : D3{});
    bool ok = true;
    for (std::size_t p = 0; p < N && ok; ++p) {
      const auto s = snap((f.x[p] - e.origin) / l, rel_tol);
      if (!s)
        ok = false;
      else
        e.site.push_back(*s);
    }
    if (ok && ps.boundary == core::Boundary::periodic)
      for (std::size_t a = 0; a < 3 && ok; ++a) {
        D3 v{};
        v[a] = f.length[a] / l;
        const auto s = snap(v, rel_tol);
        if (!s || theory::lattice_coordinates(*s)[3] != 0)
          ok = false;
        else
          e.box[a] = (*s)[a];
      }
    if (ok) return e;
  }
  return std::nullopt;
}

}  // namespace grainproof::explain
