// Two-sphere head-on collision against the analytic linear spring-dashpot solution (eq. 117): contact
// time t_c = pi/omega, restitution e = exp(-eta0 t_c), omega = sqrt(k/m12 - eta0^2), eta0 = gamma0/(2 m12),
// in double, quad and mpfr50, with the order of the error in dt measured. Also the wall collision.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lib/dem/engine.hpp"
#include "lib/packing/packing.hpp"

namespace dem = grainproof::dem;
namespace math = grainproof::math;
namespace gp = grainproof::packing;

namespace {

struct Measured {
  double contact_time, restitution;
};

dem::SystemSpec pair_spec(double dashpot) {
  dem::SystemSpec s;
  // Two spheres on sites 0 and 1 of a cubic frame with l = 2a: they touch at t = 0 (overlap exactly 0).
  s.packing = gp::open_packing(gp::cubic_frame(), {{0, 0, 0}, {1, 0, 0}});
  s.radius = 1e-3;
  s.overlap = 0.0;
  s.material = {2000.0, 1e5, dashpot, 0.0};
  s.initial_velocity = {{0.05, 0, 0}, {-0.05, 0, 0}};  // approach at 0.1 m/s
  return s;
}

// Runs the collision with dt = t_c / steps_per_contact. The end of contact lies between the last step
// with overlap >= 0 (state n) and the next; there the discrete trajectory is continued by its own
// Taylor quadratic (delta_n, delta'_n and delta''_n = 2 (delta_{n+1} - delta_n - dt delta'_n)/dt^2,
// which is exactly what the drift used), so the measurement adds O(dt^3) to the integrator's error.
template <class T>
Measured collide(double dashpot, int steps_per_contact) {
  auto spec = pair_spec(dashpot);
  spec.dt = math::to_double(dem::Engine<T>::contact_time(spec)) / steps_per_contact;
  dem::Engine<T> e(spec);
  const T h = e.dt();
  auto overlap = [&]() -> T {  // -> T: an mpfr expression template must not outlive its operands
    return e.displacement(0)[0] - e.displacement(1)[0];
  };  // 2a - |x1 - x0|
  auto rate = [&]() -> T { return e.velocity(0)[0] - e.velocity(1)[0]; };
  const T v0 = rate();
  T dn = overlap(), vn = rate(), tn = e.time();
  for (int guard = 0; guard < 10 * steps_per_contact; ++guard) {
    e.step();
    const T d1 = overlap();
    if (d1 < T(0)) {
      using std::sqrt;
      const T acc = T(2) * (d1 - dn - h * vn) / (h * h);
      // root of dn + vn tau + acc tau^2 / 2 in (0, h]: the one continuing from dn >= 0 with vn < 0
      const T disc = vn * vn - T(2) * acc * dn;
      const T tau = (T(2) * dn) / (-vn + sqrt(disc));
      return {math::to_double(tn + tau), math::to_double(-(vn + acc * tau) / v0)};
    }
    dn = d1;
    vn = rate();
    tn = e.time();
  }
  ADD_FAILURE() << "no separation";
  return {0, 0};
}

Measured analytic(double dashpot) {
  const auto s = pair_spec(dashpot);
  const double m = s.material.density * 4.0 / 3.0 * M_PI * std::pow(s.radius, 3), m12 = m / 2;  // eq. 118
  const double eta0 = dashpot / (2 * m12);
  const double omega = std::sqrt(s.material.stiffness / m12 - eta0 * eta0);  // eq. 117
  return {M_PI / omega, std::exp(-eta0 * M_PI / omega)};
}

template <class T>
void check_second_order(double dashpot) {
  const Measured ex = analytic(dashpot);
  std::vector<double> et, ee;
  for (int n : {25, 50, 100, 200}) {
    const Measured m = collide<T>(dashpot, n);
    et.push_back(std::abs(m.contact_time - ex.contact_time) / ex.contact_time);
    ee.push_back(std::abs(m.restitution - ex.restitution));
  }
  for (std::size_t i = 0; i + 1 < et.size(); ++i) {
    // Second order: halving dt divides the error by 4 (log2 ratio 2); 0.25 covers the O(dt^3) terms.
    EXPECT_NEAR(std::log2(et[i] / et[i + 1]), 2.0, 0.25) << "contact time, refinement " << i;
    if (dashpot > 0) {
      EXPECT_NEAR(std::log2(ee[i] / ee[i + 1]), 2.0, 0.25) << "restitution, refinement " << i;
    }
  }
  // At 50 steps a collision (dt = t_c/50, the thesis' choice) the errors are of order (omega dt)^2 / 2 =
  // (pi/50)^2 / 2 = 2e-3 (the leading term of the scheme's phase and amplitude error).
  const double bound = std::pow(M_PI / 50, 2) / 2;
  EXPECT_LT(et[1], bound);
  EXPECT_LT(ee[1], bound);
}

}  // namespace

