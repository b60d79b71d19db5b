// The data of the validation pages' figures (reports/data/<page>.json), drawn by reports/plot.py. Each page gets the
// figures that belong to it (figure_kinds_of_page) and no other; every value comes from a result record or from the
// theory document, with the record it came from named under "source" (for the tests, never drawn). Legends and
// captions name the packings as the thesis does ("P 1000, x"), never by a case name.
#include <algorithm>
#include <map>
#include <regex>
#include <stdexcept>

#include "lib/math/line_fit.hpp"
#include "lib/report/results_figures.hpp"
#include "lib/report/results_json.hpp"
#include "lib/report/results_report.hpp"
#include "lib/report/run_label.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::report {

using nlohmann::json;
using namespace detail;  // NOLINT: the shared field readers

namespace {

// The fitted line of a stress-strain figure (math::fit_line); with fewer than 3 points or equal strains none is
// fitted and the figure gets slope 0 through the mean.
std::pair<double, double> figure_line(const std::vector<double>& x, const std::vector<double>& y) {
  try {
    const auto f = math::fit_line(x, y);
    return {f.slope, f.intercept};
  } catch (const std::invalid_argument&) {
    double sy = 0;
    for (double v : y) sy += v;
    return {0.0, sy / static_cast<double>(y.size())};
  }
}

std::vector<double> column(const json& series, const std::string& name) {
  std::vector<double> out;
  const json& cols = field(series, "columns");
  std::size_t k = 0;
  while (k < cols.size() && cols[k] != name) ++k;
  if (k == cols.size()) return out;
  for (const auto& row : field(series, "rows")) out.push_back(row.size() > k && row[k].is_number() ? row[k].get<double>() : std::nan(""));
  return out;
}

// The first printed value of a quantity as a double (NaN if none parses): for the thesis' trend line.
double printed_number(const std::string& quantity) {
  for (const auto& p : theory::thesis_printed(quantity)) {
    if (!p.is_string()) continue;
    try {
      std::size_t used = 0;
      const std::string s = p.get<std::string>();
      const double v = std::stod(s, &used);
      if (used == s.size()) return v;
    } catch (const std::exception&) {
    }
  }
  return std::nan("");
}

double theory_value(const json& theory, const std::string& path) {
  const json* node = theory::resolve_path(theory, path);
  if (node && node->is_object() && node->contains("value") && (*node)["value"].is_number()) return (*node)["value"].get<double>();
  return std::nan("");
}

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(); }

// A run as the thesis names its packings: "P 1000, x" (boundary, number of spheres, direction of compression,
// Table 23), "W 900 (relaxation)", "periodic, N = 216" -- always with the run's real number of spheres, so a
// 48-sphere quick run reads "P 48, x". A scene override after the label ("material.stiffness=100") is kept in words.
std::string thesis_run_name(const std::string& label, double n) {
  const std::string sized = sized_run_label(label, n);
  const std::size_t space = sized.find(' ');
  const std::string base = sized.substr(0, space);
  std::string extra;
  if (space != std::string::npos) {
    extra = sized.substr(space + 1);
    for (const auto& [key, word] :
         std::vector<std::pair<std::string, std::string>>{{"material.stiffness=", "k = "}, {"packing.overlap=", "overlap = "}})
      if (extra.rfind(key, 0) == 0) extra = word + extra.substr(key.size());
    extra = ", " + extra;
  }
  const std::string count = std::isfinite(n) && n >= 1 ? std::to_string(static_cast<long long>(n)) : std::string("?");
  static const std::regex table23(R"(^([PW])_(\d+)_([xyz])$)"), relax(R"(^relax_walls_\d+$)"), walls(R"(^walls_n\d+$)"),
      periodic(R"(^(periodic_n\d+|fig31_static_periodic)$)");
  std::smatch m;
  if (std::regex_match(base, m, table23)) return m[1].str() + " " + m[2].str() + ", " + m[3].str() + extra;
  if (std::regex_match(base, relax)) return "W " + count + " (relaxation)" + extra;
  if (std::regex_match(base, walls)) return "W " + count + extra;
  if (std::regex_match(base, periodic)) return "periodic, N = " + count + extra;
  return sized;
}

