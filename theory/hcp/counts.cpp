#include "theory/hcp/counts.hpp"

#include <stdexcept>
#include <string>

namespace grainproof::theory {

namespace {
void check_size(PackingSize s, int min_n, int min_p, int min_q, const char* rule) {
  if (s.n < min_n || s.p < min_p || s.q < min_q)
    throw std::invalid_argument("packing n=" + std::to_string(s.n) + ", p=" + std::to_string(s.p) + ", q=" + std::to_string(s.q) +
                                " is below the minimum: " + rule);
}

PiTimes fraction(long long N, const mpq_class& a, const Q23& volume) {
  return {Q23(mpq_class(mpq_class(static_cast<long>(N)) * mpq_class(4, 3) * a * a * a)) / volume};
}
}  // namespace

// eq. (141)
long long wall_sphere_count(PackingSize s) { return (4LL * s.n * s.p - 2LL * s.p - s.n) * s.q; }

// eq. (130)
long long periodic_sphere_count(PackingSize s) { return 4LL * s.n * s.p * s.q; }

PackingVolume wall_packing(PackingSize s, const mpq_class& a, const mpq_class& delta) {
  check_size(s, 2, 1, 1, "a wall packing needs n >= 2, p >= 1, q >= 1");
  PackingVolume v;
  v.size = s;
  v.spheres = wall_sphere_count(s);
  const Q23 l(mpq_class(2 * a - delta)), gap(mpq_class(2 * a - 2 * delta));
  const Q23 row = Q23::sqrt3() / Q23(2) * l;           // row spacing (1/2) sqrt3 l
  const Q23 layer = hcp_b_offset()[2] * l;             // layer spacing sqrt(2/3) l
  v.box = {l * Q23(s.n - 1) + gap,                     // eq. (138)
           row * Q23(2 * (s.p - 1)) + row + gap,       // eq. (139)
           layer * Q23(2 * (s.q - 1)) + layer + gap};  // eq. (140)
  v.volume = v.box[0] * v.box[1] * v.box[2];
  v.volume_fraction = fraction(v.spheres, a, v.volume);
  return v;
}

PackingVolume periodic_packing(PackingSize s, const mpq_class& a, const mpq_class& delta) {
  check_size(s, 3, 2, 2,
             "3 spheres a row, 2 row pairs, 2 layer pairs (sec. 4.2.1: a sphere may not touch another twice "
             "through the boundary)");
  PackingVolume v;
  v.size = s;
  v.spheres = periodic_sphere_count(s);
  const Q23 l(mpq_class(2 * a - delta));
  v.box = {l * Q23(s.n),                                // eq. (127)
           Q23::sqrt3() * l * Q23(s.p),                 // eq. (128): (1/2) sqrt3 l per row, 2p rows
           Q23(2) * hcp_b_offset()[2] * l * Q23(s.q)};  // eq. (129)
  v.volume = v.box[0] * v.box[1] * v.box[2];
  v.volume_fraction = fraction(v.spheres, a, v.volume);
  return v;
}

PiTimes wall_volume_fraction_limit(const mpq_class& a, const mpq_class& delta) {
  // N ~ 4 n p q and the box ~ (l n)(sqrt3 l p)(2 sqrt(2/3) l q) = 2 sqrt2 l^3 n p q.
  const mpq_class l = 2 * a - delta;
  return {Q23(mpq_class(4 * mpq_class(4, 3) * a * a * a / (2 * l * l * l))) / Q23::sqrt2()};
}

// eq. (142): least squares of eta N against N
LineFit fit_eta_times_n(const std::vector<PackingVolume>& packings) {
  if (packings.size() < 2) throw std::invalid_argument("fit_eta_times_n: need at least 2 packings");
  // Ordinary least squares, exact: y_i = eta_i N_i = pi * c_i.
  mpq_class sn = 0, snn = 0;
  Q23 sy(0), sny(0);
  const mpq_class m(static_cast<long>(packings.size()));
  for (const auto& p : packings) {
    const mpq_class N(static_cast<long>(p.spheres));
    const Q23 y = p.volume_fraction.coefficient * Q23(N);
    sn += N;
    snn += N * N;
    sy += y;
    sny += Q23(N) * y;
  }
  const Q23 denom(mpq_class(m * snn - sn * sn));
  LineFit f;
  f.slope = {(Q23(m) * sny - Q23(sn) * sy) / denom};
  f.intercept = {(sy - f.slope.coefficient * Q23(sn)) / Q23(m)};
  Q23 ss_res(0), ss_tot(0);
  const Q23 mean = sy / Q23(m);
  for (const auto& p : packings) {
    const mpq_class N(static_cast<long>(p.spheres));
    const Q23 y = p.volume_fraction.coefficient * Q23(N);
    const Q23 r = y - f.slope.coefficient * Q23(N) - f.intercept.coefficient;
    ss_res += r * r;
    ss_tot += (y - mean) * (y - mean);
  }
  f.r_squared = (Q23(1) - ss_res / ss_tot).to_double();  // pi^2 cancels in the ratio
  return f;
}

}  // namespace grainproof::theory