TEST(DemCollision, DampedContactTimeAndRestitutionAreSecondOrderInDouble) { check_second_order<double>(4e-2); }
TEST(DemCollision, DampedContactTimeAndRestitutionAreSecondOrderInQuad) { check_second_order<math::quad>(4e-2); }
TEST(DemCollision, DampedContactTimeAndRestitutionAreSecondOrderInMpfr50) { check_second_order<math::mpfr50>(4e-2); }
TEST(DemCollision, UndampedCollisionIsElastic) {
  check_second_order<double>(0.0);
  EXPECT_NEAR(collide<double>(0.0, 200).restitution, 1.0, std::pow(M_PI / 200, 2));  // (omega dt)^2/2-level error
}

// The three precisions integrate the same discrete map: they agree to the round-off of double.
TEST(DemCollision, PrecisionsAgreeToDoubleRoundOff) {
  const Measured d = collide<double>(4e-2, 50), q = collide<math::quad>(4e-2, 50), m = collide<math::mpfr50>(4e-2, 50);
  EXPECT_NEAR(d.restitution, q.restitution, 1e-12);  // 50 steps of double round-off, amplified < 1e3
  EXPECT_NEAR(q.restitution, m.restitution, 1e-28);  // the same in quad
  EXPECT_NEAR(d.contact_time / q.contact_time, 1.0, 1e-12);
}

// A sphere hits a wall: contact time pi/omega with m12 = m (the wall does not move), restitution
// exp(-eta0 t_c) with eta0 = gamma0/(2m), and the force on the wall is minus the force on the sphere.
TEST(DemCollision, WallCollisionAndWallForce) {
  dem::SystemSpec s;
  s.packing = gp::open_packing(gp::cubic_frame(), {{0, 0, 0}});
  s.packing.boundary = gp::BoundaryKind::walls;
  // Walls a - delta = a beyond site coordinates: the x- wall touches the sphere, the others are 10 l away.
  s.packing.walls = {gp::Wall{0, -1, 0},  gp::Wall{0, +1, 10},  gp::Wall{1, -1, -10},
                     gp::Wall{1, +1, 10}, gp::Wall{2, -1, -10}, gp::Wall{2, +1, 10}};
  s.radius = 1e-3;
  s.overlap = 0.0;
  s.material = {2000.0, 1e5, 4e-2, 0.0};
  s.initial_velocity = {{-0.1, 0, 0}};
  const double m = s.material.density * 4.0 / 3.0 * M_PI * 1e-9;
  const double eta0 = 4e-2 / (2 * m), omega = std::sqrt(1e5 / m - eta0 * eta0);
  const double tc = M_PI / omega, e_exact = std::exp(-eta0 * tc);
  s.dt = tc / 400;
  dem::Engine<double> e(s);
  double peak = 0;
  while (e.time() < 2 * tc) {
    e.step();
    const auto fw = e.wall_forces();
    peak = std::max(peak, -fw[0][0]);  // the sphere pushes the x- wall towards -x
    // Newton's third law between the sphere and the wall (only wall 0 is touched).
    for (std::size_t w = 1; w < 6; ++w) EXPECT_EQ(fw[w][0], 0.0);
  }
  // After contact the sphere flies off at e v0: velocity Verlet with the separation inside a step
  // errs by O(dt) in the final velocity (the dashpot force jumps there), 400 steps: < 1e-2.
  EXPECT_NEAR(e.velocity(0)[0] / 0.1, e_exact, 1e-2);
  // The peak force is below k v0 / omega (undamped peak) and above e times it.
  EXPECT_LT(peak, 1e5 * 0.1 / std::sqrt(1e5 / m));
  EXPECT_GT(peak, e_exact * 1e5 * 0.1 / std::sqrt(1e5 / m));
}
