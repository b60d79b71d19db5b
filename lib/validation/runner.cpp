#include "lib/validation/runner.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "lib/analysis/bagi.hpp"
#include "lib/analysis/satake.hpp"
#include "lib/analysis/selection.hpp"
#include "lib/analysis/strain_bestfit.hpp"
#include "lib/dem/engine.hpp"
#include "lib/io/scene.hpp"
#include "lib/validation/engine_points.hpp"
#include "lib/validation/expression.hpp"
#include "lib/validation/observables_walls.hpp"
#include "lib/validation/observables_static.hpp"
#include "lib/validation/observables_extreme.hpp"
#include "theory/exact/expr.hpp"
#include "theory/output/document.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::validation {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The exact theory for the run's radius and overlap (the quantities in units of l, k/l do not depend on
// k, density or dashpot; paths under thesis_parameters/ are the thesis' SI values and are refused).
const nlohmann::json& theory_for(double radius, double overlap) {
  static std::map<std::pair<double, double>, nlohmann::json> cache;
  auto it = cache.find({radius, overlap});
  if (it != cache.end()) return it->second;
  theory::ThesisParameters p = theory::thesis_parameters();
  p.radius = mpq_class(radius);    // the scene's IEEE double, exactly
  p.overlap = mpq_class(overlap);
  return cache.emplace(std::pair{radius, overlap}, theory::theory_document(p)).first->second;
}

std::string theory_decimal(const nlohmann::json& doc, const std::string& path) {
  if (path.rfind("thesis_parameters", 0) == 0)
    throw std::invalid_argument("theory('" + path + "'): thesis_parameters/ holds the thesis' SI values; write the formula with the run variables k, delta, a, l");
  const nlohmann::json* node = theory::resolve_path(doc, path);
  if (!node) throw std::invalid_argument("theory('" + path + "'): no such quantity in the theory document (theory/CONVENTIONS.md)");
  if (node->is_number()) return nlohmann::json(*node).dump();
  if (!node->is_object() || !node->contains("exact") || !(*node)["exact"].is_string())
    throw std::invalid_argument("theory('" + path + "'): not an exact number {exact, value, decimal}");
  return exact::parse_exact_expression((*node)["exact"].get<std::string>()).decimal(60);
}

// The thesis' printed value: the last entry with this quantity printed as a plain decimal (e.g. "43.35"
// rather than the quotient "6.48e-5/1.49e-6"), else the last one that evaluates.
// A printed matrix or vector is indexed by trailing path components: printed('sim/eq156/0/0').
std::string printed_decimal(const std::string& path) {
  std::string quantity = path;
  std::vector<std::size_t> index;  // trailing integer components, outermost first
  while (true) {
    const std::size_t slash = quantity.rfind('/');
    if (slash == std::string::npos || slash + 1 == quantity.size() ||
        quantity.find_first_not_of("0123456789", slash + 1) != std::string::npos || !theory::thesis_printed(quantity).empty())
      break;
    index.insert(index.begin(), static_cast<std::size_t>(std::stoul(quantity.substr(slash + 1))));
    quantity.erase(slash);
  }
  auto entries = theory::thesis_printed(quantity);
  if (entries.empty()) throw std::invalid_argument("printed('" + path + "'): verify/thesis-printed.json has no entry with this quantity");
  if (!index.empty()) {
    for (auto& e : entries) {
      for (const std::size_t i : index) {
        if (!e.is_array() || i >= e.size())
          throw std::invalid_argument("printed('" + path + "'): the printed value of '" + quantity + "' has no element " + std::to_string(i) + " there");
        nlohmann::json sub = e[i];
        e = std::move(sub);
      }
    }
  }
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (it->is_string() && exact::is_decimal_literal(it->get<std::string>())) return it->get<std::string>();
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (it->is_string()) return exact::parse_exact_expression(it->get<std::string>()).decimal(40);
  throw std::invalid_argument("printed('" + path + "'): the printed value is not a number");
}

template <class T>
std::string digits_of(const T& x) {
  std::ostringstream os;
  os << std::setprecision(std::numeric_limits<T>::digits10 + 2) << x;
  return os.str();
}

// The scene text with the case's overrides (and the sweep value) applied; "load.key" sets every [[load]].
std::string scene_text(const std::string& file, const nlohmann::json& overrides) {
  toml::table root;
  try {
    root = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(file + ": TOML syntax error: " + std::string(e.description()));
  }
  for (const auto& [key, value] : overrides.items()) {
    const auto dot = key.find('.');
    const std::string table = key.substr(0, dot), name = key.substr(dot + 1);
    auto set = [&](toml::table& t) {
      if (value.is_string()) t.insert_or_assign(name, value.get<std::string>());
      else if (value.is_boolean()) t.insert_or_assign(name, value.get<bool>());
      else if (value.is_number_integer()) t.insert_or_assign(name, value.get<long long>());
      else t.insert_or_assign(name, value.get<double>());
    };
    if (table == "load") {
      toml::array* loads = root["load"].as_array();
      if (!loads) throw std::invalid_argument(file + ": override " + key + ": the scene has no [[load]]");
      for (auto& l : *loads) set(*l.as_table());
    } else {
      if (!root.contains(table)) root.insert(table, toml::table{});
      toml::table* t = root[table].as_table();
      if (!t) throw std::invalid_argument(file + ": override " + key + ": " + table + " is not a table");
      set(*t);
    }
  }
  std::ostringstream os;
  os << root;
  return os.str();
}

