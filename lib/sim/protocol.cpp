#include "lib/sim/protocol.hpp"

#include <algorithm>
#include <utility>

#include "lib/sim/random_packing.hpp"

namespace grainproof::sim {

dem::SystemSpec resolved_system(const dem::SystemSpec& system) {
  dem::SystemSpec spec = system;
  if (spec.random && !spec.particles) spec.particles = make_random_packing(spec);
  return spec;
}

template <class T>
Protocol<T>::Protocol(const io::Scene& scene) : loads_(scene.system.loads), relax_(scene.relax) {
  dem::SystemSpec spec = resolved_system(scene.system);
  if (relax_.enabled) spec.loads.clear();  // the loads start after the relaxation
  engine_ = std::make_unique<dem::Engine<T>>(std::move(spec));
  schedule_ = sim::schedule(scene, math::to_double(engine_->dt()));
  phase_.relaxing = relax_.enabled;
}

// Step 2 of the protocol on the engine's current state: a check at check steps and at the time limit.
template <class T>
typename Protocol<T>::Check Protocol<T>::relaxation_check() const {
  Check c;
  if (!phase_.relaxing) return c;
  const std::int64_t s = engine_->steps();
  const bool limit = s >= schedule_.relax_limit;
  if (s > 0 && (s % schedule_.relax_check == 0 || limit)) {
    c.checked = true;
    c.kinetic_energy = engine_->kinetic_energy();
    c.calm = math::to_double(c.kinetic_energy) < relax_.kinetic_energy_below;
  }
  c.over = limit || c.calm;
  return c;
}

template <class T>
bool Protocol<T>::relaxation_ends_now() const {
  return relaxation_check().over;
}

// Step 3: eq. 119 from the end of the relaxation on (load.start counts from there).
template <class T>
void Protocol<T>::set_loads() {
  if (!relax_.enabled) return;  // the engine has had them from step 0
  auto loads = loads_;
  for (auto& ld : loads) ld.start += phase_.relaxed_at;
  engine_->set_loads(std::move(loads));
}

template <class T>
void Protocol<T>::resume(const Phase& phase) {
  phase_ = phase;
  if (!phase_.relaxing) set_loads();
}

template <class T>
void Protocol<T>::end_relaxation(const std::vector<Observer<T>*>& observers, bool calm) {
  phase_.relaxing = false;
  phase_.relax_end = engine_->steps();
  phase_.relaxed_at = math::to_double(engine_->time());
  for (auto* o : observers) o->on_relaxed(*engine_, calm);
  set_loads();
  for (auto* o : observers) o->on_run_start(*engine_, phase_);
}

template <class T>
bool Protocol<T>::run(const std::vector<Observer<T>*>& observers, bool resumed) {
  auto& e = *engine_;
  if (!resumed) {
    for (auto* o : observers) o->on_start(e);
    if (!phase_.relaxing)
      for (auto* o : observers) o->on_run_start(e, phase_);
  }
  std::vector<std::int64_t> next(observers.size());
  auto ask = [&](std::size_t k) { next[k] = std::max(e.steps() + 1, observers[k]->next_step(e.steps())); };
  for (std::size_t k = 0; k < observers.size(); ++k) ask(k);
  for (;;) {
    const std::int64_t s = e.steps();
    if (phase_.relaxing) {
      const Check c = relaxation_check();
      if (c.checked)
        for (auto* o : observers) o->on_relax_check(e, c.kinetic_energy);
      if (c.over) {
        end_relaxation(observers, c.calm);
        for (std::size_t k = 0; k < observers.size(); ++k) ask(k);
      }
    }
    if (!phase_.relaxing && s >= end_step()) break;
    // the next step anyone needs: the next calm check or the time limit while relaxing, else the end
    std::int64_t target =
        phase_.relaxing ? std::min(schedule_.relax_limit, (s / schedule_.relax_check + 1) * schedule_.relax_check) : end_step();
    for (const std::int64_t n : next) target = std::min(target, n);
    e.advance(target - s);  // Engine::advance is `steps` calls of step(): the chunk does not change the trajectory
    bool go = true;
    for (std::size_t k = 0; k < observers.size(); ++k) {
      if (next[k] != target) continue;
      go = observers[k]->on_step(e, phase_) && go;
      ask(k);
    }
    if (!go) return false;
  }
  for (auto* o : observers) o->on_end(e, phase_);
  return true;
}

template class Protocol<double>;
template class Protocol<math::quad>;
template class Protocol<math::mpfr50>;

}  // namespace grainproof::sim
