#include "theory/lattice2d/counts2d.hpp"

#include <stdexcept>
#include <string>

namespace grainproof::theory::lattice2d {

namespace {
std::string describe(Lattice lattice, PackingSize s) {
  return std::string(name(lattice)) + " packing n=" + std::to_string(s.n) + ", p=" + std::to_string(s.p);
}

// The row spacing h (units l): sqrt3/2 (hex2d) or 1 (square2d).
Q23 row_spacing(Lattice lattice) { return primitive_a2(lattice).y; }

// a > 0, delta >= 0, and the second shell of the lattice (distance sqrt3 l for hex2d, sqrt2 l for square2d) does
// not touch: d2 (2a - delta) > 2a, so that the contacts are exactly the nearest neighbours at l.
void check_radius_overlap(Lattice lattice, const mpq_class& a, const mpq_class& delta) {
  if (sgn(a) <= 0 || sgn(delta) < 0)
    throw std::invalid_argument(std::string(name(lattice)) + ": radius " + a.get_str() + " and overlap " + delta.get_str() +
                                ": the radius must be positive and the overlap non-negative");
  const Q23 d2 = lattice == Lattice::hex2d ? Q23::sqrt3() : Q23::sqrt2();
  if (!(d2 * Q23(mpq_class(2 * a - delta)) > Q23(mpq_class(2 * a))))
    throw std::invalid_argument(std::string(name(lattice)) + ": overlap " + delta.get_str() + " for radius " + a.get_str() +
                                " makes the second neighbours (" + d2.str() + " l) touch: the contacts would not be the lattice's");
}

void finish(Packing& out, const mpq_class& a) {
  out.area = out.box[0] * out.box[1];
  out.area_fraction = {Q23(mpq_class(mpq_class(static_cast<long>(out.disks)) * a * a)) / out.area};
  long long contacts = out.pair_contacts;
  for (const long long w : out.wall_contacts) contacts += w;
  out.energy_density_coefficient = Q23(mpq_class(static_cast<long>(contacts), 2)) / out.area;
}
}  // namespace

Packing periodic_packing(Lattice lattice, PackingSize s, const mpq_class& a, const mpq_class& delta) {
  const bool hex = lattice == Lattice::hex2d;
  if (s.n < 3 || (hex ? (s.p < 4 || s.p % 2 != 0) : s.p < 3))
    throw std::invalid_argument(
        describe(lattice, s) +
        (hex ? ": a periodic hex2d packing needs n >= 3 and an even p >= 4" : ": a periodic square2d packing needs n >= 3 and p >= 3") +
        " (a smaller box makes a disk touch the same neighbour twice through the boundary; an odd p "
        "does not close the shifted rows)");
  check_radius_overlap(lattice, a, delta);
  Packing out;
  out.lattice = lattice;
  out.size = s;
  out.periodic = true;
  out.disks = static_cast<long long>(s.n) * s.p;
  out.pair_contacts = out.disks * static_cast<long long>(coordination_number(lattice)) / 2;
  out.wall_contacts = {0, 0, 0, 0};
  const Q23 l(mpq_class(2 * a - delta));
  out.box = {l * Q23(s.n), row_spacing(lattice) * l * Q23(s.p)};
  finish(out, a);
  return out;
}

Packing wall_packing(Lattice lattice, PackingSize s, const mpq_class& a, const mpq_class& delta) {
  if (s.n < 1 || s.p < 1) throw std::invalid_argument(describe(lattice, s) + ": a wall packing needs n >= 1 and p >= 1");
  check_radius_overlap(lattice, a, delta);
  const bool hex = lattice == Lattice::hex2d;
  const long long n = s.n, p = s.p;
  Packing out;
  out.lattice = lattice;
  out.size = s;
  out.periodic = false;
  out.disks = n * p;
  if (hex) {
    // Within a row n - 1; between a row and the next (shifted by l/2) 2n - 1: the shifted disk i touches i and i + 1.
    out.pair_contacts = p * (n - 1) + (p - 1) * (2 * n - 1);
    // x-: the unshifted rows 0, 2, ... (their first disk at x = 0); x+: the shifted rows 1, 3, ... (last disk at
    // (n - 1/2) l); with a single row that row touches both. y-: row 0, y+: row p - 1.
    out.wall_contacts = p == 1 ? std::array<long long, 4>{1, 1, n, n} : std::array<long long, 4>{(p + 1) / 2, p / 2, n, n};
  } else {
    out.pair_contacts = p * (n - 1) + n * (p - 1);
    out.wall_contacts = {p, p, n, n};
  }
  const Q23 l(mpq_class(2 * a - delta)), gap(mpq_class(2 * a - 2 * delta));
  const Q23 row_extent = hex && p >= 2 ? Q23(s.n) - Q23::rational(1, 2) : Q23(s.n - 1);
  out.box = {l * row_extent + gap, row_spacing(lattice) * l * Q23(s.p - 1) + gap};
  finish(out, a);
  return out;
}

exact::PiTimes lattice_area_fraction(Lattice lattice, const mpq_class& a, const mpq_class& delta) {
  check_radius_overlap(lattice, a, delta);
  const mpq_class l = 2 * a - delta;
  return {Q23(mpq_class(a * a / (l * l))) / cell_area(lattice)};
}

}  // namespace grainproof::theory::lattice2d