// volume fraction against N (Table 8 / Fig. 28, the leave-out page): grainproof, the exact theory, the thesis
void add_volume_fraction_figure(json& data, const std::vector<const json*>& cases, const std::string& page, const json& theory) {
  json pts = json::array();
  for (const json* c : cases)
    for (const auto& ck : field(*c, "checks")) {
      if (str(ck, "observable") != "volume_fraction") continue;
      const json& run = run_of(*c, ck);
      json p{{"N", num(run, "N")},
             {"simulated", num(ck, "simulated")},
             {"exact", num(ck, "exact_theory")},
             {"precision", precision_of(*c, ck)},
             {"source", {{"case", str(*c, "name")}, {"observable", "volume_fraction"}, {"run_index", num(ck, "run_index", 0)}}}};
      if (ck.contains("thesis")) p["thesis"] = num(ck, "thesis");
      pts.push_back(p);
    }
  if (pts.empty()) return;
  json f{{"id", page + "-volume-fraction"},
         {"kind", "volume_fraction_vs_N"},
         {"title",
          "Volume fraction against the number of spheres N (cf. Fig. 28): grainproof's packings, the exact theory of "
          "each packing and the thesis' printed value"},
         {"points", pts},
         {"hlines", json::array()}};
  const double periodic = theory_value(theory, "periodic_volume_fraction");
  if (page == "table8" && std::isfinite(periodic))
    f["hlines"].push_back({{"label", "exact periodic HCP with overlap (sec. 5.2.1)"}, {"value", periodic}});
  data["figures"].push_back(f);
}

// Table 6's points: the wall packings' volume fractions (grainproof and exact counting), with their lattice n
struct WallPoint {
  double n, N, simulated, exact, thesis_eq142;
  json source;
};
std::vector<WallPoint> wall_points(const std::vector<const json*>& cases, const json& theory) {
  std::map<double, double> n_of_N;
  for (const auto& w : field(theory, "wall_counts")) n_of_N[num(w, "N")] = num(w, "n");
  std::vector<WallPoint> out;
  for (const json* c : cases)
    for (const auto& ck : field(*c, "checks")) {
      if (str(ck, "observable") != "volume_fraction" || str(ck, "reference").find("wall_counts") == std::string::npos) continue;
      const double N = num(run_of(*c, ck), "N");
      const auto it = n_of_N.find(N);
      if (it == n_of_N.end())
        throw std::runtime_error("figure wall-deficit: case " + str(*c, "name") + " has a wall run of N = " + g(N) +
                                 " that theory wall_counts does not list (its lattice n is needed for 1/n)");
      // the thesis' trend line eq. 142, eta N = slope N + intercept, at this N, from its printed coefficients
      const double eq142 = printed_number("wall_fit_eq142/slope") + printed_number("wall_fit_eq142/intercept") / N;
      out.push_back({it->second, N, num(ck, "simulated"), num(ck, "exact_theory"), eq142,
                     json{{"case", str(*c, "name")}, {"observable", "volume_fraction"}, {"run_index", num(ck, "run_index", 0)}}});
    }
  std::sort(out.begin(), out.end(), [](const WallPoint& a, const WallPoint& b) { return a.N < b.N; });
  return out;
}

