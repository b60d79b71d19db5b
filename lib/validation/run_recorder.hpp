// What the validation runner records of a run (the protocol of lib/sim/protocol.hpp, the same as `grainproof run`):
//   the relaxation: E_pot at the start, E_kin at the start and at each calm check (its maximum), whether it ended
//     calm and when; the series "relaxation" (t, E_kin, E_pot at the start and at each check);
//   the run phase: setup.samples states evenly spaced from its start to its end (sample i after
//     run_steps i / (samples - 1) steps; a step that several samples fall on is sampled as often): the series
//     "samples" (t, E_kin, E_pot), the largest E_kin/E_pot and, with one load, the imposed strain and the stress
//     diagonal during the loading half period ("stress_strain", the slopes); the reference state of the strain
//     and wall observables (the start of the run phase).
//   The recording is StateRecorder<T, E>, on any state E with the engine's read interface (dem::Engine<T>, or another
//   engine's imported states replayed in the protocol's order: engine_adapter.hpp); RunRecorder<T> is it as the
//   protocol's Observer<T> of grainproof's own engine.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lib/core/point_set.hpp"
#include "lib/dem/engine.hpp"
#include "lib/sim/protocol.hpp"
#include "lib/validation/run_util.hpp"
#include "lib/validation/runner.hpp"
#include "lib/validation/state_points.hpp"

namespace grainproof::validation {

template <class T, class E = dem::Engine<T>>
class StateRecorder {
 public:
  // samples: setup.samples; want_reference: keep the state at the start of the run phase (strain, walls)
  StateRecorder(const io::Scene& sc, int samples, bool want_reference, std::int64_t run_steps, RunRecord& rec,
                std::map<std::string, T>& vars)
      : sc_(sc), ns_(samples), want_reference_(want_reference), run_steps_(run_steps), rec_(rec), vars_(vars) {
    load_axis_ = sc.system.loads.size() == 1 ? sc.system.loads[0].axis : -1;
  }

  void on_start(const E& e) {
    if (!sc_.relax.enabled) return;
    tr_ = Clock::now();
    vars_["potential_energy_initial"] = e.potential_energy();
    ke_max_ = e.kinetic_energy();
    relax_row(e);
  }
  void on_relax_check(const E& e, const T& ke) {
    if (ke > ke_max_) ke_max_ = ke;
    relax_row(e);
  }
  void on_relaxed(const E& e, bool calm) {
    vars_["relaxed"] = T(calm ? 1.0 : 0.0);
    vars_["relax_time"] = e.time();
    vars_["relax_kinetic_energy_below"] = T(sc_.relax.kinetic_energy_below);
    vars_["kinetic_energy_max"] = ke_max_;
    rec_.stages.push_back({"relaxation", since(tr_), static_cast<long long>(e.steps())});
    rec_.series.emplace_back("relaxation", thinned(std::move(relaxation_)));
  }
  void on_run_start(const E& e, const sim::Phase& ph) {
    running_ = true;
    relax_end_ = ph.relax_end;
    t_run0_ = math::to_double(e.time());  // 0 without [relax]
    if (load_axis_ >= 0) {
      const auto& ld = sc_.system.loads[0];
      L0_ = T(e.box_high()[load_axis_] - e.box_low()[load_axis_]);
      load_end_ = t_run0_ + ld.start + ld.period / 2;
    }
    if (want_reference_) reference_ = points_of(e);
    t1_ = Clock::now();
    sample(e);
    next_ = 1;
    samples_due(e, 0);
  }
  std::int64_t next_step(std::int64_t) const { return running_ && next_ < ns_ ? relax_end_ + target(next_) : sim::no_step; }
  bool on_step(const E& e, const sim::Phase&) {
    if (running_) samples_due(e, e.steps() - relax_end_);
    return true;
  }
  void on_end(const E&, const sim::Phase&) {
    rec_.stages.push_back({"dynamics", since(t1_), static_cast<long long>(run_steps_)});
    if (ns_ > 1) rec_.series.emplace_back("samples", thinned(std::move(energies_)));
    if (!eps_.empty()) {
      Series ss{{"strain", "sigma_11", "sigma_22", "sigma_33"}, {}};
      for (std::size_t i = 0; i < eps_.size(); ++i)
        ss.rows.push_back({math::to_double(eps_[i]), math::to_double(sxx_[i]), math::to_double(syy_[i]), math::to_double(szz_[i])});
      rec_.series.emplace_back("stress_strain", thinned(std::move(ss)));
    }
  }

