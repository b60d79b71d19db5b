// Static FCC and simple cubic packings against their own exact energy densities, and the periodic box
// under compression (eq. 119, with and without remap) against overlaps from absolute positions in quad.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/dem/engine.hpp"
#include "lib/packing/cubic.hpp"
#include "lib/packing/hcp.hpp"
#include "tests/fixtures/dem.hpp"

namespace dem = grainproof::dem;
namespace math = grainproof::math;
namespace gp = grainproof::packing;
using grainproof::testing::table15_spec;

namespace {

// A static crystal with z contacts a sphere, each of overlap delta, and volume v_s per sphere has the
// energy density (z/2) (k delta^2 / 2) / v_s (each contact shared by two spheres).
//   FCC: z = 12; the cubic cell of edge sqrt2 l holds 4 spheres, v_s = (sqrt2 l)^3 / 4 = l^3 / sqrt2,
//        so w = 3 sqrt2 k delta^2 / l^3 (the HCP value of eq. 114: same z, same v_s).
//   SC : z = 6; v_s = l^3, so w = 3 k delta^2 / (2 l^3).
template <class T>
T fcc_density(const dem::SystemSpec& s) {
  using std::sqrt;
  const T d(s.overlap), k(s.material.stiffness), l = T(2) * T(s.radius) - d;
  const T vs = l * l * l / sqrt(T(2));
  return T(12) / T(2) * (k * d * d / T(2)) / vs;
}
template <class T>
T sc_density(const dem::SystemSpec& s) {
  const T d(s.overlap), k(s.material.stiffness), l = T(2) * T(s.radius) - d;
  return T(6) / T(2) * (k * d * d / T(2)) / (l * l * l);
}

template <class T>
T rel(const T& a, const T& b) {
  using std::abs;
  return abs(a - b) / abs(b);
}

template <class T>
void check_static(const dem::SystemSpec& spec, int z, T (*density)(const dem::SystemSpec&), const T& tol) {
  dem::Engine<T> e(spec);
  const std::size_t N = e.size();
  EXPECT_EQ(e.contact_count(), N * std::size_t(z) / 2);  // exact: every lattice contact and no other
  // Volume per sphere from the box: an independent check of v_s used in the density.
  e.advance(200);
  EXPECT_LT(rel(e.potential_energy() / e.volume(), density(spec)), tol);
  // At rest: forces cancel to round-off, so the kinetic energy stays at round-off of k delta^2.
  EXPECT_LT(math::to_double(e.kinetic_energy()), 1e-20 * math::to_double(spec.material.stiffness * spec.overlap * spec.overlap));
}

}  // namespace

// double: ~ 6N terms summed with compensation, the volume and the density a few roundings each -> far
// below the 1e-12 the issue asks; quad (eps 1.9e-34) -> 1e-25 asked, 1e-30 checked as what it achieves.
TEST(DemLattices, StaticFccEnergyDensityIsExact) {
  const auto spec = table15_spec(gp::fcc_periodic(3, 2, 1));  // N = 36
  check_static<double>(spec, 12, fcc_density<double>, 1e-12);
  check_static<math::quad>(spec, 12, fcc_density<math::quad>, math::quad(1e-30));
  const auto big = table15_spec(gp::fcc_periodic(4, 2, 2));  // N = 96
  check_static<double>(big, 12, fcc_density<double>, 1e-12);
}

TEST(DemLattices, StaticSimpleCubicEnergyDensityIsExact) {
  const auto spec = table15_spec(gp::sc_periodic(3, 4, 5));  // N = 60
  check_static<double>(spec, 6, sc_density<double>, 1e-12);
  check_static<math::quad>(spec, 6, sc_density<math::quad>, math::quad(1e-30));
}

// The FCC and SC densities differ from each other and the SC one from eq. 114: a wrong coordination or
// cell volume in the generators could not pass both tests above.
TEST(DemLattices, DensitiesAreDistinct) {
  const auto spec = table15_spec(gp::sc_periodic(3, 3, 3));
  EXPECT_GT(rel(fcc_density<double>(spec), sc_density<double>(spec)), 1.0);
}

// A periodic HCP compressed along x (eq. 119 on x+): the engine moves the image of a pair with the box
// through its pair-kind table; compare every overlap with 2a - |x_j - x_i| from the wrapped absolute
// positions and the current box in quad, whose cancellation error eps_q l / delta ~ 4e-31 is negligible.
// Random displacements make every pair different. Both with remap (affine) and without.
TEST(DemLattices, CompressedPeriodicOverlapsMatchAbsolutePositionsInQuad) {
  for (bool remap : {true, false}) {
    SCOPED_TRACE(remap ? "remap" : "no remap");
    auto spec = table15_spec(gp::hcp_periodic(3, 2, 2));
    spec.remap = remap;
    spec.initial_velocity = grainproof::testing::random_vectors(48, 1e-4, 7);
    const double dt = math::to_double(dem::Engine<double>::contact_time(spec) / 50);
    spec.loads.push_back({0, +1, 2e-6, 400 * dt, 0.0});  // 2e-6 m over 200 steps: overlaps change by ~delta
    dem::Engine<math::quad> e(spec);
    e.advance(150);
    const auto hi = e.box_high();
    const math::quad L0 =
        math::quad(spec.packing.box_units[0]) * math::quad(e.branch()) *
        boost::multiprecision::sqrt(math::quad(spec.packing.frame.unit_sq[0].num) / math::quad(spec.packing.frame.unit_sq[0].den));
    EXPECT_LT(hi[0], L0 - math::quad(1e-7));  // the box was compressed (by ~ 2e-6 sin^2(150/400 pi))
    std::size_t checked = 0;
    math::quad worst = 0;
    for (const auto& c : e.contacts()) {
      const auto xi = e.wrapped_position(c.i), xj = e.wrapped_position(static_cast<std::size_t>(c.j));
      math::quad r2 = 0;
      for (std::size_t k = 0; k < 3; ++k) {
        math::quad dk = xj[k] - xi[k];
        dk -= boost::multiprecision::round(dk / hi[k]) * hi[k];
        r2 += dk * dk;
      }
      const math::quad naive = math::quad(2) * e.radius() - boost::multiprecision::sqrt(r2);
      worst = std::max(worst, rel(c.overlap, naive));
      ++checked;
    }
    EXPECT_GT(checked, 200u);  // 48 spheres x 12 / 2 = 288 lattice contacts, most still closed
    // quad: cancellation eps_q l / delta ~ 4e-31 relative, the engine's own overlap a few eps_q
    EXPECT_LT(worst, math::quad(1e-28));
  }
}