// Table 6 / Figs. 26-27 / eq. 142 and the wall deficit against 1/n (sec. 5.2.1)
void add_wall_figures(json& data, const std::vector<const json*>& cases, const std::string& page, const json& theory) {
  const auto pts = wall_points(cases, theory);
  if (pts.empty()) return;
  json fig26 = json::array(), fig27 = json::array(), deficit = json::array();
  const double periodic = theory_value(theory, "periodic_volume_fraction");
  const double slope_printed = printed_number("wall_fit_eq142/slope"), intercept_printed = printed_number("wall_fit_eq142/intercept");
  for (const auto& p : pts) {
    fig26.push_back({{"N", p.N},
                     {"simulated", p.simulated},
                     {"exact", p.exact},
                     {"thesis_eq142", number_or_null(p.thesis_eq142)},
                     {"source", p.source}});
    fig27.push_back({{"N", p.N}, {"eta_N_simulated", p.simulated * p.N}, {"eta_N_exact", p.exact * p.N}, {"source", p.source}});
    deficit.push_back({{"n", p.n},
                       {"N", p.N},
                       {"inv_n", 1.0 / p.n},
                       {"deficit_simulated", periodic - p.simulated},
                       {"deficit_exact", periodic - p.exact},
                       {"deficit_thesis_eq142", number_or_null(periodic - p.thesis_eq142)},
                       {"source", p.source}});
  }
  data["figures"].push_back(
      {{"id", page + "-fig26-volume-fraction"},
       {"kind", "wall_volume_fraction"},
       {"title",
        "Fig. 26: volume fraction of the wall packings of Table 6 against N: grainproof, the exact counting of eqs. 138-141 "
        "and the thesis' eq. 142 (its fit to Fig. 27; the thesis prints no points)"},
       {"points", fig26},
       {"limit",
        {{"label", "exact large-N limit (= periodic HCP, sec. 5.2.1)"}, {"value", theory_value(theory, "wall_volume_fraction_limit")}}},
       {"thesis_limit",
        {{"label", "thesis sec. 5.2.1 counting limit (printed)"}, {"value", printed_number("wall_volume_fraction_limit")}}}});
  data["figures"].push_back(
      {{"id", page + "-fig27-eta-N"},
       {"kind", "eta_N_vs_N"},
       {"title",
        "Fig. 27: volume fraction times N against N. Left as the thesis draws it: its trend line eq. 142 with the printed "
        "coefficients; right grainproof's packings with the least-squares line through the exact points"},
       {"points", fig27},
       {"thesis_line",
        {{"label", "thesis eq. 142 (printed)"},
         {"slope", slope_printed},
         {"intercept", intercept_printed},
         {"r_squared", printed_number("wall_fit_eq142/r_squared")}}},
       {"exact_line",
        {{"label", "least squares through the exact points"},
         {"slope", theory_value(theory, "wall_fit_eq142/slope")},
         {"intercept", theory_value(theory, "wall_fit_eq142/intercept")},
         {"r_squared", theory_value(theory, "wall_fit_eq142/r_squared")}}}});
  data["figures"].push_back(
      {{"id", page + "-wall-deficit"},
       {"kind", "wall_deficit"},
       {"title",
        "Wall deficit: the periodic volume fraction minus that of the wall packing, against 1/n (n of Table 6): grainproof, "
        "the exact counting (eqs. 138-141, zero at 1/n = 0) and the thesis' eq. 142 at the same N"},
       {"periodic_limit", periodic},
       {"points", deficit},
       {"thesis_limit_deficit", number_or_null(periodic - printed_number("wall_volume_fraction_limit"))}});
}

