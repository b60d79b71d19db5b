// The simulation protocol: what `grainproof run` and `grainproof verify` (and the LAMMPS deck) do with a scene.
//   1. Set up: the engine of the scene's SystemSpec (a random packing generated first: resolved_system); with
//      [relax] its loads are held back.
//   2. Relax (sec. 5.2.2) until calm or out of time: the relaxation ends after step s when s is a check step
//      (a multiple of relax.check_every's steps, s > 0) with E_kin < relax.kinetic_energy_below, or when
//      s reaches relax.time_limit's steps. Both are checked on the state after step s.
//   3. Load: the scene's loads from the end of the relaxation on (load.start counts from there, eq. 119).
//   4. Run run.duration's steps from the end of the relaxation (from step 0 without [relax]).
// What a caller records is an Observer: it sees the events below and the steps it asks for (next_step), in
// order. Observers only read the engine: they cannot change the trajectory, so every caller runs the same one.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "lib/dem/engine.hpp"
#include "lib/io/scene.hpp"
#include "lib/sim/schedule.hpp"

namespace grainproof::sim {

// Where the protocol is: relaxing, or in the run phase that began at step relax_end (time relaxed_at, s).
struct Phase {
  bool relaxing = false;
  std::int64_t relax_end = 0;  // 0 without [relax]
  double relaxed_at = 0.0;
};

inline constexpr std::int64_t no_step = std::numeric_limits<std::int64_t>::max();

template <class T>
class Observer {
 public:
  virtual ~Observer() = default;
  // The state before the first step (not on a resumed run).
  virtual void on_start(const dem::Engine<T>&) {}
  // A calm check of the relaxation (each check step and the time limit), with the E_kin it compared.
  virtual void on_relax_check(const dem::Engine<T>&, const T& /*kinetic_energy*/) {}
  // The relaxation ended at the current state; calm: E_kin was below the threshold there (else: time limit).
  virtual void on_relaxed(const dem::Engine<T>&, bool /*calm*/) {}
  // The run phase begins at the current state (its loads are set): after on_relaxed, or after on_start
  // without [relax].
  virtual void on_run_start(const dem::Engine<T>&, const Phase&) {}
  // The first step after `step` this observer wants to see (no_step: none); asked after every event it saw.
  virtual std::int64_t next_step(std::int64_t /*step*/) const { return no_step; }
  // The state after a step the observer asked for. Returning false stops the run there (nothing else runs).
  virtual bool on_step(const dem::Engine<T>&, const Phase&) { return true; }
  // The final state: the run phase is over.
  virtual void on_end(const dem::Engine<T>&, const Phase&) {}
};

// The scene's system as the engine takes it: lattice = "random" (SystemSpec::random) made into its particles by
// make_random_packing (random_packing.hpp), so that run, verify, the validation runner and the library share the
// one generated packing; any other system unchanged.
dem::SystemSpec resolved_system(const dem::SystemSpec& system);

template <class T>
class Protocol {
 public:
  // Builds the engine (throws std::invalid_argument for a bad spec, as the engine does).
  explicit Protocol(const io::Scene& scene);

  dem::Engine<T>& engine() { return *engine_; }
  const dem::Engine<T>& engine() const { return *engine_; }
  const Schedule& schedule() const { return schedule_; }
  const Phase& phase() const { return phase_; }
  // The step at which the run phase ends (relax_end + run_steps; while relaxing: not known yet, no_step).
  std::int64_t end_step() const { return phase_.relaxing ? no_step : phase_.relax_end + schedule_.run_steps; }

  // A resumed run: the phase its checkpoint holds, after engine().load(); in the run phase the loads are set again.
  void resume(const Phase& phase);
  // Whether the relaxation ends at the engine's current state (step 2 above); false outside the relaxation.
  bool relaxation_ends_now() const;

  // Runs from the engine's current state to the end of the run phase. Returns false when an observer stopped it.
  bool run(const std::vector<Observer<T>*>& observers, bool resumed = false);

 private:
  struct Check {
    bool checked = false, over = false, calm = false;
    T kinetic_energy{0};
  };
  Check relaxation_check() const;
  void end_relaxation(const std::vector<Observer<T>*>& observers, bool calm);
  void set_loads();

  std::vector<dem::Load> loads_;  // the scene's loads (held back during the relaxation)
  io::RelaxSpec relax_;
  std::unique_ptr<dem::Engine<T>> engine_;
  Schedule schedule_;
  Phase phase_;
};

extern template class Protocol<double>;
extern template class Protocol<math::quad>;
extern template class Protocol<math::mpfr50>;

}  // namespace grainproof::sim
