#include "lib/sim/schedule.hpp"

#include <algorithm>
#include <cmath>

namespace grainproof::sim {

std::int64_t steps_for(double seconds, double dt) { return std::llround(seconds / dt); }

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