struct Sample {
  double t;
  std::array<double, 3> L;  // box lengths
};

template <class T>
struct Measured {
  std::map<std::string, T> values;  // observables and run variables
};

// At most `keep` rows of a series, evenly spaced, the first and the last kept (a report plots them).
Series thinned(Series s, std::size_t keep = 201) {
  if (s.rows.size() <= keep) return s;
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < keep; ++i) out.push_back(s.rows[i * (s.rows.size() - 1) / (keep - 1)]);
  s.rows = std::move(out);
  return s;
}

// Least-squares slope of y against x.
template <class T>
T slope(const std::vector<T>& x, const std::vector<T>& y) {
  const T n(static_cast<double>(x.size()));
  T sx(0), sy(0);
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i];
  const T mx = sx / n, my = sy / n;
  T sxy(0), sxx(0);
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxy / sxx;
}

// ---- Table 23 strain observables (sec. 5.3, Table 23): reference = the state before the first step,
// current = the final state, both as the engine's wrapped positions (what a snapshot file holds).

// Which strain observables a case asks for (only those are computed: the tessellations of a large
// packing are not free). Names: strain_{bagi,bestfit,satake}_{11,22,33}[_center], bestfit_lever_kk[_center].
struct StrainWants {
  bool bagi = false, satake = false, bestfit = false, any = false;
};
StrainWants strain_wants(const Case& c) {
  StrainWants w;
  for (const auto& ck : c.checks)
    for (const std::string* f : {&ck.observable, &ck.reference, &ck.thesis}) {
      w.bagi = w.bagi || f->find("strain_bagi_") != std::string::npos;
      w.satake = w.satake || f->find("strain_satake_") != std::string::npos || f->find("satake_identity_") != std::string::npos;
      w.bestfit = w.bestfit || f->find("strain_bestfit_") != std::string::npos || f->find("bestfit_lever_") != std::string::npos;
      w.any = w.any || f->find("strain_imposed") != std::string::npos;
    }
  w.any = w.any || w.bagi || w.satake || w.bestfit;
  return w;
}


// The B sublattice of a perfect HCP reference (theory/hcp/lattice.hpp: B = A + hcp_b_offset, whose in-plane
// part is (a1 + a2)/3): the in-plane class round(3 alpha) mod 3 of alpha a1 + beta a2 = x - x_0, a1 = (l, 0),
// a2 = (l/2, sqrt3 l/2). An HCP has two classes c and c + 1 (mod 3): the second is B. Throws if the reference
// is not such a crystal (then the best-fit lever has no meaning).
template <class T>
std::vector<char> b_sublattice(const analysis::PointSet<T>& ps, double l) {
  const std::size_t N = ps.size();
  std::vector<int> cls(N);
  bool seen[3] = {false, false, false};
  const double s3 = std::sqrt(3.0);
  for (std::size_t p = 0; p < N; ++p) {
    const auto d = analysis::minimum_image(ps, math::Vec3<T>(ps.position[p] - ps.position[0]));
    const double y = static_cast<double>(d[1]) / l, x = static_cast<double>(d[0]) / l;
    const double beta = 2 * y / s3, alpha = x - beta / 2;
    const double c3 = 3 * alpha;
    // the classes are 1 apart in 3 alpha: 0.1 accepts a relaxed packing (a wall HCP: displacements < 1e-3 l)
    if (std::abs(c3 - std::round(c3)) > 0.1 || std::abs(3 * beta - std::round(3 * beta)) > 0.1)
      throw std::invalid_argument("strain observables: sphere " + std::to_string(p + 1) + " is not within 0.03 l of an HCP site of the reference (the best-fit lever needs the crystal)");
    cls[p] = ((static_cast<long>(std::llround(c3)) % 3) + 3) % 3;
    seen[cls[p]] = true;
  }
  const int present = seen[0] + seen[1] + seen[2];
  if (present != 2) throw std::invalid_argument("strain observables: the reference has " + std::to_string(present) + " in-plane site classes, an HCP has 2");
  int a = 0;
  while (!(seen[a] && seen[(a + 1) % 3])) ++a;  // A = c, B = c + 1 (mod 3)
  std::vector<char> b(N);
  for (std::size_t p = 0; p < N; ++p) b[p] = cls[p] == (a + 1) % 3;
  return b;
}

