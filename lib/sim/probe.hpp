// A caller's own look at every event and every step of the protocol, in whichever precision the scene runs
// (tests/sim/protocol_test.cpp records the states of `grainproof run` and of the validation runner with it
// and compares them bit for bit). A probe only reads the engine: the trajectory is the same with or without it.
#pragma once

#include <functional>
#include <utility>
#include <variant>

#include "lib/dem/engine.hpp"
#include "lib/sim/protocol.hpp"

namespace grainproof::sim {

enum class Event { start, relax_check, relaxed, run_start, step, end };

using EngineRef = std::variant<const dem::Engine<double>*, const dem::Engine<math::quad>*, const dem::Engine<math::mpfr50>*>;
using Probe = std::function<void(Event, EngineRef)>;

// The observer that calls a probe at every event and after every step.
template <class T>
class ProbeObserver final : public Observer<T> {
 public:
  explicit ProbeObserver(Probe probe) : probe_(std::move(probe)) {}
  void on_start(const dem::Engine<T>& e) override { probe_(Event::start, &e); }
  void on_relax_check(const dem::Engine<T>& e, const T&) override { probe_(Event::relax_check, &e); }
  void on_relaxed(const dem::Engine<T>& e, bool) override { probe_(Event::relaxed, &e); }
  void on_run_start(const dem::Engine<T>& e, const Phase&) override { probe_(Event::run_start, &e); }
  std::int64_t next_step(std::int64_t step) const override { return step + 1; }
  bool on_step(const dem::Engine<T>& e, const Phase&) override {
    probe_(Event::step, &e);
    return true;
  }
  void on_end(const dem::Engine<T>& e, const Phase&) override { probe_(Event::end, &e); }

 private:
  Probe probe_;
};

}  // namespace grainproof::sim
