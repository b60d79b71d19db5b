#include "theory/hcp/cell.hpp"

#include <stdexcept>

#include "lib/math/vec.hpp"

namespace grainproof::theory {

UnitCell hcp_unit_cell() {
  UnitCell c;
  const Q23 half(Q23::rational(1, 2));
  const Q23 tan30 = Q23(1) / Q23::sqrt3();
  c.triangle_height = tan30 * half;                   // eq. (84)
  c.triangle_area = half * half * c.triangle_height;  // eq. (85): (1/2) (l/2) b
  c.hexagon_area = Q23(12) * c.triangle_area;         // eq. (86)
  c.prism_height = Q23(2) * hcp_b_offset()[2];        // eq. (87): 2 sqrt(2/3) l
  c.volume = c.hexagon_area * c.prism_height;         // eq. (88)
  c.lattice_volume = exact::abs(math::dot(math::cross(hcp_a1(), hcp_a2()), hcp_c()));
  const Q23 one_sphere = Q23::rational(4, 3) * half * half * half;  // (4/3) (l/2)^3, times pi
  c.sphere_volume = {Q23(2) * one_sphere};                          // eq. (89)
  c.volume_fraction = {c.sphere_volume.coefficient / c.volume};     // eq. (90)
  return c;
}

OverlapFraction hcp_overlap_fraction(const mpq_class& a, const mpq_class& delta) {
  if (sgn(a) <= 0) throw std::invalid_argument("radius must be > 0, got " + a.get_str());
  if (sgn(delta) < 0 || delta >= a)
    throw std::invalid_argument("overlap must satisfy 0 <= delta < a (thesis sec. 4.2), got " + delta.get_str());
  OverlapFraction f;
  f.radius = a;
  f.overlap = delta;
  f.branch = 2 * a - delta;
  const mpq_class h = delta / 2;
  const mpq_class cap = h * h * (3 * a - h) / 3;  // spherical cap, times pi
  f.lens_volume = {Q23(mpq_class(2 * cap))};
  const Q23 box = Q23(mpq_class(f.branch * f.branch * f.branch)) * Q23::sqrt2();  // 2 spheres per sqrt2 l^3
  const mpq_class spheres = 2 * mpq_class(4, 3) * a * a * a;                      // times pi
  const mpq_class contacts = 12;                                                  // 6 per sphere
  f.sphere_volume_over_box = {Q23(spheres) / box};
  f.solid_fraction_lens_corrected = {Q23(mpq_class(spheres - contacts * 2 * cap)) / box};
  return f;
}

}  // namespace grainproof::theory