// The strain observables of one selection (suffix "" or "_center").
template <class T>
void strain_observables(const StrainWants& w, const analysis::PointSet<T>& ref, const analysis::PointSet<T>& cur,
                        const analysis::Selection& sel, const std::string& suffix, const T& l, std::map<std::string, T>& vars,
                        RunRecord& rec) {
  static const char* kk[3] = {"11", "22", "33"};
  auto put = [&](const std::string& name, const math::Mat3<T>& e) {
    for (std::size_t k = 0; k < 3; ++k) vars["strain_" + name + "_" + kk[k] + suffix] = e(k, k);
  };
  if (w.bagi) {
    auto t = Clock::now();
    const analysis::BagiSystem<T> bagi(ref, sel);  // eq. (21)
    put("bagi", bagi.strain(bagi.displacement_to(cur)).symmetric);
    rec.stages.push_back({"strain bagi" + suffix + " (Delaunay, eq. 21)", since(t), 0});
  }
  if (w.satake) {
    auto t = Clock::now();
    const analysis::SatakeSystem<T> satake(ref, sel);  // eq. (56)
    put("satake", satake.strain(satake.displacement_to(cur)).symmetric);
    // (sum l (x) h)_kk / V: 1 for the whole periodic box; below 1 where faces are dropped (hull, selection edge)
    const math::Mat3<T> lh = satake.branch_dual_sum();
    for (std::size_t k = 0; k < 3; ++k) vars["satake_identity_" + std::string(kk[k]) + suffix] = lh(k, k) / satake.volume();
    rec.stages.push_back({"strain satake" + suffix + " (power diagram, eq. 56)", since(t), 0});
  }
  if (w.bestfit) {
    auto t = Clock::now();
    const auto in = analysis::select(ref, sel);
    const auto disp = analysis::displacements(ref, cur);
    put("bestfit", analysis::bestfit_translations(ref, disp.u, in).symmetric);  // eqs. (30)-(33)
    // Lever of the internal shift: u = E x + s [p in B] gives, by eqs. (30)-(33), e = E + s (x) A^-1 g with
    // g = sum_{p in B, selected} (x_p - xbar), A = sum (x_p - xbar)(x_p - xbar)^T; so e_kk = E_kk + s_k lever_k / l
    // with lever = l A^-1 g (dimensionless, a property of the reference positions alone).
    const auto b = b_sublattice(ref, static_cast<double>(l));
    math::Vec3<T> xm;
    std::size_t n = 0;
    for (std::size_t p = 0; p < ref.size(); ++p)
      if (in[p]) xm += ref.position[p], ++n;
    xm /= T(static_cast<long>(n));
    math::Mat3<T> A;
    math::Mat<T, 3, 1> g;
    for (std::size_t p = 0; p < ref.size(); ++p) {
      if (!in[p]) continue;
      const math::Vec3<T> x = ref.position[p] - xm;
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) A(i, j) += x[i] * x[j];
        if (b[p]) g(i, 0) += x[i];
      }
    }
    const auto lever = analysis::solve3(A, g, "best-fit lever");
    for (std::size_t k = 0; k < 3; ++k) vars["bestfit_lever_" + std::string(kk[k]) + suffix] = l * lever(k, 0);
    rec.stages.push_back({"strain bestfit" + suffix + " (eqs. 30-33)", since(t), 0});
  }
}

// ---- Contact-network observables (Tables 9-12, Table 10, Figs. 29-30): measured on the final state.
// Names: contacts_min/contacts_max (sphere-sphere contacts per sphere), pair_contacts, overlap_mean,
// spheres_A/spheres_B, normal_error_max, force_imbalance_max, stress_pairs_kk, stress_walls_kk, and with the
// run variable sphere = ID (the thesis' 1-based number): sphere_contacts, sphere_layer_B, sphere_normal_error,
// sphere_overlap_mean, sphere_overlap_spread.
bool wants_contacts(const Case& c) {
  static const char* names[] = {"contacts_m", "pair_contacts", "overlap_mean", "spheres_A", "spheres_B", "normal_error",
                                "force_imbalance", "stress_pairs_", "stress_walls_", "sphere_"};
  for (const auto& ck : c.checks)
    for (const std::string* f : {&ck.observable, &ck.reference, &ck.thesis})
      for (const char* n : names)
        if (f->find(n) != std::string::npos) return true;
  return false;
}

// The twelve exact normals of a sphere in layer A or B (theory normals_A / normals_B, eqs. 66-67) as doubles:
// each is the exact value correctly rounded, so comparing in double adds at most an ulp.
std::vector<std::array<double, 3>> theory_normals(const nlohmann::json& doc, const std::string& which) {
  std::vector<std::array<double, 3>> out;
  for (const auto& n : doc.at(which)) out.push_back({n[0].at("value").get<double>(), n[1].at("value").get<double>(), n[2].at("value").get<double>()});
  return out;
}

// max over the measured normals of the distance to the nearest exact normal of the set (each exact normal used once)
double normal_set_error(const std::vector<std::array<double, 3>>& measured, const std::vector<std::array<double, 3>>& exact) {
  if (measured.size() != exact.size()) return std::numeric_limits<double>::infinity();
  std::vector<char> used(exact.size(), 0);
  double worst = 0;
  for (const auto& m : measured) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t bi = 0;
    for (std::size_t e = 0; e < exact.size(); ++e) {
      if (used[e]) continue;
      const double d = std::hypot(m[0] - exact[e][0], m[1] - exact[e][1], m[2] - exact[e][2]);
      if (d < best) best = d, bi = e;
    }
    used[bi] = 1;
    worst = std::max(worst, best);
  }
  return worst;
}

