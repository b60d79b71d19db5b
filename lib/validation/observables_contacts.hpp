// Contact-network observables of the validation runner (Tables 9-12, Table 10, Figs. 29-30; verify/cases/README.md),
// measured on the final state.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/dem/engine.hpp"
#include "lib/physics/stress.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/run_util.hpp"
#include "lib/validation/runner.hpp"
#include "lib/validation/state_points.hpp"
#include "lib/validation/theory_lookup.hpp"

namespace grainproof::validation {

// ---- Contact-network observables (Tables 9-12, Table 10, Figs. 29-30): measured on the final state.
// Names: contacts_min/contacts_max (sphere-sphere contacts per sphere), pair_contacts, overlap_mean,
// spheres_A/spheres_B, normal_error_max, force_imbalance_max, stress_pairs_kk, stress_walls_kk, and with the
// run variable sphere = ID (the thesis' 1-based number): sphere_contacts, sphere_layer_B, sphere_normal_error,
// sphere_overlap_mean, sphere_overlap_spread.
inline bool wants_contacts(const Case& c) {
  static const char* names[] = {"contacts_m",   "pair_contacts",   "overlap_mean",  "spheres_A",     "spheres_B",
                                "normal_error", "force_imbalance", "stress_pairs_", "stress_walls_", "sphere_"};
  for (const auto& ck : c.checks)
    for (const std::string* f : {&ck.observable, &ck.reference, &ck.thesis})
      for (const char* n : names)
        if (f->find(n) != std::string::npos) return true;
  return false;
}

// The twelve exact normals of a sphere in layer A or B (theory normals_A / normals_B, eqs. 66-67) as doubles:
// each is the exact value correctly rounded, so comparing in double adds at most an ulp.
inline std::vector<std::array<double, 3>> theory_normals(const nlohmann::json& doc, const std::string& which) {
  std::vector<std::array<double, 3>> out;
  for (const auto& n : doc.at(which))
    out.push_back({n[0].at("value").get<double>(), n[1].at("value").get<double>(), n[2].at("value").get<double>()});
  return out;
}

// max over the measured normals of the distance to the nearest exact normal of the set (each exact normal used once)
inline double normal_set_error(const std::vector<std::array<double, 3>>& measured, const std::vector<std::array<double, 3>>& exact) {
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

template <class T, class E>  // E: dem::Engine<T> or ImportedState (state_points.hpp)
void contact_observables(const Case& c, const E& engine, std::map<std::string, T>& vars, RunRecord& rec) {
  using std::abs;
  using std::sqrt;
  auto t = Clock::now();
  const std::size_t N = engine.size();
  const auto cs = engine.contacts();
  const T V = engine.volume(), k = T(engine.spec().material.stiffness), delta = T(engine.spec().overlap);
  const nlohmann::json& doc = theory_for(math::to_double(engine.radius()), engine.spec().overlap);
  const auto nA = theory_normals(doc, "normals_A"), nB = theory_normals(doc, "normals_B");
  std::vector<std::vector<std::array<double, 3>>> normals(N);  // from the sphere towards its neighbour
  std::vector<std::vector<T>> overlaps(N);
  std::vector<math::Vec3<T>> net(N);
  const auto lo = engine.box_low(), hi = engine.box_high();
  math::Vec3<T> center;
  for (std::size_t q = 0; q < 3; ++q) center[q] = (lo[q] + hi[q]) / T(2);
  math::Mat3<T> pairs, walls;
  T sum_overlap(0);
  long long npairs = 0;
  for (const auto& ct : cs) {
    const math::Vec3<T> f_on_i = ct.normal * (-ct.force);  // force positive = repulsive, normal from i to j
    net[ct.i] += f_on_i;
    if (ct.j >= 0) {
      const auto j = static_cast<std::size_t>(ct.j);
      net[j] -= f_on_i;
      const std::array<double, 3> n{math::to_double(ct.normal[0]), math::to_double(ct.normal[1]), math::to_double(ct.normal[2])};
      normals[ct.i].push_back(n);
      normals[j].push_back({-n[0], -n[1], -n[2]});
      overlaps[ct.i].push_back(ct.overlap), overlaps[j].push_back(ct.overlap);
      sum_overlap += ct.overlap, ++npairs;
      physics::add_contact_stress(pairs, math::Vec3<T>(ct.normal * ct.branch_length), f_on_i);  // eq. (11): l = x_j - x_i, F on i
    } else {
      // equilibrium: sum_i x_i (x) F_i = 0 gives sum_pairs l (x) F_on_i = sum_wall contacts x_i (x) F_wall on i
      const math::Vec3<T> x = engine.wrapped_position(ct.i) - center;
      physics::add_contact_stress(walls, x, f_on_i);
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
    const double id = math::to_double(s->second);
    if (!(id >= 1 && id <= static_cast<double>(N)) || id != std::floor(id))
      throw std::invalid_argument(c.path + ": run variable sphere = " + digits_of(id) + ": must be a sphere number 1.." +
                                  std::to_string(N) + " (the thesis' numbering)");
    const auto i = static_cast<std::size_t>(id) - 1;
    const auto& ov = overlaps[i];
    vars["sphere_contacts"] = T(static_cast<double>(ov.size()));
    if (layer[i] < 0)
      throw std::invalid_argument(c.path + ": sphere " + std::to_string(i + 1) + " has " + std::to_string(ov.size()) +
                                  " sphere contacts, not the 12 of an HCP site: sphere_layer_B is undefined");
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

}  // namespace grainproof::validation
