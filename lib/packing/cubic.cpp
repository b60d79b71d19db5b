#include "lib/packing/cubic.hpp"

#include <string>

#include "lib/packing/close_packed.hpp"

namespace grainproof::packing {

Packing fcc_periodic(int n, int p, int q) {
  const std::string why = " (a sphere may not touch another one twice through the periodic boundary)";
  require_parameter(n >= 3, "n", n, "a periodic FCC needs at least 3 spheres a row" + why);
  require_parameter(p >= 2, "p", p, "a periodic FCC needs at least 2 row pairs" + why);
  require_parameter(q >= 1, "q", q, "a periodic FCC needs at least 1 ABC layer triple");
  Packing pk = close_packed_periodic("fcc", "ABC", n, p, q);
  pk.n = n, pk.p = p, pk.q = q;
  return pk;
}

Packing sc_periodic(int n, int p, int q) {
  const std::string why = "a periodic simple cubic packing needs at least 3 spheres along each axis";
  require_parameter(n >= 3, "n", n, why);
  require_parameter(p >= 3, "p", p, why);
  require_parameter(q >= 3, "q", q, why);
  Packing pk;
  pk.lattice = "sc";
  pk.boundary = BoundaryKind::periodic;
  pk.frame = cubic_frame();
  pk.box_units = {n, p, q};
  pk.origin_a = 0.5;
  pk.n = n, pk.p = p, pk.q = q;
  for (int k = 0; k < q; ++k)
    for (int j = 0; j < p; ++j)
      for (int i = 0; i < n; ++i) {
        pk.sites.push_back({i, j, k});
        pk.layer.push_back('S');
      }
  return pk;
}

}  // namespace grainproof::packing
