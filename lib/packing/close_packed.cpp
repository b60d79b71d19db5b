#include "lib/packing/close_packed.hpp"

#include <stdexcept>

namespace grainproof::packing {

void require_parameter(bool ok, const char* field, int value, const std::string& rule) {
  if (!ok) throw std::invalid_argument("packing." + std::string(field) + " = " + std::to_string(value) + ": " + rule);
}

Packing close_packed_periodic(const std::string& lattice, const std::string& stacking, int n, int p, int repeats) {
  Packing pk;
  pk.lattice = lattice;
  pk.boundary = BoundaryKind::periodic;
  pk.frame = close_packed_frame();
  const int layers = static_cast<int>(stacking.size()) * repeats;
  pk.box_units = {2 * n, 6 * p, layers};  // eqs. 127-129: n l, sqrt3 p l, 2 sqrt(2/3) q l
  pk.origin_a = 0.5;                      // eq. 120: the first sphere lies a/2 from the low faces
  pk.origin_delta = 0.0;
  pk.sites.reserve(static_cast<std::size_t>(n) * 2 * p * layers);
  for (int z = 0; z < layers; ++z) {
    const int m = z % static_cast<int>(stacking.size());
    for (int r = 0; r < 2 * p; ++r)
      for (int i = 0; i < n; ++i) {
        pk.sites.push_back({2 * i + (r + m) % 2, 3 * r + m, z});
        pk.layer.push_back(stacking[static_cast<std::size_t>(m)]);
      }
  }
  return pk;
}

Fraction site_distance2(const Packing& pk, std::size_t i, std::size_t j, const Int3& image) {
  Int3 d{};
  for (std::size_t k = 0; k < 3; ++k) d[k] = pk.sites[j][k] - pk.sites[i][k] + image[k] * pk.box_units[k];
  return pk.frame.norm2(d);
}

Packing open_packing(const LatticeFrame& frame, std::vector<Int3> sites) {
  Packing pk;
  pk.lattice = "free";
  pk.boundary = BoundaryKind::open;
  pk.frame = frame;
  pk.layer.assign(sites.size(), 'S');
  pk.sites = std::move(sites);
  pk.origin_a = 0.0;
  return pk;
}

}  // namespace grainproof::packing