  // The run-phase step of sample i = 1..samples-1 (the steps the protocol asks for through next_step).
  std::int64_t sample_step(int i) const { return target(i); }
  // After the run:
  const T& kinetic_over_potential() const { return ke_over_pe_; }
  int load_axis() const { return load_axis_; }
  const T& L0() const { return L0_; }
  double run_start_time() const { return t_run0_; }
  double load_end() const { return load_end_; }
  const std::vector<T>& strains() const { return eps_; }
  std::array<const std::vector<T>*, 3> stresses() const { return {&sxx_, &syy_, &szz_}; }
  const core::PointSet<T>* reference() const { return reference_ ? &*reference_ : nullptr; }

 private:
  // the run-phase step of sample i
  std::int64_t target(int i) const { return run_steps_ * i / (ns_ - 1); }
  void samples_due(const E& e, std::int64_t run_step) {
    for (; next_ < ns_ && target(next_) == run_step; ++next_) sample(e);
  }
  void relax_row(const E& e) {
    relaxation_.rows.push_back({math::to_double(e.time()), math::to_double(e.kinetic_energy()), math::to_double(e.potential_energy())});
  }
  void sample(const E& e) {
    const T ep = e.potential_energy(), ek = e.kinetic_energy();
    if (ns_ > 1) energies_.rows.push_back({math::to_double(e.time()), math::to_double(ek), math::to_double(ep)});
    if (ep > T(0) && ek / ep > ke_over_pe_) ke_over_pe_ = ek / ep;
    if (load_axis_ < 0) return;
    const double t = math::to_double(e.time());
    if (t >= t_run0_ + sc_.system.loads[0].start - 1e-15 && t <= load_end_ * (1 + 1e-12)) {
      const T L = e.box_high()[load_axis_] - e.box_low()[load_axis_];
      const auto s = e.stress();
      eps_.push_back((L - L0_) / L0_);  // imposed strain: -(amplitude displacement)/L, tension positive
      sxx_.push_back(s(0, 0)), syy_.push_back(s(1, 1)), szz_.push_back(s(2, 2));
    }
  }

  const io::Scene& sc_;
  int ns_;
  bool want_reference_, running_ = false;
  std::int64_t run_steps_, relax_end_ = 0;
  RunRecord& rec_;
  std::map<std::string, T>& vars_;
  int load_axis_ = -1, next_ = 1;
  T L0_{0}, ke_max_{0}, ke_over_pe_{0};
  double t_run0_ = 0, load_end_ = 0;
  Clock::time_point tr_, t1_;
  Series relaxation_{{"t", "E_kin", "E_pot"}, {}}, energies_{{"t", "E_kin", "E_pot"}, {}};
  std::vector<T> eps_, sxx_, syy_, szz_;
  std::optional<core::PointSet<T>> reference_;
};

template <class T>
class RunRecorder final : public sim::Observer<T>, public StateRecorder<T> {
 public:
  using StateRecorder<T>::StateRecorder;
  using Base = StateRecorder<T>;
  void on_start(const dem::Engine<T>& e) override { Base::on_start(e); }
  void on_relax_check(const dem::Engine<T>& e, const T& ke) override { Base::on_relax_check(e, ke); }
  void on_relaxed(const dem::Engine<T>& e, bool calm) override { Base::on_relaxed(e, calm); }
  void on_run_start(const dem::Engine<T>& e, const sim::Phase& ph) override { Base::on_run_start(e, ph); }
  std::int64_t next_step(std::int64_t s) const override { return Base::next_step(s); }
  bool on_step(const dem::Engine<T>& e, const sim::Phase& ph) override { return Base::on_step(e, ph); }
  void on_end(const dem::Engine<T>& e, const sim::Phase& ph) override { Base::on_end(e, ph); }
};

}  // namespace grainproof::validation
