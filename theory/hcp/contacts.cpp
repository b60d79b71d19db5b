#include "theory/hcp/contacts.hpp"

namespace grainproof::theory {

const std::array<std::string, 12>& contact_labels() {
  static const std::array<std::string, 12> labels{"1-2", "1-3", "1-4", "1-5", "1-6", "1-7", "1-8", "1-9", "1-10", "1-11", "1-12", "1-13"};
  return labels;
}

// eqs. (62)-(67): the unit normals from the sphere to its 12 neighbours, from the lattice
std::array<V3, 12> contact_normals(Layer layer) {
  const auto s = thesis_spheres(layer);
  std::array<V3, 12> n;
  for (std::size_t c = 0; c < 12; ++c) {
    const V3 branch = s[c + 2] - s[1];                // eq. (59) l = p_2 - p_1
    n[c] = branch / sqrt_exact(math::norm2(branch));  // eq. (61) n = l / |l|
  }
  return n;
}

}  // namespace grainproof::theory
