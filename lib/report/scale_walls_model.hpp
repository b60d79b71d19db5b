// The numbers of the scale study page (reports/scale-walls), computed from the kept runs of studies/scale_walls:
// the stress-strain slope of each run (math::fit_line), the size fits, the quasi-static check and the 1-D wall
// model. Sphere counts, wall lengths and wall contacts come from theory/output/packing_document.hpp.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/report/study_pages.hpp"

namespace grainproof::report::scale {

// The study's parameters (reports/data/scale-walls/study.json, written by studies/scale_walls/scale_walls.py).
struct Study {
  double period, amplitude, radius, overlap, stiffness, density, stiff_wall;
  int samples;
  std::vector<std::array<int, 3>> sizes;  // the DEM sizes n, p, q
  double branch() const { return 2 * radius - overlap; }
};
Study study_of(const nlohmann::json& j);

using Stress = std::array<std::array<double, 3>, 3>;
struct Row {  // one analysed run
  std::string axis;
  int ia = 0;  // Voigt index of the axis
  long long N = 0, steps = 0;
  int n = 0, p = 0, q = 0;
  double caa, caa_kl, se_kl, dev, wall_s, cpu_s, rss_mb, pss, pss_cpu, bytes_per_sphere, load, load_after, ek_relax, work, L, phi;
  std::optional<std::pair<double, Stress>> pre;  // the last output before the wall moves
};
Row analyse(const ScaleRun& run, const Study& st, double theory_caa);

struct StaticRow {  // one static solve (static.json), with its deviation from the theory
  nlohmann::json j;
  std::string axis;
  int n;
  double wall_k_over_k, caa_kl, dev;
};
// keyed by axis, n, k_w/k as the JSON gives it; later entries replace earlier ones
using Statics = std::map<std::tuple<std::string, int, double>, StaticRow>;
Statics load_static(const nlohmann::json& statics, const nlohmann::json& relaxed);

struct SizeFit {
  std::optional<std::array<double, 2>> two;    // dev = B + A/n through the two biggest
  std::optional<std::array<double, 3>> three;  // dev = B + A/n + C/n^2 through the three biggest
};
SizeFit size_fits(const std::vector<std::pair<int, double>>& n_dev);

struct Transit {
  double speed, round_trips, inertial;
};
Transit quasi_static(const Study& st, double L, double c_kl, double phi);
double wall_series_model(const Study& st, int n, int p, int q, int ia, double c_kl, double wall_k_over_k = 1.0);
// wall lengths (eqs. 138-140) and spheres touching each wall (x-, x+, y-, y+, z-, z+) of the study's material
std::array<double, 3> wall_lengths(const Study& st, int n, int p, int q);
std::array<long long, 6> wall_contacts(int n, int p, int q);
double dem_hours(double N, const Row& big);

// Everything the page's sections read.
struct Data {
  Study st;
  nlohmann::json rel, aff;                       // theory emt_prestressed stress_strain_{relaxed,affine}_voigt
  std::map<std::string, std::vector<Row>> rows;  // per axis, smallest first
  std::vector<std::string> axes;                 // the measured axes
  std::vector<Row> all;                          // every run, axis by axis
  Row big;                                       // the biggest packing; of its runs the least disturbed
  Statics statics;
  std::map<std::string, std::vector<StaticRow>> srows;  // static solves with k_w = k per axis, by n
  std::map<std::string, SizeFit> fits;                  // DEM size fits per axis
  double rel_ii(int i) const { return rel[i][i]["value"].get<double>(); }
  const StaticRow* stat(const Row& r, double kw) const {
    auto it = statics.find({r.axis, r.n, kw});
    return it == statics.end() ? nullptr : &it->second;
  }
};

// every analysed run, the statics and the fits, from the study's files
Data collect(const std::vector<ScaleRun>& runs, const nlohmann::json& study, const nlohmann::json& statics, const nlohmann::json& theory);

std::vector<std::pair<int, double>> n_dev(const std::vector<Row>& rows);
std::vector<std::pair<int, double>> n_dev(const std::vector<StaticRow>& rows);
inline const std::vector<std::string> all_axes{"x", "y", "z"};
inline int index_of(const std::string& ax) { return ax == "x" ? 0 : ax == "y" ? 1 : 2; }
std::string join(const std::vector<std::string>& v, const std::string& sep);

}  // namespace grainproof::report::scale
