#include "lib/io/lattice_2d.hpp"

#include <string>

#include "lib/packing/close_packed.hpp"

namespace grainproof::io {

packing::Packing hex2d_periodic(int n, int p) {
  const std::string why = " (a disk may not touch another one twice through the periodic boundary)";
  packing::require_parameter(n >= 3, "n", n, "a periodic hex2d lattice needs at least 3 disks a row" + why);
  packing::require_parameter(p >= 2, "p", p, "a periodic hex2d lattice needs at least 2 rows" + why);
  packing::require_parameter(p % 2 == 0, "p", p, "a periodic hex2d lattice needs an even number of rows (odd rows are shifted by l/2)");
  packing::Packing pk;
  pk.lattice = "hex2d";
  pk.boundary = packing::BoundaryKind::periodic;
  pk.frame = packing::close_packed_frame();
  pk.box_units = {2 * std::int64_t{n}, 3 * std::int64_t{p}, 1};
  pk.origin_a = 0.5;
  pk.n = n, pk.p = p, pk.q = 1;
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < n; ++i) {
      pk.sites.push_back({2 * std::int64_t{i} + (j % 2), 3 * std::int64_t{j}, 0});
      pk.layer.push_back('A');
    }
  return pk;
}

packing::Packing square2d_periodic(int n, int p) {
  const std::string why = "a periodic square2d lattice needs at least 3 disks along x and y";
  packing::require_parameter(n >= 3, "n", n, why);
  packing::require_parameter(p >= 3, "p", p, why);
  packing::Packing pk;
  pk.lattice = "square2d";
  pk.boundary = packing::BoundaryKind::periodic;
  pk.frame = packing::cubic_frame();
  pk.box_units = {n, p, 1};
  pk.origin_a = 0.5;
  pk.n = n, pk.p = p, pk.q = 1;
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < n; ++i) {
      pk.sites.push_back({i, j, 0});
      pk.layer.push_back('S');
    }
  return pk;
}

}  // namespace grainproof::io
