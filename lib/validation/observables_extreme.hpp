// Observables of the stiff/extreme and leave-out cases (issue 5; verify/cases/README.md):
//   peak_rss_bytes   the process' peak resident set size after the run's measurements (getrusage
//                    ru_maxrss; a process-lifetime maximum, so a case run alone -- as ctest does -- gives its own);
//   setup.measure_tessellation_saving = true (a case whose strain observables need no tessellation,
//                    e.g. best-fit only): Bagi's Delaunay cells (eq. 21) and Satake's power diagram (eq. 56) of
//                    the run's reference state are built once and timed, as stages marked "timed for the saving
//                    only"; no observable uses them. The leave-out report shows that time as saved.
#pragma once

#include <sys/resource.h>

#include <chrono>
#include <map>
#include <stdexcept>
#include <string>

#include "lib/analysis/bagi.hpp"
#include "lib/core/point_set.hpp"
#include "lib/analysis/satake.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/runner.hpp"

namespace grainproof::validation {

// The stage-name prefix of a tessellation timed only to report what leaving it out saved.
inline constexpr const char* tessellation_saving_stage = "tessellation timed for the saving only";

inline bool case_names_any(const Case& c, std::initializer_list<const char*> names) {
  for (const auto& ck : c.checks)
    for (const std::string* f : {&ck.observable, &ck.reference, &ck.thesis})
      for (const char* n : names)
        if (f->find(n) != std::string::npos) return true;
  return false;
}

// ru_maxrss is in kilobytes on Linux.
inline double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;
}

// reference: the state before the first step (null when the case asked for no strain); current(): the final
// state as a point set (a callable, so the conversion is the runner's own).
template <class T, class Current>
void extreme_observables(const Case& c, const core::PointSet<T>* reference, Current&& current, std::map<std::string, T>& vars,
                         RunRecord& rec) {
  using Clock = std::chrono::steady_clock;
  if (c.measure_tessellation_saving) {
    if (case_names_any(c, {"strain_bagi_", "strain_satake_"}))
      throw std::invalid_argument(c.path +
                                  ": setup.measure_tessellation_saving = true: the case asks for a Bagi or Satake strain, so the "
                                  "tessellation is not left out (nothing to save)");
    if (!reference)
      throw std::invalid_argument(c.path +
                                  ": setup.measure_tessellation_saving = true needs a strain observable (e.g. strain_bestfit_11): it times "
                                  "the tessellations of the strain's reference state");
    const core::PointSet<T> cur = current();
    auto t = Clock::now();
    {
      const analysis::BagiSystem<T> bagi(*reference);  // eq. (21): Delaunay cells through the periodic images
      (void)bagi.strain(bagi.displacement_to(cur));
    }
    rec.stages.push_back({std::string(tessellation_saving_stage) + ": Bagi Delaunay + strain (eq. 21); no observable uses it",
                          std::chrono::duration<double>(Clock::now() - t).count(), 0});
    t = Clock::now();
    {
      const analysis::SatakeSystem<T> satake(*reference);  // eq. (56): power diagram
      (void)satake.strain(satake.displacement_to(cur));
    }
    rec.stages.push_back({std::string(tessellation_saving_stage) + ": Satake power diagram + strain (eq. 56); no observable uses it",
                          std::chrono::duration<double>(Clock::now() - t).count(), 0});
  }
  vars["peak_rss_bytes"] = T(peak_rss_bytes());
}

}  // namespace grainproof::validation