// energies: the relaxation (Figs. 29-30) and the samples of the run (Figs. 31-32)
void add_energy_figure(json& data, const std::vector<const json*>& cases, const std::string& page, const std::string& which) {
  constexpr std::size_t max_runs_per_figure = 6;
  json runs = json::array();
  for (const json* c : cases) {
    const json& rs = field(*c, "runs");
    for (std::size_t ri = 0; ri < rs.size(); ++ri) {
      const json& run = rs[ri];
      const json& s = field(field(run, "series"), which.c_str());
      if (!s.is_object() || runs.size() >= max_runs_per_figure) continue;
      runs.push_back({{"label", thesis_run_name(str(run, "label"), num(run, "N")) + ", " + precision_of(*c, json{{"run_index", ri}})},
                      {"t", column(s, "t")},
                      {"E_kin", column(s, "E_kin")},
                      {"E_pot", column(s, "E_pot")},
                      {"source", {{"case", str(*c, "name")}, {"run_index", ri}, {"series", which}}}});
    }
  }
  if (runs.empty()) return;
  const bool relax = which == "relaxation";
  data["figures"].push_back(
      {{"id", page + (relax ? "-energy-decay" : "-energies")},
       {"kind", "energies"},
       {"title", relax ? "Energy decay during relaxation (Figs. 29-30): kinetic energy (log) and potential energy of grainproof's "
                         "wall packings against time, no external load"
                       : "Energies during the run (Figs. 31-32): kinetic energy (log) and potential energy of grainproof's runs "
                         "against time"},
       {"runs", runs}});
}

// One stress-strain figure of run ri of case cs (ci its index on the page): sigma_11/22/33 against the strain
// eps with the fitted line and the exact slopes (relaxed, affine) the case's checks of this run judge.
json stress_strain_figure(const json& cs, std::size_t ci, const json& run, std::size_t ri, const json& s, const std::vector<double>& eps,
                          const std::string& page) {
  const std::string name = thesis_run_name(str(run, "label"), num(run, "N"));
  json f{{"id", page + "-stress-strain-" + std::to_string(ci + 1) + "-" + std::to_string(ri + 1)},
         {"kind", "stress_strain"},
         {"title", "Stress against imposed strain, " + name +
                       ": grainproof's samples and fit beside the relaxed (internal shift, sec. 5.2.4) and the affine (eq. 79) "
                       "EMT slopes"},
         {"strain", eps},
         {"components", json::array()},
         {"source", {{"case", str(cs, "name")}, {"run_index", ri}, {"series", "stress_strain"}}}};
  static const char* kk[3] = {"11", "22", "33"};
  for (const char* k : kk) {
    const auto sig = column(s, std::string("sigma_") + k);
    const auto [slope, intercept] = figure_line(eps, sig);
    json comp{{"name", std::string("sigma_") + k},
              {"stress", sig},
              {"fit_slope", slope},
              {"fit_intercept", intercept},
              {"theory", json::array()}};
    const std::string in_pa = std::string("slope_") + k, in_kl = in_pa + " / (k / l)";
    for (const auto& ck : field(cs, "checks")) {
      const std::string obs = str(ck, "observable");
      if (num(ck, "run_index", -1) != static_cast<double>(ri) || (obs != in_pa && obs != in_kl)) continue;
      const std::string ref = str(ck, "reference");
      const bool relaxed = ref.find("relaxed") != std::string::npos, affine = ref.find("affine") != std::string::npos;
      if (!relaxed && !affine) continue;
      // a slope checked in k/l: the record's own ratio fitted slope / checked value gives k/l (the same least squares)
      const double scale = obs == in_pa ? 1.0 : slope / num(ck, "simulated");
      comp["theory"].push_back({{"label", relaxed ? "relaxed EMT (sec. 5.2.4)" : "affine EMT (eq. 79)"},
                                {"slope", num(ck, "exact_theory") * scale},
                                {"source", {{"case", str(cs, "name")}, {"observable", obs}, {"reference", ref}}}});
    }
    f["components"].push_back(comp);
  }
  return f;
}