template <class T>
void contact_observables(const Case& c, const dem::Engine<T>& engine, std::map<std::string, T>& vars, RunRecord& rec) {
  using std::abs;
  using std::sqrt;
  auto t = Clock::now();
  const std::size_t N = engine.size();
  const auto cs = engine.contacts();
  const T V = engine.volume(), k = T(engine.spec().material.stiffness), delta = T(engine.spec().overlap);
  const nlohmann::json& doc = theory_for(dem::to_double(engine.radius()), engine.spec().overlap);
  const auto nA = theory_normals(doc, "normals_A"), nB = theory_normals(doc, "normals_B");
  std::vector<std::vector<std::array<double, 3>>> normals(N);  // from the sphere towards its neighbour
  std::vector<std::vector<T>> overlaps(N);
  std::vector<math::Vec3<T>> net(N);
  const auto lo = engine.box_low(), hi = engine.box_high();
  math::Vec3<T> centre;
  for (std::size_t q = 0; q < 3; ++q) centre[q] = (lo[q] + hi[q]) / T(2);
  math::Mat3<T> pairs, walls;
  T sum_overlap(0);
  long long npairs = 0;
  for (const auto& ct : cs) {
    const math::Vec3<T> f_on_i = ct.normal * (-ct.force);  // force positive = repulsive, normal from i to j
    net[ct.i] += f_on_i;
    if (ct.j >= 0) {
      const auto j = static_cast<std::size_t>(ct.j);
      net[j] -= f_on_i;
      const std::array<double, 3> n{dem::to_double(ct.normal[0]), dem::to_double(ct.normal[1]), dem::to_double(ct.normal[2])};
      normals[ct.i].push_back(n);
      normals[j].push_back({-n[0], -n[1], -n[2]});
      overlaps[ct.i].push_back(ct.overlap), overlaps[j].push_back(ct.overlap);
      sum_overlap += ct.overlap, ++npairs;
      for (std::size_t p = 0; p < 3; ++p)
        for (std::size_t q = 0; q < 3; ++q) pairs(p, q) += ct.branch_length * ct.normal[p] * f_on_i[q];  // eq. (11): l = x_j - x_i, F on i
    } else {
      // equilibrium: sum_i x_i (x) F_i = 0 gives sum_pairs l (x) F_on_i = sum_wall contacts x_i (x) F_wall on i
      const math::Vec3<T> x = engine.wrapped_position(ct.i) - centre;
      for (std::size_t p = 0; p < 3; ++p)
        for (std::size_t q = 0; q < 3; ++q) walls(p, q) += x[p] * f_on_i[q];
    }
  }
  std::size_t cmin = N ? std::numeric_limits<std::size_t>::max() : 0, cmax = 0;
  long long inA = 0, inB = 0;
  double nerr = 0;
  T fmax(0);
  std::vector<int> layer(N, -1);  // 0 = A, 1 = B, -1: not a full set of 12 matching either
  for (std::size_t i = 0; i < N; ++i) {
    cmin = std::min(cmin, normals[i].size()), cmax = std::max(cmax, normals[i].size());
    const T f = sqrt(dot(net[i], net[i])) / (k * delta);
    if (f > fmax) fmax = f;
    if (normals[i].size() != 12) continue;
    const double eA = normal_set_error(normals[i], nA), eB = normal_set_error(normals[i], nB);
    layer[i] = eA < eB ? 0 : 1;
    (eA < eB ? inA : inB) += 1;
    nerr = std::max(nerr, std::min(eA, eB));
  }
  vars["contacts_min"] = T(static_cast<double>(cmin)), vars["contacts_max"] = T(static_cast<double>(cmax));
  vars["pair_contacts"] = T(static_cast<double>(npairs));
  vars["overlap_mean"] = npairs ? T(sum_overlap / T(static_cast<double>(npairs))) : T(0);
  vars["spheres_A"] = T(static_cast<double>(inA)), vars["spheres_B"] = T(static_cast<double>(inB));
  vars["normal_error_max"] = T(nerr);
  vars["force_imbalance_max"] = fmax;
  static const char* kk[3] = {"11", "22", "33"};
  for (std::size_t q = 0; q < 3; ++q) {
    vars["stress_pairs_" + std::string(kk[q])] = pairs(q, q) / V;
    vars["stress_walls_" + std::string(kk[q])] = walls(q, q) / V;
  }
  const auto s = vars.find("sphere");
  if (s != vars.end()) {
    const double id = dem::to_double(s->second);
    if (!(id >= 1 && id <= static_cast<double>(N)) || id != std::floor(id))
      throw std::invalid_argument(c.path + ": run variable sphere = " + digits_of(id) + ": must be a sphere number 1.." + std::to_string(N) + " (the thesis' numbering)");
    const auto i = static_cast<std::size_t>(id) - 1;
    const auto& ov = overlaps[i];
    vars["sphere_contacts"] = T(static_cast<double>(ov.size()));
    if (layer[i] < 0)
      throw std::invalid_argument(c.path + ": sphere " + std::to_string(i + 1) + " has " + std::to_string(ov.size()) + " sphere contacts, not the 12 of an HCP site: sphere_layer_B is undefined");
    vars["sphere_layer_B"] = T(static_cast<double>(layer[i]));
    vars["sphere_normal_error"] = T(normal_set_error(normals[i], layer[i] ? nB : nA));
    T mean(0), var(0);
    for (const T& o : ov) mean += o;
    mean /= T(static_cast<double>(ov.size()));
    for (const T& o : ov) var += (o - mean) * (o - mean);
    vars["sphere_overlap_mean"] = mean;
    vars["sphere_overlap_spread"] = sqrt(var / T(static_cast<double>(ov.size())));  // population standard deviation
  }
  rec.stages.push_back({"contact network (" + std::to_string(cs.size()) + " contacts)", since(t), 0});
}

