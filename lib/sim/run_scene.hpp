// `grainproof run`: the protocol (protocol.hpp) with an observer that writes the outputs (DIR/summary.json,
// the series, MercuryDPM files and VTK when asked), checkpoints and restart.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "lib/io/scene.hpp"
#include "lib/sim/probe.hpp"

namespace grainproof::sim {

struct RunOptions {
  std::string out_dir;
  double checkpoint_every = 0.0;       // s of simulated time between checkpoints (DIR/checkpoint.bin); 0 = none
  bool resume = false;                 // continue from DIR/checkpoint.bin
  std::int64_t stop_after_steps = -1;  // testing: stop at this step as if the process died (no commit)
  // Called every `progress_every` steps with (steps done, steps expected: relaxation limit + run phase).
  std::function<void(std::int64_t, std::int64_t)> progress;
  std::int64_t progress_every = 256;
  Probe probe;  // testing: sees every event and step of the protocol (probe.hpp); empty = none
};

struct RunResult {
  nlohmann::json summary;  // what DIR/summary.json holds (empty if the run was stopped early)
  bool completed = false;
  std::int64_t steps = 0;
  std::int64_t resumed_from_step = -1;  // the checkpoint's step when options.resume
};

// Throws std::invalid_argument for a bad scene/option and std::runtime_error when the run fails
// (energy blow-up, I/O); never leaves a complete-looking truncated file (atomic_file.hpp).
RunResult run_scene(const io::Scene& scene, const RunOptions& options);

}  // namespace grainproof::sim
