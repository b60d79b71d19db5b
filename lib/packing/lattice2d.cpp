#include "lib/packing/lattice2d.hpp"

#include <algorithm>
#include <string>

#include "lib/packing/close_packed.hpp"

namespace grainproof::packing {

LatticeFrame hex2d_frame() { return {"hex2d", {Fraction{1, 4}, Fraction{3, 4}, Fraction{1, 1}}}; }

namespace {

Packing plane(const std::string& lattice, BoundaryKind boundary, const LatticeFrame& frame, int n, int p, bool shifted) {
  Packing pk;
  pk.lattice = lattice;
  pk.boundary = boundary;
  pk.frame = frame;
  pk.n = n, pk.p = p, pk.q = 0;
  const int step = shifted ? 2 : 1;  // hex2d: X in units of l/2
  for (int r = 0; r < p; ++r)
    for (int i = 0; i < n; ++i) {
      pk.sites.push_back({step * i + (shifted ? r % 2 : 0), r, 0});
      pk.layer.push_back('S');
    }
  if (boundary == BoundaryKind::periodic) {
    pk.box_units = {step * n, p, 0};
    pk.origin_a = 0.5;  // as eq. 120: the first disk a/2 from the low faces
    pk.origin_delta = 0.0;
  } else {
    pk.origin_a = 1.0;  // as eq. 131: the first disk a - delta from the low walls
    pk.origin_delta = -1.0;
    std::int64_t xmax = 0;
    for (const auto& s : pk.sites) xmax = std::max(xmax, s[0]);
    pk.walls = {Wall{0, -1, 0}, Wall{0, +1, xmax}, Wall{1, -1, 0}, Wall{1, +1, p - 1}, Wall{2, -1, 0}, Wall{2, +1, 0}};
  }
  return pk;
}

}  // namespace

Packing hex2d_periodic(int n, int p) {
  const std::string why = " (a disk may not touch another one twice through the periodic boundary)";
  require_parameter(n >= 3, "n", n, "a periodic hex2d needs at least 3 disks a row" + why);
  require_parameter(p >= 4 && p % 2 == 0, "p", p, "a periodic hex2d needs an even number of rows, at least 4 (odd rows are shifted)" + why);
  return plane("hex2d", BoundaryKind::periodic, hex2d_frame(), n, p, true);
}

Packing hex2d_walls(int n, int p) {
  require_parameter(n >= 1, "n", n, "a hex2d between walls needs at least 1 disk a row");
  require_parameter(p >= 1, "p", p, "a hex2d between walls needs at least 1 row");
  return plane("hex2d", BoundaryKind::walls, hex2d_frame(), n, p, true);
}

Packing square2d_periodic(int n, int p) {
  const std::string why = "a periodic square2d needs at least 3 disks along each axis";
  require_parameter(n >= 3, "n", n, why);
  require_parameter(p >= 3, "p", p, why);
  return plane("square2d", BoundaryKind::periodic, cubic_frame(), n, p, false);
}

Packing square2d_walls(int n, int p) {
  require_parameter(n >= 1, "n", n, "a square2d between walls needs at least 1 disk along x");
  require_parameter(p >= 1, "p", p, "a square2d between walls needs at least 1 disk along y");
  return plane("square2d", BoundaryKind::walls, cubic_frame(), n, p, false);
}

}  // namespace grainproof::packing