template <class T>
void run_in(const Case& c, const io::Scene& sc, const dem::SystemSpec& spec, RunRecord& rec, std::map<std::string, T>& vars) {
  using std::sqrt;
  auto t0 = Clock::now();
  dem::SystemSpec unloaded = spec;  // a [relax] phase runs without the loads; they start after it (as io::run_scene)
  if (sc.relax.enabled) unloaded.loads.clear();
  dem::Engine<T> engine(unloaded);
  rec.stages.push_back({"engine setup (packing, neighbour list, initial forces)", since(t0), 0});
  rec.N = static_cast<long long>(engine.size());
  rec.dt = dem::to_double(engine.dt());
  const T a = engine.radius(), l = engine.branch(), delta = T(spec.overlap), k = T(spec.material.stiffness);
  const T V0 = engine.volume();
  vars["k"] = k, vars["delta"] = delta, vars["a"] = a, vars["l"] = l, vars["m"] = engine.mass();
  vars["N"] = T(static_cast<double>(engine.size())), vars["V0"] = V0, vars["dt"] = engine.dt();
  // sphere volume over box volume, as summary.json and the thesis' ene files (overlaps not subtracted)
  vars["volume_fraction"] = T(static_cast<double>(engine.size())) * T(4) / T(3) * dem::pi<T>() * a * a * a / V0;
  const long long steps = std::llround(sc.duration / rec.dt);
  if (!c.dynamics) {
    static_observables(c, engine, vars, rec);  // the initial state (volume fraction, static EMT)
    if (c.measure_saving) {
      auto t1 = Clock::now();
      engine.advance(steps);
      rec.saving_seconds = since(t1);
      rec.saving_steps = steps;
      rec.stages.push_back({"dynamics (timed for the saving only; no observable uses it)", rec.saving_seconds, steps});
    }
    return;
  }
  if (sc.relax.enabled) {
    // sec. 5.2.2, Figs. 29-30: relax (the dashpot of eq. 117 damps the initial overlaps' imbalance at the
    // walls) until E_kin < relax.kinetic_energy_below, checked every relax.check_every, or relax.time_limit.
    auto tr = Clock::now();
    const long long every = sc.relax.check_every > 0 ? std::max<long long>(1, std::llround(sc.relax.check_every / rec.dt)) : 100;
    const long long limit = std::llround(sc.relax.time_limit / rec.dt);
    vars["potential_energy_initial"] = engine.potential_energy();
    T ke_max = engine.kinetic_energy();
    long long done = 0;
    bool calm = false;
    Series energies{{"t", "E_kin", "E_pot"}, {}};
    auto record = [&] { energies.rows.push_back({dem::to_double(engine.time()), dem::to_double(engine.kinetic_energy()), dem::to_double(engine.potential_energy())}); };
    record();
    while (done < limit) {
      const long long n = std::min(every, limit - done);
      engine.advance(n);
      done += n;
      const T ke = engine.kinetic_energy();
      if (ke > ke_max) ke_max = ke;
      record();
      if (dem::to_double(ke) < sc.relax.kinetic_energy_below) {
        calm = true;
        break;
      }
    }
    vars["relaxed"] = T(calm ? 1.0 : 0.0);
    vars["relax_time"] = engine.time();
    vars["relax_kinetic_energy_below"] = T(sc.relax.kinetic_energy_below);
    vars["kinetic_energy_max"] = ke_max;
    rec.stages.push_back({"relaxation", since(tr), done});
    rec.series.emplace_back("relaxation", thinned(std::move(energies)));
    if (!spec.loads.empty()) {  // eq. 119 from the end of the relaxation: load.start counts from there
      std::vector<dem::Load> loads = spec.loads;
      for (auto& ld : loads) ld.start += dem::to_double(engine.time());
      engine.set_loads(std::move(loads));
    }
  }
  const double t_run0 = dem::to_double(engine.time());  // start of the run phase (0 without [relax])
  const int ns = c.samples;
  std::vector<T> eps, sxx, syy, szz;
  T ke_over_pe(0);
  int load_axis = spec.loads.size() == 1 ? spec.loads[0].axis : -1;
  const T L0 = load_axis >= 0 ? V0 * T(0) + T(engine.box_high()[load_axis] - engine.box_low()[load_axis]) : T(0);
  const double load_end = load_axis >= 0 ? t_run0 + spec.loads[0].start + spec.loads[0].period / 2 : 0.0;
  Series energies{{"t", "E_kin", "E_pot"}, {}};
  auto sample = [&] {
    const T ep = engine.potential_energy(), ek = engine.kinetic_energy();
    if (ns > 1) energies.rows.push_back({dem::to_double(engine.time()), dem::to_double(ek), dem::to_double(ep)});
    if (ep > T(0) && ek / ep > ke_over_pe) ke_over_pe = ek / ep;
    if (load_axis >= 0) {
      const double t = dem::to_double(engine.time());
      if (t >= t_run0 + spec.loads[0].start - 1e-15 && t <= load_end * (1 + 1e-12)) {
        const T L = engine.box_high()[load_axis] - engine.box_low()[load_axis];
        const auto s = engine.stress();
        eps.push_back((L - L0) / L0);  // imposed strain: -(amplitude displacement)/L, tension positive
        sxx.push_back(s(0, 0)), syy.push_back(s(1, 1)), szz.push_back(s(2, 2));
      }
    }
  };
  const StrainWants sw = strain_wants(c);
  std::optional<analysis::PointSet<T>> strain_ref;
  if (sw.any || wants_wall_observables(c)) strain_ref = engine_points(engine);  // the reference: the state before the first step
  auto t1 = Clock::now();
  sample();
  long long done = 0;
  for (int i = 1; i < ns; ++i) {
    const long long target = steps * i / (ns - 1);
    engine.advance(target - done);
    done = target;
    sample();
  }
  rec.stages.push_back({"dynamics", since(t1), steps});
  if (ns > 1) rec.series.emplace_back("samples", thinned(std::move(energies)));
  if (!eps.empty()) {
    Series ss{{"strain", "sigma_11", "sigma_22", "sigma_33"}, {}};
    for (std::size_t i = 0; i < eps.size(); ++i)
      ss.rows.push_back({dem::to_double(eps[i]), dem::to_double(sxx[i]), dem::to_double(syy[i]), dem::to_double(szz[i])});
    rec.series.emplace_back("stress_strain", thinned(std::move(ss)));
  }
  rec.steps = static_cast<long long>(engine.steps());  // the relaxation included
  const T V = engine.volume();
  vars["potential_energy"] = engine.potential_energy();
  vars["kinetic_energy"] = engine.kinetic_energy();
  vars["energy_density"] = engine.potential_energy() / V;
  vars["kinetic_over_potential"] = ke_over_pe;
  if (wants_contacts(c)) contact_observables(c, engine, vars, rec);
  // extension point: observables computed in their own files (lib/validation/observables_*.hpp), one call each
  wall_observables(c, strain_ref ? &*strain_ref : nullptr, engine, vars, rec);
  static_observables(c, engine, vars, rec);  // Table 7, Table 14, eqs. 148-151, 156-158, Tables 9-12 rows
  if (load_axis >= 0) {
    if (eps.size() < 3) throw std::invalid_argument(c.path + ": setup.samples: fewer than 3 samples during the loading half period");
    vars["L0"] = L0;
    vars["slope_11"] = slope(eps, sxx), vars["slope_22"] = slope(eps, syy), vars["slope_33"] = slope(eps, szz);
  }
  if (sw.any) {
    if (load_axis < 0) throw std::invalid_argument(c.path + ": strain observables need a scene with exactly one [[load]] (the imposed strain)");
    // the imposed strain of eq. 119 after its half period, from the boundary's actual final position (the last
    // step may fall up to dt/2 short of the half period: -amplitude/L0 would then be off by (pi dt/period)^2)
    vars["strain_imposed"] = (T(engine.box_high()[load_axis] - engine.box_low()[load_axis]) - L0) / L0;
    if (t_run0 + sc.duration < load_end * (1 - 1e-12))
      throw std::invalid_argument(c.path + ": strain observables: run.duration = " + digits_of(sc.duration) +
                                  " ends before the load's half period (" + digits_of(load_end - t_run0) + " s): the imposed strain is not reached");
    const analysis::PointSet<T> cur = engine_points(engine);
    strain_observables(sw, *strain_ref, cur, analysis::Selection{}, "", l, vars, rec);
    const auto centre = vars.find("center");  // run variable center = N: also the N spheres nearest the box centre
    if (centre != vars.end()) {
      analysis::Selection sel;
      sel.kind = analysis::Selection::Kind::centre;
      const double n = static_cast<double>(centre->second);
      if (!(n >= 4) || n != std::floor(n)) throw std::invalid_argument(c.path + ": run variable center = " + digits_of(n) + ": must be an integer >= 4 (spheres of the centre selection)");
      sel.centre_count = static_cast<std::size_t>(n);
      strain_observables(sw, *strain_ref, cur, sel, "_center", l, vars, rec);
    }
  }
  // extension point, last (peak RSS after every measurement; tessellation saving): observables_extreme.hpp
  extreme_observables(c, strain_ref ? &*strain_ref : nullptr, [&] { return engine_points(engine); }, vars, rec);
}