// stress-strain curves with the fitted and the exact slopes
void add_stress_strain_figures(json& data, const std::vector<const json*>& cases, const std::string& page) {
  constexpr std::size_t max_stress_strain_figures = 12;
  std::size_t n_ss = 0;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    bool slopes = false;  // only where the case judges a slope (a strain case loads the box too)
    for (const auto& ck : field(*cases[ci], "checks")) slopes = slopes || str(ck, "observable").rfind("slope_", 0) == 0;
    if (!slopes) continue;
    const json& runs = field(*cases[ci], "runs");
    for (std::size_t ri = 0; ri < runs.size() && n_ss < max_stress_strain_figures; ++ri) {
      const json& s = field(field(runs[ri], "series"), "stress_strain");
      if (!s.is_object()) continue;
      const auto eps = column(s, "strain");
      if (eps.size() < 2) continue;
      data["figures"].push_back(stress_strain_figure(*cases[ci], ci, runs[ri], ri, s, eps, page));
      ++n_ss;
    }
  }
}

// Table 14: n_iiii of the centre sub-cell against the number of divisions per axis (grainproof, the exact EMT, the thesis)
void add_table14_figure(json& data, const std::vector<const json*>& cases, const std::string& page) {
  static const std::regex modulus(R"(^emt_(11|22|33)_d(\d+) \* 2 \* cell_volume_d\2 / \(k \* cell_spheres_d\2 \* l\^2\)$)");
  json series = json::object();
  std::string run_name;
  for (const json* c : cases) {
    bool full = false;  // the thesis' 900-sphere packing only (Table 14 is of W 900): a quick run is not that table
    for (const auto& ck : field(*c, "checks"))
      if (std::regex_match(str(ck, "observable"), modulus) && num(run_of(*c, ck), "N") == printed_number("sim/table14/0/N")) full = true;
    if (!full) continue;
    for (const auto& ck : field(*c, "checks")) {
      std::smatch m;
      const std::string obs = str(ck, "observable");
      if (!std::regex_match(obs, m, modulus)) continue;
      const std::string key = "n" + m[1].str() + m[1].str();
      run_name = thesis_run_name(str(run_of(*c, ck), "label"), num(run_of(*c, ck), "N"));
      series[key].push_back({{"divisions", std::stoi(m[2].str())},
                             {"grainproof", num(ck, "simulated")},
                             {"exact", num(ck, "exact_theory")},
                             {"thesis", ck.contains("thesis") ? json(num(ck, "thesis")) : json()},
                             {"source", {{"case", str(*c, "name")}, {"observable", obs}}}});
    }
  }
  if (series.empty()) return;
  data["figures"].push_back(
      {{"id", page + "-moduli-vs-subcell"},
       {"kind", "table14_moduli"},
       {"title", "Table 14: the diagonal moduli n_1111, n_2222, n_3333 of the centre sub-cell of " + run_name +
                     " against the divisions per axis: grainproof, the exact EMT of the lattice (eq. 79; 0 divisions: the whole "
                     "wall packing's contacts) and the thesis"},
       {"components", series}});
}

