#include "lib/packing/lattice_frame.hpp"

#include <numeric>
#include <stdexcept>

namespace grainproof::packing {

Fraction LatticeFrame::norm2(const Int3& d) const {
  std::int64_t den = 1;
  for (const auto& r : unit_sq) den = std::lcm(den, r.den);
  std::int64_t num = 0;
  for (std::size_t k = 0; k < 3; ++k) num += unit_sq[k].num * (den / unit_sq[k].den) * d[k] * d[k];
  const std::int64_t g = std::gcd(num, den);
  return {num / g, den / g};
}

exact::Q23 LatticeFrame::unit(int axis) const {
  const auto& r = unit_sq.at(static_cast<std::size_t>(axis));
  return exact::sqrt_exact(exact::Q23::rational(r.num, r.den));
}

math::Vec3<exact::Q23> LatticeFrame::exact_position(const Int3& d) const {
  return {unit(0) * exact::Q23(static_cast<long>(d[0])), unit(1) * exact::Q23(static_cast<long>(d[1])),
          unit(2) * exact::Q23(static_cast<long>(d[2]))};
}

LatticeFrame close_packed_frame() { return {"close-packed", {Fraction{1, 4}, Fraction{1, 12}, Fraction{2, 3}}}; }
LatticeFrame cubic_frame() { return {"cubic", {Fraction{1, 1}, Fraction{1, 1}, Fraction{1, 1}}}; }

}  // namespace grainproof::packing