template <class T>
void judge(const Case& c, const std::map<std::string, T>& vars, const std::string& label, CaseResult& res,
           std::map<std::size_t, std::vector<double>>& spread) {
  const nlohmann::json& doc = theory_for(static_cast<double>(vars.at("a")), static_cast<double>(vars.at("delta")));
  Lookup lookup = [&](const std::string& f, const std::string& path) -> std::string {
    if (f == "theory") return theory_decimal(doc, path);
    if (f == "printed") return printed_decimal(path);
    throw std::invalid_argument("unknown function " + f + "() (theory, printed)");
  };
  for (std::size_t i = 0; i < c.checks.size(); ++i) {
    const Check& ck = c.checks[i];
    CheckResult r;
    r.run = label;
    r.run_index = res.runs.size();  // the run is appended after it is judged
    r.check = &ck;
    const T sim = Formula<T>(ck.observable, vars, lookup).evaluate();
    const T ref = Formula<T>(ck.reference, vars, lookup).evaluate();
    const T dev = ck.relative ? T((sim - ref) / abs(ref)) : T(sim - ref);
    r.simulated = static_cast<double>(sim), r.reference = static_cast<double>(ref), r.deviation = static_cast<double>(dev);
    r.simulated_decimal = digits_of(sim), r.reference_decimal = digits_of(ref);
    const double ad = std::abs(r.deviation);
    r.pass = ck.expect == "agree" ? ad <= ck.tolerance : ad > ck.tolerance;
    if (!(ad == ad)) r.pass = false;  // NaN never passes
    if (!ck.thesis.empty()) {
      r.has_thesis = true;
      r.thesis = static_cast<double>(Formula<T>(ck.thesis, vars, lookup).evaluate());
      if (ck.thesis_is_percent_deviation) {  // percentage points between the printed and our |deviation|
        r.thesis_vs_simulated = r.thesis - 100 * ad;
        r.thesis_vs_reference = r.thesis;
      } else {
        r.thesis_vs_simulated = (r.thesis - r.simulated) / std::abs(r.simulated);
        r.thesis_vs_reference = (r.thesis - r.reference) / std::abs(r.reference);
      }
    }
    if (ck.sweep_spread > 0) spread[i].push_back(r.simulated);
    res.checks.push_back(std::move(r));
  }
}

}  // namespace