// Table 23 as a grouped bar chart: per packing and direction, thesis | grainproof | exact for each definition, in the
// thesis' sign (it prints 1 - estimate/imposed in percent) and on the thesis' centre selection.
void add_table23_figure(json& data, const std::vector<const json*>& cases, const std::string& page) {
  static const std::regex thesis_of(R"(printed\('sim/table23/(([PW])_(\d+)_([xyz]))/(bagi|bestfit|satake)'\))");
  static const std::regex centre(R"(^strain_(bagi|bestfit|satake)_(11|22|33)_center / strain_imposed - 1$)");
  static const std::map<std::string, std::string> names{
      {"bagi", "Bagi (eq. 21)"}, {"bestfit", "best-fit (eqs. 30-33)"}, {"satake", "Satake (eq. 56)"}};
  struct Bar {
    double thesis, grainproof, exact;
    json source;
  };
  std::map<std::tuple<std::string, int, std::string>, std::map<std::string, Bar>> rows;  // (P/W, N, axis) -> definition -> bar
  for (const json* c : cases)
    for (const auto& ck : field(*c, "checks")) {
      std::smatch t, o;
      const std::string formula = str(ck, "thesis_formula"), obs = str(ck, "observable");
      if (!std::regex_search(formula, t, thesis_of) || !std::regex_match(obs, o, centre) || o[1].str() != t[5].str()) continue;
      const int N = std::stoi(t[3].str());
      if (num(run_of(*c, ck), "N") != N) continue;  // a quick run of another size is not the thesis' row
      // observable = estimate/imposed - 1: the thesis' 1 - estimate/imposed is its negative
      const std::string ref = str(ck, "reference");
      rows[{t[2].str(), N, t[4].str()}][t[5].str()] = {
          printed_number("sim/table23/" + t[1].str() + "/" + t[5].str()), -100.0 * num(ck, "simulated"),
          ref == "0" ? std::nan("") : -100.0 * num(ck, "exact_theory"),
          json{{"case", str(*c, "name")}, {"observable", obs}, {"thesis_quantity", "sim/table23/" + t[1].str() + "/" + t[5].str()}}};
    }
  if (rows.empty()) return;
  json groups = json::array();
  for (const auto& [key, defs] : rows) {
    json bars = json::array();
    for (const std::string d : {"bagi", "bestfit", "satake"}) {
      const auto it = defs.find(d);
      if (it == defs.end()) continue;
      bars.push_back({{"definition", names.at(d)},
                      {"thesis", number_or_null(it->second.thesis)},
                      {"grainproof", number_or_null(it->second.grainproof)},
                      {"exact", number_or_null(it->second.exact)},
                      {"source", it->second.source}});
    }
    groups.push_back({{"label", std::get<0>(key) + " " + std::to_string(std::get<1>(key)) + ", " + std::get<2>(key)}, {"bars", bars}});
  }
  data["figures"].push_back(
      {{"id", page + "-strain-errors"},
       {"kind", "grouped_bars"},
       {"title",
        "Table 23: error of the strain estimate on the centre spheres, 1 - estimate/imposed in percent (the thesis' sign), "
        "per packing and direction of compression: thesis, grainproof and the exact prediction (where the case has one) "
        "for each definition"},
       {"ylabel", "1 - estimate / imposed (%)"},
       {"series", {"thesis", "grainproof", "exact"}},
       {"groups", groups}});
}

}  // namespace

std::vector<std::string> figure_kinds_of_page(const std::string& page) {
  static const std::map<std::string, std::vector<std::string>> kinds{
      {"relaxation", {"energy-decay"}},     {"energy-density", {"energies"}}, {"stability", {"energies"}},
      {"table6", {"wall-volume-fraction"}}, {"table8", {"volume-fraction"}},  {"leave-out", {"volume-fraction"}},
      {"table14", {"table14-moduli"}},      {"table23", {"table23-bars"}},    {"emt-slopes", {"stress-strain"}},
      {"stiff-extreme", {"stress-strain"}},
  };
  const auto it = kinds.find(page);
  return it == kinds.end() ? std::vector<std::string>{} : it->second;
}

json page_data(const json& results_in, const std::string& page, const json& theory) {
  const json results = with_engines(results_in);  // the figures draw grainproof's runs
  json data{{"page", page}, {"figures", json::array()}};
  const auto cases = cases_of(results, page);
  for (const std::string& kind : figure_kinds_of_page(page)) {
    if (kind == "energy-decay") add_energy_figure(data, cases, page, "relaxation");
    if (kind == "energies") add_energy_figure(data, cases, page, "samples");
    if (kind == "volume-fraction") add_volume_fraction_figure(data, cases, page, theory);
    if (kind == "wall-volume-fraction") add_wall_figures(data, cases, page, theory);
    if (kind == "stress-strain") add_stress_strain_figures(data, cases, page);
    if (kind == "table14-moduli") add_table14_figure(data, cases, page);
    if (kind == "table23-bars") add_table23_figure(data, cases, page);
  }
  return data;
}

}  // namespace grainproof::report
