// The pages of the studies (studies/README.md): each study writes its data under reports/data/<page>/ and these
// functions turn that data into one document each (builder.hpp), rendered as Markdown and LaTeX like every page.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/report/results_report.hpp"

namespace grainproof::report {

// The serial LAMMPS / grainproof pair of the cross-check (reports/data/lammps-crosscheck/serial).
struct SerialPair {
  double lammps_loop_s = 0, grainproof_wall_s = 0;
  std::vector<double> loads;  // load averages before, between, after
};
// reports/lammps-crosscheck: the JSON of tests/lammps/check_lammps.py round_trip, the serial pair, the wall runs.
Page lammps_crosscheck_page(const nlohmann::json& round_trip, const std::optional<SerialPair>& serial,
                            const std::vector<nlohmann::json>& walls);

// reports/error-vs-runtime: the measurements of studies/error_vs_runtime ({"meta", "rows", "discussion"}).
Page error_vs_runtime_page(const nlohmann::json& data);

// reports/scale-walls: the runs of studies/scale_walls (per run: timing.json and summary.json), its parameters
// (study.json) and its static solves (static.json; null if none), beside the theory document.
struct ScaleRun {
  std::string axis;
  nlohmann::json summary, timing;
};
Page scale_walls_page(const std::vector<ScaleRun>& runs, const nlohmann::json& study, const nlohmann::json& statics,
                      const nlohmann::json& theory);

// Every study page whose data is under `data_dir` (reports/data): {name, page}, in name order. A study
// without data is left out. Throws std::invalid_argument naming the file when a data file is unreadable.
struct NamedPage {
  std::string name;
  Page page;
};
std::vector<NamedPage> study_pages(const std::string& data_dir, const nlohmann::json& theory);

}  // namespace grainproof::report
