#include "lib/packing/hcp.hpp"

#include <string>

#include "lib/packing/close_packed.hpp"
#include "theory/hcp/counts.hpp"

namespace grainproof::packing {

Packing hcp_periodic(int n, int p, int q) {
  const std::string why = " (thesis sec. 4.2.1: below it a sphere touches another one twice through the periodic boundary)";
  require_parameter(n >= 3, "n", n, "a periodic HCP needs at least 3 spheres a row" + why);
  require_parameter(p >= 2, "p", p, "a periodic HCP needs at least 2 odd/even row pairs" + why);
  require_parameter(q >= 2, "q", q, "a periodic HCP needs at least 2 A/B layer pairs" + why);
  Packing pk = close_packed_periodic("hcp", "AB", n, p, q);
  pk.n = n, pk.p = p, pk.q = q;
  return pk;
}

Packing hcp_walls(int n, int p, int q) {
  require_parameter(n >= 2, "n", n, "an HCP between walls needs at least 2 spheres in an odd row (even rows hold n - 1)");
  require_parameter(p >= 1, "p", p, "an HCP between walls needs at least 1 odd/even row pair");
  require_parameter(q >= 1, "q", q, "an HCP between walls needs at least 1 A/B layer pair");
  Packing pk;
  pk.lattice = "hcp";
  pk.boundary = BoundaryKind::walls;
  pk.frame = close_packed_frame();
  pk.n = n, pk.p = p, pk.q = q;
  pk.origin_a = 1.0;  // eq. 131: the first sphere lies a - delta from the low walls
  pk.origin_delta = -1.0;
  // eqs. 138-140: the high walls lie a - delta beyond the last sites: x at (n-1) l, y at the last
  // A even row sqrt3 (p - 1) l + sqrt3/2 l, z at the top B layer 2 sqrt(2/3) (q - 1) l + sqrt(2/3) l.
  const std::int64_t hi[3] = {2 * (n - 1), 6 * p - 3, 2 * q - 1};
  for (int axis = 0; axis < 3; ++axis) {
    pk.walls[static_cast<std::size_t>(2 * axis)] = {axis, -1, 0};
    pk.walls[static_cast<std::size_t>(2 * axis + 1)] = {axis, +1, hi[axis]};
  }
  auto row = [&](int count, int x0, int y, int z, char layer) {
    for (int i = 0; i < count; ++i) {
      pk.sites.push_back({x0 + 2 * i, y, z});
      pk.layer.push_back(layer);
    }
  };
  pk.sites.reserve(static_cast<std::size_t>(theory::wall_sphere_count({n, p, q})));  // eq. (141)
  for (int k = 0; k < q; ++k) {
    // A layer (Appendix B.2 lines 2-9): eq. 131 odd rows, eq. 132 even rows. Eq. 132 as printed reads
    // (2a - delta)(n - 1) + ...; the sphere index is meant: (2a - delta)(i - 1) + 1/2 (2a - delta) + a - delta.
    for (int j = 0; j < p; ++j) {
      row(n, 0, 6 * j, 2 * k, 'A');          // eqs. 131, 133, 136
      row(n - 1, 1, 6 * j + 3, 2 * k, 'A');  // eqs. 132 (corrected), 134, 136
    }
    // B layer (lines 10-20): x reversed, y shifted l/(2 sqrt3), one row less: p - 1 pairs and a last odd row.
    for (int j = 0; j < p - 1; ++j) {
      row(n - 1, 1, 6 * j + 1, 2 * k + 1, 'B');  // eq. 137
      row(n, 0, 6 * j + 4, 2 * k + 1, 'B');
    }
    row(n - 1, 1, 6 * (p - 1) + 1, 2 * k + 1, 'B');  // eq. 135: the last (odd) row
  }
  return pk;
}

}  // namespace grainproof::packing
