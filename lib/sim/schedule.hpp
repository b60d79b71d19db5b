// The step schedule of a scene: how its times (s) become step counts for a time step dt. The one place this is
// computed: the protocol (protocol.hpp), `grainproof run`'s outputs and checkpoints, the validation runner's
// samples and the LAMMPS deck's run lengths all take their step counts from here.
#pragma once

#include <cstdint>

#include "lib/io/scene.hpp"

namespace grainproof::sim {

// The nearest whole number of steps of dt to a time (s).
std::int64_t steps_for(double seconds, double dt);

// Steps between two events every `seconds` (at least 1); 0 when seconds <= 0 (no such event).
std::int64_t interval_steps(double seconds, double dt);

struct Schedule {
  double dt = 0;                  // s, the engine's time step (in double)
  bool relax = false;             // the scene has a [relax] phase
  std::int64_t relax_check = 0;   // steps between calm checks: relax.check_every (0 there: every 100 steps)
  std::int64_t relax_limit = 0;   // relax.time_limit in steps (the relaxation ends there at the latest)
  std::int64_t run_steps = 0;     // run.duration in steps, counted from the end of the relaxation
  std::int64_t output_every = 0;  // output.every in steps (0: the final state only)
};

// The schedule of a scene run with time step dt (the engine's, which the scene may leave "auto").
Schedule schedule(const io::Scene& scene, double dt);

}  // namespace grainproof::sim