// 2/omega0 of a single sphere-sphere contact (omega0 = sqrt(k/m12), m12 = m/2): too large a step for a crystal.
double two_body_stability_limit(const dem::SystemSpec& spec) {
  const double m = spec.material.density * 4.0 / 3.0 * std::acos(-1.0) * std::pow(spec.radius, 3);
  return 2.0 / std::sqrt(spec.material.stiffness / (m / 2));
}

CaseResult run_case(const Case& c, const RunnerOptions& opt) {
  CaseResult res;
  res.name = c.name, res.title = c.title, res.where = c.where, res.report = c.report, res.labels = c.labels;
  const auto t0 = Clock::now();
  std::map<std::size_t, std::vector<double>> spread;
  try {
    for (const auto& run : c.runs) {
      const std::vector<double> sweep = c.sweep_values.empty() ? std::vector<double>{std::nan("")} : c.sweep_values;
      for (const double sv : sweep) {
        RunRecord rec;
        rec.scene = run.scene;
        rec.label = std::filesystem::path(run.scene).stem().string();
        const auto ts = Clock::now();
        nlohmann::json ov = c.overrides;
        const std::string file = (std::filesystem::path(opt.root) / run.scene).string();
        io::Scene base = io::parse_scene(scene_text(file, ov), file);
        if (!std::isnan(sv)) {
          ov[c.sweep_key] = sv;
          std::ostringstream lb;
          lb << rec.label << " " << c.sweep_key << "=" << sv;
          rec.label = lb.str();
        }
        io::Scene sc = io::parse_scene(scene_text(file, ov), file + " (case " + c.name + ")");
        dem::SystemSpec spec = sc.system;
        if (c.time_scale_with_stiffness) {
          // same dynamics in scaled time: t' = t sqrt(k0/k); the dashpot keeps its damping ratio
          const double s = std::sqrt(base.system.material.stiffness / spec.material.stiffness);
          sc.duration *= s;
          for (auto& ld : spec.loads) ld.period *= s, ld.start *= s;
          spec.material.dashpot /= s;
          spec.material.background_damping /= s;
        }
        if (c.dt_factor > 0) {
          spec.dt = c.dt_factor * (c.dt_limit == "two_body" ? two_body_stability_limit(spec)
                                                            : dem::to_double(dem::Engine<double>::stability_limit(spec)));
        }
        rec.precision = dem::precision_name(sc.precision);
        rec.stages.push_back({"scene", since(ts), 0});
        std::vector<std::pair<std::string, long long>> rv = run.vars;
        auto go = [&](auto tag) {
          using T = decltype(tag);
          std::map<std::string, T> vars;
          for (const auto& [k, v] : rv) vars[k] = T(static_cast<double>(v));
          try {
            run_in<T>(c, sc, spec, rec, vars);
          } catch (const std::exception& e) {
            if (c.expect_error.empty()) throw;
            rec.error = e.what();
            return;
          }
          if (!c.expect_error.empty()) return;
          judge<T>(c, vars, rec.label, res, spread);
        };
        switch (sc.precision) {
          case dem::Precision::double_: go(double{}); break;
          case dem::Precision::quad: go(dem::quad{}); break;
          case dem::Precision::mpfr50: go(dem::mpfr50{}); break;
        }
        rec.seconds = since(ts);
        if (!c.expect_error.empty()) {
          if (rec.error.empty()) res.failure += rec.label + ": the run completed, but it must be refused or stopped with \"" + c.expect_error + "\"; ";
          else if (rec.error.find(c.expect_error) == std::string::npos)
            res.failure += rec.label + ": the run failed with \"" + rec.error + "\", which does not contain \"" + c.expect_error + "\"; ";
        }
        res.runs.push_back(std::move(rec));
      }
    }
    for (const auto& [i, vals] : spread) {
      double lo = vals.front(), hi = vals.front();
      for (double v : vals) lo = std::min(lo, v), hi = std::max(hi, v);
      const double s = (hi - lo) / std::abs(vals.front());
      std::ostringstream os;
      os << "spread over the " << vals.size() << " runs " << s << " (limit " << c.checks[i].sweep_spread << ")";
      for (auto& r : res.checks)
        if (r.check == &c.checks[i]) r.note = os.str();
      if (!(s <= c.checks[i].sweep_spread)) res.failure += "check " + std::to_string(i) + ": " + os.str() + "; ";
    }
  } catch (const std::exception& e) {
    res.failure += e.what();
  }
  res.seconds = since(t0);
  res.pass = res.failure.empty();
  for (const auto& r : res.checks) res.pass = res.pass && r.pass;
  return res;
}

