// Ours for the thesis' simulation values (sim/...): from the committed results of `grainproof verify` and derived from
// them or from the exact theory. Internal to thesis_status.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <set>
#include <stdexcept>

#include "lib/report/thesis_status_detail.hpp"
#include "lib/validation/expression.hpp"
#include "theory/hcp/counts.hpp"
#include "theory/output/document.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::report::thesis_detail {

namespace {

std::string g17(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// The size of the thesis' run that printed a value: a case judges it only when its runs are of this size. 0: the
// thesis states no size for it, and only a case of the full label judges it.
long thesis_size(const std::string& q) {
  static const std::regex row(R"(^sim/table23/[PW]_(\d+)_[xyz]/)");
  std::smatch m;
  if (std::regex_search(q, m, row)) return std::stol(m[1]);
  const std::vector<std::pair<std::string, long>> sizes = {{"sim/table7/", 1584},
                                                           {"sim/table9/", 900},
                                                           {"sim/table10/w900/", 900},
                                                           {"sim/table10/w3840/", 3840},
                                                           {"sim/fig29/", 900},
                                                           {"sim/fig30/", 900},
                                                           {"sim/table14/", 900},
                                                           {"sim/sec524/wall/", 900},
                                                           {"sim/sec614/wall_", 900},
                                                           {"sim/table11/", 1000},
                                                           {"sim/table12/", 1000},
                                                           {"sim/eq156", 1000},
                                                           {"sim/eq158", 1000},
                                                           {"sim/sec524/periodic/", 1000},
                                                           {"sim/sec614/periodic_", 1000},
                                                           {"sim/fig31/", 216},
                                                           {"sim/fig32/", 216},
                                                           {"sim/eq143/", 216},
                                                           {"sim/eq144/", 216}};
  for (const auto& [prefix, n] : sizes)
    if (q.rfind(prefix, 0) == 0) return n;
  return 0;
}

// The quantity of a printed path with trailing element indices ('sim/eq156/0/1' -> 'sim/eq156', {0, 1}).
std::pair<std::string, std::vector<std::size_t>> split_path(const Context& cx, std::string path) {
  return split_printed_path(cx.by_quantity, std::move(path));
}

bool is_input(const Context& cx, const std::string& quantity) {
  auto it = cx.by_quantity.find(quantity);
  if (it == cx.by_quantity.end()) return false;
  for (const std::size_t i : it->second)
    if (cx.entries[i].value("role", "") == "input") return true;
  return false;
}

std::string case_size(const nlohmann::json& c) {
  std::set<long> ns;
  for (const auto& r : c.value("runs", nlohmann::json::array())) ns.insert(r.value("N", 0L));
  std::string s;
  for (const long n : ns) s += (s.empty() ? "" : ", ") + std::to_string(n);
  return s;
}

bool case_of_size(const nlohmann::json& c, long size) {
  if (size == 0) {
    for (const auto& l : c.value("labels", nlohmann::json::array()))
      if (l == "full") return true;
    return false;
  }
  const auto runs = c.value("runs", nlohmann::json::array());
  if (runs.empty()) return false;
  for (const auto& r : runs)
    if (r.value("N", 0L) != size) return false;
  return true;
}

// The value of the printed quantity `target` that the check's thesis formula maps to `value`: the formula is
// evaluated with the target at 0, 1 and 2 (the other printed values as printed) and inverted where it is linear.
std::optional<double> invert(const Context& cx, const std::string& formula, const std::string& target, double value) {
  const std::map<std::string, double> vars;
  auto at = [&](double t) {
    validation::Lookup lookup = [&](const std::string& fn, const std::string& path) -> std::string {
      if (fn != "printed") throw std::invalid_argument("not a printed value");
      if (path == target) return g17(t);
      const auto [q, index] = split_path(cx, path);
      const auto s = cx.printed(q, index);
      if (!s) throw std::invalid_argument("no printed value " + path);
      return g17(s->value);
    };
    return validation::Formula<double>(formula, vars, lookup).evaluate();
  };
  try {
    const double f0 = at(0), f1 = at(1), f2 = at(2);
    const double slope = f1 - f0;
    if (!(std::abs(slope) > 0) || std::abs((f2 - f0) - 2 * slope) > 1e-9 * std::abs(slope)) return std::nullopt;
    const double v = (value - f0) / slope;
    return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

void put(Context& cx, const std::string& path, Ours o) {
  if (!cx.ours.count(path)) cx.ours.emplace(path, std::move(o));
}

// The checks of a case result (a reference into the results, never a copy: find_check returns pointers into it).
const nlohmann::json& checks_of(const nlohmann::json& c) {
  static const nlohmann::json none = nlohmann::json::array();
  return c.contains("checks") && c["checks"].is_array() ? c["checks"] : none;
}

const nlohmann::json* find_check(const Context& cx, const std::string& case_name, const std::string& observable) {
  for (const auto& c : cx.results)
    if (c.value("name", "") == case_name)
      for (const auto& ck : checks_of(c))
        if (ck.value("observable", "") == observable) return &ck;
  return nullptr;
}

std::optional<double> simulated(const nlohmann::json* ck) {
  if (!ck || !ck->contains("simulated")) return std::nullopt;
  const auto& s = (*ck)["simulated"];
  if (s.is_string()) return std::stod(s.get<std::string>());
  if (s.is_number()) return s.get<double>();
  return std::nullopt;
}

}  // namespace

void add_results_ours(Context& cx) {
  static const std::regex call(R"(printed\('([^']*)'\))");
  for (const auto& c : cx.results) {
    for (const auto& ck : checks_of(c)) {
      const std::string formula = ck.value("thesis_formula", "");
      if (formula.empty()) continue;
      const auto sim = simulated(&ck);
      if (!sim) continue;
      const bool pp = ck.contains("thesis_minus_simulated_pp");  // the printed value is 100 |deviation| in %
      const double target_value = pp ? 100 * std::abs(ck.value("deviation", 0.0)) : *sim;
      for (auto it = std::sregex_iterator(formula.begin(), formula.end(), call); it != std::sregex_iterator(); ++it) {
        const std::string path = (*it)[1];
        const auto [quantity, index] = split_path(cx, path);
        if (quantity.rfind("sim/", 0) != 0 || is_input(cx, quantity) || !cx.by_quantity.count(quantity)) continue;
        if (!case_of_size(c, thesis_size(quantity))) continue;  // a quick run of another size never judges
        const auto v = invert(cx, formula, path, target_value);
        if (!v) continue;
        const std::string obs = ck.value("observable", "");
        std::string what = "our simulation (case " + c.value("name", "") + ", " + case_size(c) + " spheres, " +
                           (pp ? "100 |" + obs + " - reference| / |reference|" : obs) +
                           (formula == "printed('" + path + "')" ? "" : ", through the case's `" + formula + "`") + ")";
        const std::string ref = ck.value("reference", ""), exact = ck.value("exact_theory", "");
        std::string why = ref.empty() ? "" : "the case checks it against " + ref + " = " + exact + ": " + ck.value("reason", "");
        if (!cx.ours.count(path))
          put(cx, path, Ours{*v, what, why, true});
        else if (cx.ours.at(path).what.find(obs) == std::string::npos && cx.ours.at(path).what.find("also") == std::string::npos)
          cx.ours.at(path).what += "; also " + obs + " = " + num(*v) + " (the printed value's counterpart of another selection)";
      }
    }
  }
  // Eqs. 156, 158 (static periodic EMT, 1000 spheres): every Voigt element the case measures in units of k/l, in the
  // units of the printed matrix by the case's own ratio of its [1,1] element in both units.
  for (const auto& c : cx.results) {
    if (c.value("name", "") != "emt_static_P1000" || !case_of_size(c, 1000)) continue;
    const auto unit = simulated(find_check(cx, "emt_static_P1000", "emt_11_d0 / (k / l)"));
    const std::vector<std::pair<std::string, std::string>> scales = {{"sim/eq156", "emt_11_d0 / (2 * k)"},
                                                                     {"sim/eq158", "emt_11_d0 * 2 * cell_volume_d0 / (k * N * l^2)"}};
    for (const auto& [q, obs] : scales) {
      const auto in_printed_units = simulated(find_check(cx, "emt_static_P1000", obs));
      if (!unit || !in_printed_units || *unit == 0) continue;
      const double ratio = *in_printed_units / *unit;
      for (std::size_t i = 0; i < 6; ++i)
        for (std::size_t j = i; j < 6; ++j)
          if (const auto v =
                  simulated(find_check(cx, "emt_static_P1000", "emt_" + std::to_string(i + 1) + std::to_string(j + 1) + "_d0 / (k / l)")))
            put(cx, q + "/" + std::to_string(i) + "/" + std::to_string(j),
                Ours{*v * ratio,
                     "our simulation (case emt_static_P1000, 1000 spheres, emt_ij_d0 / (k / l) times the case's ratio " + num(ratio) +
                         " of " + obs + " to emt_11_d0 / (k / l))",
                     "the case checks each measured element against the exact EMT (eq. 74) to 1e-12", true});
    }
  }
  // Table 14's whole box (div. 0): the case's observables of division 0 that carry no thesis formula.
  if (const auto* ck = find_check(cx, "table14_static_emt_W900", "cell_fraction_d0")) {
    for (const auto& c : cx.results)
      if (c.value("name", "") == "table14_static_emt_W900" && case_of_size(c, 900)) {
        const double phi = *simulated(ck);
        put(cx, "sim/table14/0/density",
            Ours{phi, "our simulation (case table14_static_emt_W900, 900 spheres, cell_fraction_d0)", "", true});
        put(cx, "sim/table14/0/N",
            Ours{900, "our simulation (case table14_static_emt_W900: the whole box holds the 900 spheres)", "", true});
        const auto a = cx.theory_value("thesis_parameters/radius");
        if (a) {
          const double v = 900 * 4.0 / 3.0 * M_PI * *a * *a * *a / phi;
          const Ours box{v, "our simulation (case table14_static_emt_W900: the box volume N (4/3) pi a^3 / cell_fraction_d0)", "", true};
          put(cx, "sim/table14/0/V_cell", box);
          put(cx, "sim/sec524/wall/volume", box);
        }
        if (const auto d = simulated(find_check(cx, "table14_static_emt_W900", "emt_corrected_deviation_d0")))
          put(cx, "sim/table14/0/max_deviation",
              Ours{100 * std::abs(*d), "our simulation (case table14_static_emt_W900, 100 |emt_corrected_deviation_d0|)", "", true});
      }
  }
}

void add_derived_ours(Context& cx) {
  // Table 23 prints 1 - estimate/imposed (its P_1000_x row against eqs. 175, 190, 199 shows it): the cases' thesis
  // formulas say so (-printed(...) / 100 against estimate/imposed - 1), so that add_results_ours gives ours in its sign.
  // Table 7: the error row is the deviation of each column's average from the ideal density (eq. 90, pi/(3 sqrt2)).
  const auto ideal = cx.theory_value("volume_fraction");
  for (const char* dir : {"x", "y", "z", "diagonal"}) {
    const std::string avg = std::string("sim/table7/average/") + dir;
    if (auto it = cx.ours.find(avg); it != cx.ours.end() && ideal)
      put(cx, std::string("sim/table7/error/") + dir,
          Ours{100 * std::abs(it->second.value / *ideal - 1),
               "derived from our simulation: 100 |our average (" + num(it->second.value) + ") / (pi/(3 sqrt2)) - 1|, eq. 90", "", true});
  }
  // Table 10: the decrease of the mean overlap from the initial one.
  for (const char* pk : {"w900", "w3840"}) {
    const std::string mean = std::string("sim/table10/") + pk + "/mean";
    if (auto it = cx.ours.find(mean); it != cx.ours.end())
      if (const auto d0 = cx.printed("sim/table10/initial_overlap"))
        put(cx, std::string("sim/table10/") + pk + "/decrease",
            Ours{100 * (1 - it->second.value / d0->value),
                 "derived from our simulation: 100 (1 - our mean overlap / the initial overlap, an input)", "", true});
  }
  // Table 23: the largest error of the wall rows and of the periodic rows.
  double wall = -1, periodic = -1;
  int nw = 0, np = 0;
  for (const auto& [path, o] : cx.ours) {
    static const std::regex row(R"(^sim/table23/([PW])_\d+_[xyz]/(bagi|bestfit|satake)$)");
    std::smatch m;
    if (!std::regex_match(path, m, row)) continue;
    (m[1] == "W" ? wall : periodic) = std::max(m[1] == "W" ? wall : periodic, std::abs(o.value));
    ++(m[1] == "W" ? nw : np);
  }
  if (nw == 18)
    put(cx, "sim/table23/wall_max_error",
        Ours{wall, "derived from our simulation: the largest |error| of our 18 wall rows of Table 23", "", true});
  if (np == 18)
    put(cx, "sim/table23/periodic_max_error",
        Ours{periodic, "derived from our simulation: the largest |error| of our 18 periodic rows of Table 23", "", true});
  // Fig. 29: the orders of magnitude the kinetic energy drops during the relaxation.
  if (const auto r = simulated(find_check(cx, "fig29_30_table10_relax_W900", "kinetic_energy / kinetic_energy_max")); r && *r > 0)
    put(cx, "sim/fig29/decay_orders",
        Ours{-std::log10(*r), "derived from our simulation (case fig29_30_table10_relax_W900): -log10(final / largest kinetic energy)", "",
             true});
  // Fig. 32: the potential over the kinetic energy of the static periodic run of 216 spheres.
  for (const auto& c : cx.results)
    if (c.value("name", "") == "fig32_energy_density_n216" && case_of_size(c, 216))
      if (const auto r = simulated(find_check(cx, "fig32_energy_density_n216", "kinetic_over_potential")); r && *r > 0)
        put(cx, "sim/fig32/pe_over_ke_order",
            Ours{1 / *r, "derived from our simulation (case fig32_energy_density_n216, 216 spheres): 1 / kinetic_over_potential", "",
                 true});
  // Sec. 4.1.1: time steps per second at dt = t_c / 50, with t_c of eq. 117 at the radius sec. 4.1.1 states.
  if (const auto tc = cx.theory_value("thesis_parameters/t_c_radius_1mm"))
    put(cx, "sim/sec411/steps_per_second",
        Ours{50 / *tc,
             "the exact theory: 1 / dt with dt = t_c / 50 and t_c = " + num(*tc) + " s (eq. 117, thesis_parameters/t_c_radius_1mm)", "",
             false});
  const theory::ThesisParameters tp = theory::thesis_parameters();
  const double a = tp.radius.get_d(), delta = tp.overlap.get_d();
  // Sec. 4.1.1: time steps per collision, t_c / dt of the engine's dt = "auto".
  if (const auto tc = cx.theory_value("thesis_parameters/t_c"), dt = cx.theory_value("thesis_parameters/dt"); tc && dt)
    for (const char* q : {"sim/sec411/steps_per_collision_min", "sim/sec411/steps_per_collision_max"})
      put(cx, q, Ours{*tc / *dt, "the exact theory: t_c / dt of grainproof's dt = t_c / 50 (thesis_parameters/t_c, dt)", "", false});
  // Sec. 4.2.1: eq. 130 for the factors the text names (n = 3, p = 2, q = 2).
  put(cx, "sim/sec421/minimum_N",
      Ours{static_cast<double>(theory::periodic_sphere_count({3, 2, 2})), "the exact theory: eq. 130, 4 n p q for n = 3, p = 2, q = 2", "",
           false});
  // Sec. 4.3: radius over overlap of the thesis parameters (Table 15).
  put(cx, "sim/sec43/radius_over_overlap", Ours{a / delta, "the exact theory: a / delta of the thesis parameters (Table 15)", "", false});
  // Sec. 5.2.1: the 1584-sphere wall packing (n, p, q = 12, 6, 6) with the walls of eqs. 138-140.
  {
    const auto w = theory::wall_packing({12, 6, 6}, tp.radius, tp.overlap);
    put(cx, "sim/sec521/moving_average/overall_volume_fraction",
        Ours{w.volume_fraction.to_double(), "the exact theory: N (4/3) pi a^3 / V of the wall packing n, p, q = 12, 6, 6 (eqs. 138-141)",
             "", false});
  }
  // Periodic boxes (eqs. 127-130): the 216-sphere packing of sec. 5.2.3 (n = 6, p = 3 and q = N / (4 n p) = 3) and the
  // 1000-sphere packing of sec. 5.2.4; its energy at the energy density of eq. 146.
  {
    const auto p216 = theory::periodic_packing({6, 3, 3}, tp.radius, tp.overlap);
    const char* walls[] = {"sim/eq143/p_rightwall", "sim/eq143/p_backwall", "sim/eq143/p_topwall"};
    for (int k = 0; k < 3; ++k)
      put(cx, walls[k],
          Ours{p216.box[k].to_double(),
               "the exact theory: the box length of the periodic packing n, p, q = 6, 3, 3 (eqs. 127-129; q = N / (4 n p))", "", false});
    put(cx, "sim/eq143/volume",
        Ours{p216.volume.to_double(), "the exact theory: the box volume of the periodic packing n, p, q = 6, 3, 3", "", false});
    if (const auto u = cx.theory_value("thesis_parameters/energy_density"))
      put(cx, "sim/fig32/potential_energy",
          Ours{*u * p216.volume.to_double(), "the exact theory: the energy density of eq. 146 times the box volume of n, p, q = 6, 3, 3",
               "", false});
    const auto p1000 = theory::periodic_packing({10, 5, 5}, tp.radius, tp.overlap);
    put(cx, "sim/sec524/periodic/volume",
        Ours{p1000.volume.to_double(), "the exact theory: the box volume of the periodic packing n, p, q = 10, 5, 5 (eqs. 127-129)", "",
             false});
  }
  // Sec. 5.3 (the compression run P_1000_x, 1000 spheres): the packing length (eq. 127, n l) and the whole box's
  // eps_11 of each definition (the case records no other element of the tensors of eqs. 173-199).
  {
    const auto p1000 = theory::periodic_packing({10, 5, 5}, tp.radius, tp.overlap);
    const double L = p1000.box[0].to_double();
    put(cx, "sim/sec531/packing_length",
        Ours{L, "the exact theory: the box length n l of the periodic packing n = 10 (eq. 127)", "", false});
    const auto u = cx.printed("sim/sec531/wall_displacement");
    struct Def {
      const char* observable;
      std::vector<std::string> paths;
      const char* product;
      const char* percent;
    };
    const std::vector<Def> defs = {
        {"strain_bagi_11", {"sim/eq173/0/0", "sim/eq175/0/0"}, "sim/sec531/eps11_times_length", "sim/sec531/agreement"},
        {"strain_bestfit_11",
         {"sim/eq188/0/0", "sim/eq190/0/0", "sim/eq187/0", "sim/eq186/0/3"},
         "sim/sec532/eps11_times_length",
         "sim/sec532/deviation"},
        {"strain_satake_11", {"sim/eq199/0/0"}, "sim/sec533/eps11_times_length", "sim/sec533/agreement"}};
    for (const auto& c : cx.results) {
      if (c.value("name", "") != "table23_P_1000_x" || !case_of_size(c, 1000)) continue;
      for (const auto& d : defs) {
        const auto e = simulated(find_check(cx, "table23_P_1000_x", d.observable));
        if (!e) continue;
        const std::string what = std::string("our simulation (case table23_P_1000_x, 1000 spheres, ") + d.observable + ", the whole box)";
        for (const auto& p : d.paths) put(cx, p, Ours{*e, what, "", true});
        put(cx, d.product, Ours{*e * L, what + " times the packing length " + num(L), "", true});
        if (u)
          put(cx, d.percent,
              Ours{100 * std::abs(std::abs(*e) * L / u->value - 1), "100 | |eps_11| L / wall displacement - 1 | of " + what, "", true});
      }
    }
  }
  // Sec. 5.2.4: the density correction phi_lattice / phi of our wall packing; eq. 150's diagonal is Table 14's div. 0.
  if (auto it = cx.ours.find("sim/sec524/wall/volume_fraction"); it != cx.ours.end())
    if (const auto lattice = cx.theory_value("periodic_volume_fraction"))
      put(cx, "sim/sec524/wall/density_correction",
          Ours{*lattice / it->second.value,
               "derived from our simulation: the exact lattice fraction (with overlaps) over our wall packing's " + num(it->second.value),
               "", true});
  for (int k = 0; k < 3; ++k)
    if (auto it = cx.ours.find("sim/table14/0/n" + std::string(4, static_cast<char>('1' + k))); it != cx.ours.end())
      put(cx, "sim/eq150/" + std::to_string(k) + "/" + std::to_string(k), it->second);
  // Sec. 6.1: the test packing's deviation from the ideal density; sec. 6.1.4 restates sec. 5.2.4's static deviation.
  if (auto it = cx.ours.find("sim/sec521/moving_average/overall_volume_fraction"); it != cx.ours.end() && ideal)
    put(cx, "sim/sec521/moving_average/overall_deviation",
        Ours{100 * (1 - it->second.value / *ideal),
             "the exact theory: 100 (1 - the wall packing's " + num(it->second.value) + " / (pi/(3 sqrt2)))", "", false});
  if (auto it = cx.ours.find("sim/sec524/periodic/static_max_deviation"); it != cx.ours.end())
    put(cx, "sim/sec614/periodic_static_accuracy", it->second);
  // Table 9 (relaxed wall packing, 900 spheres): our run records each row's squared distance from the exact normal,
  // not the components; ours is the exact normal, with that distance.
  for (const auto& [q, idx] : cx.by_quantity) {
    if (q.rfind("sim/table9/", 0) != 0) continue;
    const std::string to = cx.entries[idx.front()].value("compare_to", "");
    if (to.empty()) continue;
    std::string measured = "not recorded";
    for (const auto& c : cx.results)
      if (c.value("name", "") == "table9_contact_network_W900" && case_of_size(c, 900))
        for (const auto& ck : checks_of(c))
          if (ck.value("observable", "").find("theory('" + to + "/0')") != std::string::npos)
            if (const auto e = simulated(&ck)) measured = num(std::sqrt(*e));
    for (std::size_t k = 0; k < 3; ++k)
      if (const auto v = cx.theory_value(to + "/" + std::to_string(k)))
        put(cx, q + "/" + std::to_string(k),
            Ours{*v,
                 "the exact normal " + to +
                     "; our relaxed run (case table9_contact_network_W900, 900 spheres) records only its distance from it, " + measured +
                     ", not the components",
                 "", false});
  }
  // Tables 11, 12 (static periodic, 1000 spheres): our normals are the exact ones to the measured error.
  const char* listings[][3] = {{"sim/table11/", "normals_A", "0"}, {"sim/table12/", "normals_B", "1"}};
  for (const auto& l : listings) {
    double err = -1;
    std::string case_name;
    for (const auto& c : cx.results)
      if (c.value("name", "") == "tables11_12_contact_network_P1000" && case_of_size(c, 1000))
        for (std::size_t k = 0; k + 1 < checks_of(c).size(); ++k)
          if (checks_of(c)[k].value("observable", "") == "sphere_layer_B" && simulated(&checks_of(c)[k]) == std::stod(l[2]))
            err = simulated(&checks_of(c)[k + 1]).value_or(-1);  // its sphere_normal_error
    if (err < 0) continue;
    for (const auto& [q, idx] : cx.by_quantity) {
      if (q.rfind(l[0], 0) != 0) continue;
      const std::string to = cx.entries[idx.front()].value("compare_to", "");
      for (std::size_t k = 0; k < 3 && !to.empty(); ++k)
        if (const auto v = cx.theory_value(to + "/" + std::to_string(k)))
          put(cx, q + "/" + std::to_string(k),
              Ours{*v,
                   "the exact normal " + to +
                       " (our static run of 1000 spheres, case tables11_12_contact_network_P1000, gives it to a squared error of " +
                       num(err) + ")",
                   "", false});
    }
  }
  // Table 19: the exact relative displacements of the thesis' pairs (theory table19_prediction).
  if (const nlohmann::json* t = theory::resolve_path(cx.theory, "table19_prediction/delta_u"); t && t->is_array())
    for (const auto& row : *t)
      for (std::size_t k = 0; k < row.at("delta_u").size(); ++k)
        put(cx, "sim/table19/" + row.at("edge").get<std::string>() + "/du/" + std::to_string(k),
            Ours{std::stod(row["delta_u"][k].at("decimal").get<std::string>()),
                 "the exact prediction of the theory (table19_prediction: Delta u of the pair under the imposed field)", "", false});
}

}  // namespace grainproof::report::thesis_detail
