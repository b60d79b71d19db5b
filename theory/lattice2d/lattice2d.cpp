#include "theory/lattice2d/lattice2d.hpp"

#include <algorithm>
#include <stdexcept>

namespace grainproof::theory::lattice2d {

M2 outer(const V2& a, const V2& b) {
  M2 o;
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 2; ++j) o(i, j) = a[i] * b[j];
  return o;
}

V2 operator*(const M2& m, const V2& v) { return {m(0, 0) * v.x + m(0, 1) * v.y, m(1, 0) * v.x + m(1, 1) * v.y}; }

std::string_view name(Lattice lattice) { return lattice == Lattice::hex2d ? "hex2d" : "square2d"; }

Lattice parse_lattice(std::string_view text) {
  for (const Lattice l : all_lattices)
    if (text == name(l)) return l;
  throw std::invalid_argument("2D lattice '" + std::string(text) + "': not a 2D lattice (hex2d or square2d)");
}

V2 primitive_a1(Lattice) { return {Q23(1), Q23(0)}; }

V2 primitive_a2(Lattice lattice) {
  if (lattice == Lattice::hex2d) return {Q23::rational(1, 2), Q23::sqrt3() / Q23(2)};
  return {Q23(0), Q23(1)};
}

Q23 cell_area(Lattice lattice) { return abs(cross(primitive_a1(lattice), primitive_a2(lattice))); }

std::vector<V2> patch(Lattice lattice, int extent) {
  std::vector<V2> out;
  const V2 a1 = primitive_a1(lattice), a2 = primitive_a2(lattice);
  for (int i = -extent; i <= extent; ++i)
    for (int j = -extent; j <= extent; ++j) out.push_back(a1 * Q23(i) + a2 * Q23(j));
  return out;
}

namespace {
// Counter-clockwise order from +x, exact: the upper half-plane (angle in [0, pi)) first, then by cross product.
bool ccw_less(const V2& a, const V2& b) {
  const bool ua = is_own_contact(a), ub = is_own_contact(b);
  if (ua != ub) return ua;
  return cross(a, b).sign() > 0;
}
}  // namespace

bool is_own_contact(const V2& v) { return v.y.sign() > 0 || (v.y.sign() == 0 && v.x.sign() > 0); }

std::vector<V2> contact_neighbours(Lattice lattice) {
  // Extent 2 holds every site within distance sqrt3 of the origin for both lattices (a site with |j| >= 3 lies at
  // least 3 row spacings away, one with |i| >= 3 and |j| <= 2 at least 2), so the nearest shell is complete.
  std::vector<V2> near;
  Q23 nearest(-1);
  for (const V2& s : patch(lattice, 2)) {
    if (s == V2{Q23(0), Q23(0)}) continue;
    const Q23 d2 = norm2(s);
    if (nearest.sign() < 0 || d2 < nearest) nearest = d2, near.clear();
    if (d2 == nearest) near.push_back(s);
  }
  if (nearest != Q23(1)) throw std::logic_error("contact_neighbours: the nearest distance of the lattice is not l");
  std::sort(near.begin(), near.end(), ccw_less);
  return near;
}

std::vector<std::string> contact_labels(Lattice lattice) {
  std::vector<std::string> out;
  for (std::size_t c = 0; c < contact_neighbours(lattice).size(); ++c) out.push_back("1-" + std::to_string(c + 2));
  return out;
}

std::vector<V2> contact_normals(Lattice lattice) {
  std::vector<V2> n;
  for (const V2& branch : contact_neighbours(lattice)) n.push_back(branch / sqrt_exact(norm2(branch)));  // eq. (61)
  return n;
}

std::size_t coordination_number(Lattice lattice) { return contact_neighbours(lattice).size(); }

M2 fabric_sum(Lattice lattice) {
  M2 F;
  for (const V2& n : contact_normals(lattice)) F += outer(n, n);
  return F;
}

M2 fabric_tensor(Lattice lattice) { return fabric_sum(lattice) * (Q23(1) / Q23(static_cast<long>(coordination_number(lattice)))); }

Voigt3 fabric_of_contact(const V2& n) {  // eq. (78) in 2D
  Voigt3 F;
  for (std::size_t I = 0; I < 3; ++I)
    for (std::size_t J = 0; J < 3; ++J) {
      const auto [i, j] = voigt2_pairs[I];
      const auto [k, l] = voigt2_pairs[J];
      F(I, J) = n[i] * n[j] * n[k] * n[l];
    }
  return F;
}

Voigt3 fabric_voigt(Lattice lattice) {  // eq. (79) in 2D
  Voigt3 F;
  for (const V2& n : contact_normals(lattice)) F += fabric_of_contact(n);
  return F;
}

M2 unit_voigt_strain(std::size_t I) {
  M2 e;
  if (I < 2) {
    e(I, I) = Q23(1);
  } else {
    e(0, 1) = e(1, 0) = Q23::rational(1, 2);
  }
  return e;
}

}  // namespace grainproof::theory::lattice2d