namespace {
std::string g(double x, int prec = 6) {
  std::ostringstream os;
  os << std::setprecision(prec) << x;
  return os.str();
}
}  // namespace

std::string summary_table(const std::vector<CaseResult>& results) {
  std::ostringstream os;
  os << "| case | run | observable | simulated | exact theory | deviation | tolerance | status | thesis | thesis vs sim | time (s) |\n";
  os << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  int passed = 0;
  double total = 0;
  for (const auto& r : results) {
    passed += r.pass;
    total += r.seconds;
    for (const auto& run : r.runs) {
      if (!run.error.empty())
        os << "| " << r.name << " | " << run.label << " | refused/stopped as expected | | | | | " << (r.pass ? "PASS" : "FAIL") << " | | | "
           << g(run.seconds, 3) << " |\n";
      if (run.saving_seconds >= 0)
        os << "| " << r.name << " | " << run.label << " | (no dynamics: saved " << g(run.saving_seconds, 3) << " s of " << run.saving_steps
           << " steps) | | | | | | | | |\n";
    }
    for (const auto& c : r.checks) {
      const Check& ck = *c.check;
      os << "| " << r.name << " | " << c.run << " | `" << ck.observable << "` | " << g(c.simulated, 10) << " | " << g(c.reference, 10) << " | "
         << g(c.deviation, 3) << (ck.relative ? " rel" : " abs") << " | " << (ck.expect == "agree" ? "<= " : "> ") << g(ck.tolerance, 3) << " | "
         << (c.pass ? "PASS" : "FAIL") << " | " << (c.has_thesis ? g(c.thesis, 6) + (ck.thesis_is_percent_deviation ? " %" : "") : "")
         << " | " << (c.has_thesis ? g(c.thesis_vs_simulated, 3) + (ck.thesis_is_percent_deviation ? " pp" : "") : "") << " | "
         << g(r.seconds, 3) << " |\n";
    }
    if (!r.failure.empty()) os << "| " << r.name << " | | " << r.failure << " | | | | | FAIL | | | " << g(r.seconds, 3) << " |\n";
  }
  os << "\n" << passed << " of " << results.size() << " cases passed in " << g(total, 4) << " s\n";
  return os.str();
}

nlohmann::json to_json(const CaseResult& r) {
  nlohmann::json j;
  j["name"] = r.name, j["title"] = r.title, j["where"] = r.where, j["report"] = r.report, j["labels"] = r.labels;
  j["pass"] = r.pass, j["seconds"] = r.seconds;
  if (!r.failure.empty()) j["failure"] = r.failure;
  for (const auto& run : r.runs) {
    nlohmann::json rj{{"label", run.label}, {"scene", run.scene}, {"precision", run.precision}, {"N", run.N},
                      {"steps", run.steps}, {"dt", run.dt}, {"seconds", run.seconds}};
    for (const auto& s : run.stages) rj["stages"].push_back({{"name", s.name}, {"seconds", s.seconds}, {"steps", s.steps}});
    if (run.saving_seconds >= 0) rj["saving_seconds"] = run.saving_seconds, rj["saving_steps"] = run.saving_steps;
    if (!run.error.empty()) rj["error"] = run.error;
    for (const auto& [name, s] : run.series) rj["series"][name] = {{"columns", s.columns}, {"rows", s.rows}};
    j["runs"].push_back(rj);
  }
  for (const auto& c : r.checks) {
    const Check& ck = *c.check;
    nlohmann::json cj{{"run", c.run}, {"observable", ck.observable}, {"reference", ck.reference}, {"expect", ck.expect},
                      {"simulated", c.simulated_decimal}, {"exact_theory", c.reference_decimal}, {"deviation", c.deviation},
                      {"tolerance", ck.tolerance}, {"tolerance_kind", ck.relative ? "relative" : "absolute"},
                      {"reason", ck.reason}, {"pass", c.pass}, {"run_index", c.run_index}};
    if (c.has_thesis) {
      cj["thesis"] = c.thesis;
      cj["thesis_formula"] = ck.thesis;
      cj[ck.thesis_is_percent_deviation ? "thesis_minus_simulated_pp" : "thesis_vs_simulated"] = c.thesis_vs_simulated;
      if (!ck.thesis_is_percent_deviation) cj["thesis_vs_theory"] = c.thesis_vs_reference;
    }
    if (!c.note.empty()) cj["note"] = c.note;
    j["checks"].push_back(cj);
  }
  return j;
}

}  // namespace grainproof::validation
