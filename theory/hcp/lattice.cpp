#include "theory/hcp/lattice.hpp"

#include <algorithm>
#include <stdexcept>

namespace grainproof::theory {

namespace {
const Q23& sqrt_two_thirds() {
  static const Q23 v = sqrt_exact(Q23::rational(2, 3));  // sqrt(6)/3
  return v;
}

// Quadrant-free exact azimuth order: counter-clockwise from +x, for vectors in the x-y plane.
int half_plane(const V3& v) { return (v[1].sign() > 0 || (v[1].sign() == 0 && v[0].sign() > 0)) ? 0 : 1; }
bool ccw_before(const V3& a, const V3& b) {
  const int ha = half_plane(a), hb = half_plane(b);
  if (ha != hb) return ha < hb;
  return (a[0] * b[1] - a[1] * b[0]).sign() > 0;
}
}  // namespace

V3 hcp_a1() { return {Q23(1), Q23(0), Q23(0)}; }
V3 hcp_a2() { return {Q23::rational(1, 2), Q23::sqrt3() / Q23(2), Q23(0)}; }
V3 hcp_c() { return {Q23(0), Q23(0), Q23(2) * sqrt_two_thirds()}; }
V3 hcp_b_offset() { return {Q23::rational(1, 2), Q23(1) / (Q23(2) * Q23::sqrt3()), sqrt_two_thirds()}; }

std::vector<LatticeSite> hcp_patch(int ni, int nj, int nk) {
  std::vector<LatticeSite> sites;
  const V3 a1 = hcp_a1(), a2 = hcp_a2(), c = hcp_c(), b = hcp_b_offset();
  for (int k = -nk; k <= nk; ++k)
    for (int j = -nj; j <= nj; ++j)
      for (int i = -ni; i <= ni; ++i) {
        const V3 p = a1 * Q23(i) + a2 * Q23(j) + c * Q23(k);
        sites.push_back({p, Layer::A});
        sites.push_back({p + b, Layer::B});
      }
  return sites;
}

std::vector<V3> nearest_neighbour_offsets(const std::vector<LatticeSite>& sites, const V3& center) {
  std::vector<V3> out;
  for (const auto& s : sites) {
    const V3 d = s.position - center;
    if (math::norm2(d) == Q23(1)) out.push_back(d);
  }
  return out;
}

std::array<V3, 16> thesis_spheres(Layer layer) {
  // A patch large enough to hold every neighbour of the central A site and of the B site above it.
  const auto sites = hcp_patch(2, 2, 1);
  const V3 center = layer == Layer::A ? V3{} : hcp_b_offset();
  auto nb = nearest_neighbour_offsets(sites, center);
  if (nb.size() != 12) throw std::logic_error("thesis_spheres: expected 12 neighbours");
  std::vector<V3> plane, up, down;
  for (const auto& v : nb) (v[2].sign() == 0 ? plane : v[2].sign() > 0 ? up : down).push_back(v);
  std::sort(plane.begin(), plane.end(), ccw_before);
  // 8, 9, 10: x > 0, x < 0, x = 0 (eq. 66 / 67)
  auto order_triple = [](std::vector<V3>& t) {
    auto rank = [](const V3& v) { return v[0].sign() > 0 ? 0 : v[0].sign() < 0 ? 1 : 2; };
    std::sort(t.begin(), t.end(), [&](const V3& a, const V3& b) { return rank(a) < rank(b); });
  };
  order_triple(up);
  order_triple(down);
  if (plane.size() != 6 || up.size() != 3 || down.size() != 3) throw std::logic_error("thesis_spheres: bad shells");
  std::array<V3, 16> s{};
  s[1] = V3{};
  for (int i = 0; i < 6; ++i) s[2 + i] = plane[static_cast<std::size_t>(i)];
  for (int i = 0; i < 3; ++i) s[8 + i] = up[static_cast<std::size_t>(i)];
  for (int i = 0; i < 3; ++i) s[11 + i] = down[static_cast<std::size_t>(i)];
  s[14] = s[10] + hcp_a1();
  s[15] = s[13] + hcp_a1();
  return s;
}

}  // namespace grainproof::theory
