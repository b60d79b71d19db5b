// The measurements of one run of a case, on whatever state the observables read: grainproof's engine
// (dem::Engine<T>, the grainproof adapter) or another engine's imported states (ImportedState, the LAMMPS and
// MercuryDPM adapters of engine_adapter.hpp). One code path for every engine: the run variables before the first
// step, the static observables of a run without dynamics, and the observables of the final state with what the
// recorder (run_recorder.hpp) kept of the run. Each observable family lives in its own file (observables_*.hpp).
#pragma once

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "lib/analysis/selection.hpp"
#include "lib/io/scene.hpp"
#include "lib/math/line_fit.hpp"
#include "lib/physics/sphere.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/observables_contacts.hpp"
#include "lib/validation/observables_extreme.hpp"
#include "lib/validation/observables_static.hpp"
#include "lib/validation/observables_strain.hpp"
#include "lib/validation/observables_walls.hpp"
#include "lib/validation/run_recorder.hpp"
#include "lib/validation/run_util.hpp"
#include "lib/validation/runner.hpp"
#include "lib/validation/state_points.hpp"

namespace grainproof::validation {

// The run variables every formula may use (verify/cases/README.md), from the state before the first step.
template <class T, class E>
void run_variables(const E& engine, std::map<std::string, T>& vars) {
  const T a = engine.radius(), V0 = engine.volume();
  vars["k"] = T(engine.spec().material.stiffness), vars["delta"] = T(engine.spec().overlap), vars["a"] = a, vars["l"] = engine.branch();
  vars["m"] = engine.mass();
  vars["N"] = T(static_cast<double>(engine.size())), vars["V0"] = V0, vars["dt"] = engine.dt();
  // sphere volume over box volume, as summary.json and the thesis' ene files (overlaps not subtracted)
  vars["volume_fraction"] = physics::solid_fraction_of_equal_spheres(engine.size(), a, V0);  // eqs. 131/142
}

// The strain observables (Table 23) between the start of the run phase and the final state.
template <class T, class E>
void strain_measurements(const Case& c, const io::Scene& sc, const E& engine, const StateRecorder<T, E>& r, const StrainWants& sw,
                         RunRecord& rec, std::map<std::string, T>& vars) {
  const int axis = r.load_axis();
  if (axis < 0) throw std::invalid_argument(c.path + ": strain observables need a scene with exactly one [[load]] (the imposed strain)");
  // the imposed strain of eq. 119 after its half period, from the boundary's actual final position (the last
  // step may fall up to dt/2 short of the half period: -amplitude/L0 would then be off by (pi dt/period)^2)
  vars["strain_imposed"] = (T(engine.box_high()[axis] - engine.box_low()[axis]) - r.L0()) / r.L0();
  if (r.run_start_time() + sc.duration < r.load_end() * (1 - 1e-12))
    throw std::invalid_argument(c.path + ": strain observables: run.duration = " + digits_of(sc.duration) +
                                " ends before the load's half period (" + digits_of(r.load_end() - r.run_start_time()) +
                                " s): the imposed strain is not reached");
  const core::PointSet<T> cur = points_of(engine);
  const T l = engine.branch();
  strain_observables(sw, *r.reference(), cur, core::Selection{}, "", l, vars, rec);
  const auto center = vars.find("center");  // run variable center = N: also the N spheres nearest the box center
  if (center == vars.end()) return;
  core::Selection sel;
  sel.kind = core::Selection::Kind::center;
  const double n = static_cast<double>(center->second);
  if (!(n >= 4) || n != std::floor(n))
    throw std::invalid_argument(c.path + ": run variable center = " + digits_of(n) +
                                ": must be an integer >= 4 (spheres of the center selection)");
  sel.center_count = static_cast<std::size_t>(n);
  strain_observables(sw, *r.reference(), cur, sel, "_center", l, vars, rec);
}

// The observables of the final state, each family in its own file (lib/validation/observables_*.hpp), one call each.
template <class T, class E>
void final_observables(const Case& c, const io::Scene& sc, const E& engine, const StateRecorder<T, E>& r, const StrainWants& sw,
                       RunRecord& rec, std::map<std::string, T>& vars) {
  const T V = engine.volume();
  vars["potential_energy"] = engine.potential_energy();
  vars["kinetic_energy"] = engine.kinetic_energy();
  vars["energy_density"] = engine.potential_energy() / V;
  vars["kinetic_over_potential"] = r.kinetic_over_potential();
  if (wants_contacts(c)) contact_observables(c, engine, vars, rec);
  wall_observables(c, r.reference(), engine, vars, rec);
  static_observables(c, engine, vars, rec);  // Table 7, Table 14, eqs. 148-151, 156-158, Tables 9-12 rows
  if (r.load_axis() >= 0) {
    if (r.strains().size() < 3)
      throw std::invalid_argument(c.path + ": setup.samples: fewer than 3 samples during the loading half period");
    vars["L0"] = r.L0();
    const auto s = r.stresses();
    for (std::size_t k = 0; k < 3; ++k)
      vars["slope_" + std::string(k == 0 ? "11" : k == 1 ? "22" : "33")] = math::fit_line(r.strains(), *s[k]).slope;
  }
  if (sw.any) strain_measurements(c, sc, engine, r, sw, rec, vars);
  // last (peak RSS after every measurement; tessellation saving): observables_extreme.hpp
  extreme_observables(
      c, r.reference(), [&] { return points_of(engine); }, vars, rec);
}

}  // namespace grainproof::validation
