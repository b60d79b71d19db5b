#include "lib/sim/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace grainproof::sim {

// The parser refuses phases beyond 2^53 steps (lib/io/scene.cpp); this guards the library callers the same way, so
// that an overflowing count can never become 0 or negative steps.
std::int64_t steps_for(double seconds, double dt) {
  const double steps = seconds / dt;
  if (!(std::fabs(steps) <= 9007199254740992.0))  // 2^53, also false for NaN
    throw std::invalid_argument(
        fmt::format("{:.17g} s / dt = {:.17g} s = {:.6g} steps: a phase must be at most 2^53 steps", seconds, dt, steps));
  return std::llround(steps);
}

std::int64_t interval_steps(double seconds, double dt) { return seconds > 0 ? std::max<std::int64_t>(1, steps_for(seconds, dt)) : 0; }

Schedule schedule(const io::Scene& sc, double dt) {
  Schedule s;
  s.dt = dt;
  s.relax = sc.relax.enabled;
  s.relax_check = sc.relax.check_every > 0 ? interval_steps(sc.relax.check_every, dt) : 100;
  s.relax_limit = steps_for(sc.relax.time_limit, dt);
  s.run_steps = steps_for(sc.duration, dt);
  s.output_every = interval_steps(sc.output.every, dt);
  return s;
}

}  // namespace grainproof::sim
