// Static-snapshot observables of the validation runner (verify/cases/README.md): the moving average of the
// volume fraction (sec. 4.4.2, Table 7), the EMT of a static snapshot of the whole packing and of the center
// sub-cells of Table 14 (eqs. 74, 147-151, 156-158), and the contact listing of one sphere in the thesis' row
// order (Tables 9-12). Each family is computed only when a check's formula names one of its variables.
//
// Names (T is the run's precision; Voigt indices I, J = 1..6 in the order 11, 22, 33, 23, 13, 12):
//   moving_average_D, moving_average_D_S, moving_average_D_independent, moving_average_D_slices_error
//                                                                        D = x, y, z, diagonal; S = 1..K
//     the mean over the K = 11 shifts (run variable shifts = K) of the center cell of 3 x 3 x 3
//     (volume_fraction.hpp), sample S, and the same mean from an independent integration of every cut
//     sphere (slices of two hemispheres by Gauss-Kronrod, not the closed form), and the largest difference
//     of a cell's fraction between the two;
//   cell_volume_dD, cell_fraction_dD, cell_spheres_dD, cell_wall_spheres_dD         D = 0..8 (divisions)
//     the center sub-cell of D cuts per axis (D = 0: the whole box; odd D: the grid piece above the center,
//     selection.hpp's division_cell), sum |B_p n cell| / |cell|, sum w_p with w_p = |B_p n cell| / |B_p|
//     (Table 14's N; 1 for every sphere when D = 0), and sum w_p over spheres with fewer than 12 contacts;
//   emt_IJ_dD, emt_corrected_IJ_dD, emt_deviation_dD, emt_corrected_deviation_dD
//     eq. (74) with the sphere weights: C = (1/V_cell) sum_p w_p sum_{c of p} k l_c^2 / 2 n n n n; the
//     density correction (sec. 5.2.4) C phi_lattice / cell_fraction; the largest signed relative deviation
//     of each from the affine theory (eq. 74 over the perfect lattice, normals of theory/hcp/contacts.hpp)
//     over its non-zero entries (Table 14's last column);
//   time_steps: the engine's steps when these were measured (0 asserts that a dynamics = false case ran none);
//   phi_lattice: |B| / V_p with V_p = sqrt2 l^3 / 2, the volume fraction of the perfect lattice (with overlap);
//   sphere_row_R_other, sphere_row_R_nK, sphere_row_R_overlap, sphere_row_error, sphere_row_layer_B
//     (run variable sphere = ID): row R = 1..12 of the thesis' listing = the contact nearest in direction to
//     the theory's normal R (normals_A or normals_B, whichever layer fits better; the theory lists them in
//     the thesis' row order), its neighbour's number, normal component K = 1..3 and overlap, the largest
//     |n_R - n_R(theory)|, and 1 when the sphere's layer is B.
//
// 2D (the point set's dimension = 2: disks in the plane z = 0, the lattices hex2d / square2d) only D = 0, the
// whole box, of cell_* and emt_*, and phi_lattice, time_steps: the contact search on the planar copy
// (lib/analysis/planar.hpp), the area L_x L_y for the volume (cell_volume_d0 is the area), the disk area pi a^2
// for the sphere volume, eq. (74) per unit area C = (1/A) sum_c k l_c^2 n n n n (each contact's own branch) under
// the 3D Voigt names of the x-y block (11, 22, 12, 66 = C_1212, 16 = C_1112, 26 = C_2212; the other entries are
// exactly 0), the affine theory (1/A_p) (k l^2 / 2) sum of the Z exact normals of theory/lattice2d with the area
// per disk A_p = cell_area l^2, phi_lattice = pi a^2 / A_p, and cell_wall_spheres_d0 counts disks with fewer than
// Z contacts. Sub-cells (D > 0), moving_average_* and sphere_row_* throw std::invalid_argument naming the case.
#pragma once

#include <array>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "lib/analysis/contact_listing.hpp"
#include "lib/analysis/contacts.hpp"
#include "lib/analysis/emt.hpp"
#include "lib/analysis/volume_fraction.hpp"
#include "lib/dem/engine.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/runner.hpp"
#include "lib/validation/state_points.hpp"
#include "lib/analysis/planar.hpp"
#include "theory/hcp/contacts.hpp"
#include "theory/lattice2d/lattice2d.hpp"

namespace grainproof::validation {

namespace static_detail {

inline bool ident_char(char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; }

// A check formula with its quoted theory('...') / printed('...') paths blanked out.
inline std::string bare_formula(const std::string& f) {
  std::string bare = f;
  for (std::size_t q = bare.find('\''); q != std::string::npos; q = bare.find('\'', q + 1)) {
    const std::size_t e = bare.find('\'', q + 1);
    if (e == std::string::npos) break;
    std::fill(bare.begin() + static_cast<long>(q), bare.begin() + static_cast<long>(e) + 1, ' ');
    q = e;
  }
  return bare;
}

// Whether a check formula names a variable starting with one of the prefixes: as a variable, i.e. not
// inside a quoted theory('...') / printed('...') path and not in the middle of another identifier.
inline bool names(const Case& c, std::initializer_list<const char*> prefixes) {
  const auto ident = ident_char;
  for (const auto& ck : c.checks)
    for (const std::string* f : {&ck.observable, &ck.reference, &ck.thesis}) {
      const std::string bare = bare_formula(*f);
      for (const char* n : prefixes)
        for (std::size_t at = bare.find(n); at != std::string::npos; at = bare.find(n, at + 1))
          if (at == 0 || !ident(bare[at - 1])) return true;
    }
  return false;
}

// The first variable of a check formula that names a sub-cell, cell_*_dD or emt_*_dD with D > 0; "" if none.
inline std::string first_subcell_name(const Case& c) {
  for (const auto& ck : c.checks)
    for (const std::string* f : {&ck.observable, &ck.reference, &ck.thesis}) {
      const std::string bare = bare_formula(*f);
      for (std::size_t at = 0; at < bare.size();) {
        if (!ident_char(bare[at])) {
          ++at;
          continue;
        }
        std::size_t e = at;
        while (e < bare.size() && ident_char(bare[e])) ++e;
        const std::string id = bare.substr(at, e - at);
        at = e;
        if (id.rfind("cell_", 0) != 0 && id.rfind("emt_", 0) != 0) continue;
        const std::size_t u = id.rfind("_d");
        if (u == std::string::npos || u + 2 >= id.size()) continue;
        const std::string digits = id.substr(u + 2);
        if (std::all_of(digits.begin(), digits.end(), [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); }) &&
            digits != "0")
          return id;
      }
    }
  return "";
}

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class T>
T from_decimal(const std::string& s) {
  if constexpr (std::is_same_v<T, double>)
    return std::stod(s);
  else
    return T(s);
}

// The twelve exact normals of a layer in the thesis' row order (theory/hcp/contacts.hpp), in T.
template <class T>
std::array<math::Vec3<T>, 12> exact_normals(theory::Layer layer) {
  std::array<math::Vec3<T>, 12> out;
  const auto ns = theory::contact_normals(layer);
  for (std::size_t r = 0; r < 12; ++r)
    for (std::size_t k = 0; k < 3; ++k) out[r][k] = from_decimal<T>(ns[r][k].decimal(40));
  return out;
}

// |B n box| by slices: two hemispheres (directions +m and -m, m off every axis) integrated by adaptive
// Gauss-Kronrod over the areas of their disk sections in the box -- independent of the closed form.
template <class T>
T sphere_box_by_slices(const math::Vec3<T>& c, const T& r, const analysis::AlignedBox<T>& box, const T& tol) {
  using std::sqrt;
  math::Vec3<T> m{T(1), T(2), T(3)};
  m /= sqrt(math::dot(m, m));
  const auto up = analysis::detail::cap_box_volume(c, r, m, r, box, tol / T(2));
  const auto down = analysis::detail::cap_box_volume(c, r, math::Vec3<T>(-m), r, box, tol / T(2));
  return up.volume + down.volume;
}

// sec. 4.4.2, Fig. 25, Table 7: moving_average_D, _D_S, _D_independent, _D_slices_error; records one stage.
template <class T>
void moving_average_observables(const Case& c, const core::PointSet<T>& ps, const analysis::AlignedBox<T>& whole, const T& a, const T& ball,
                                std::map<std::string, T>& vars, RunRecord& rec) {
  using std::abs;
  auto t = std::chrono::steady_clock::now();
  const auto sh = vars.find("shifts");
  const int K = sh == vars.end() ? 11 : static_cast<int>(std::llround(static_cast<double>(sh->second)));
  if (K < 1) throw std::invalid_argument(c.path + ": run variable shifts = " + std::to_string(K) + ": must be >= 1");
  for (const char* dir : {"x", "y", "z", "diagonal"}) {
    analysis::MovingAverageOptions opt;
    opt.direction = analysis::parse_shift_direction(dir);
    opt.samples = K;
    opt.divisions = 2;  // 3 x 3 x 3 (sec. 5.2.1)
    const auto ma = analysis::moving_average(ps, whole, opt);
    const std::string base = std::string("moving_average_") + dir;
    vars[base] = ma.average;
    T independent(0), worst(0);
    for (int s = 0; s < K; ++s) {
      const auto& sample = ma.samples[static_cast<std::size_t>(s)];
      vars[base + "_" + std::to_string(s + 1)] = sample.fraction;
      T solid(0);
      for (std::size_t p = 0; p < ps.size(); ++p) solid += sphere_box_by_slices(ps.position[p], a, sample.box, T(1e-13) * ball);
      const T f = solid / sample.box.volume();
      independent += f;
      if (abs(T(f - sample.fraction)) > worst) worst = abs(T(f - sample.fraction));
    }
    vars[base + "_independent"] = independent / T(K);
    vars[base + "_slices_error"] = worst;  // largest |closed form - slices| over the K cells
  }
  rec.stages.push_back({"moving average (4 directions x " + std::to_string(K) + " cells, closed form and slices)", seconds_since(t), 0});
}

// The center sub-cell of d divisions (d = 0: the whole box): cell_*_dD and emt_*_dD against the affine theory.
template <class T>
void emt_cell_observables(const Case& c, const core::PointSet<T>& ps, const analysis::ContactNetwork<T>& net,
                          const analysis::AlignedBox<T>& whole, int d, const T& a, const T& k, const T& ball, const T& phi_lattice,
                          const analysis::Voigt<T>& affine, std::map<std::string, T>& vars, bool planar = false,
                          std::size_t full_contacts = 12) {
  const std::string sfx = "_d" + std::to_string(d);
  if (planar && d != 0) throw std::logic_error(c.path + ": 2D static EMT: only the whole box (divisions 0)");
  const analysis::AlignedBox<T> cell = d == 0 ? whole : analysis::center_cell(whole, d, analysis::EvenCenter::upper);
  const T V = planar ? cell.width(0) * cell.width(1) : cell.volume();  // 2D: the area L_x L_y
  std::vector<T> w(ps.size(), T(1));
  T spheres(0), wall_spheres(0);
  for (std::size_t p = 0; p < ps.size(); ++p) {
    if (d > 0) w[p] = analysis::sphere_box_volume(ps.position[p], a, cell).volume / ball;
    spheres += w[p];
    if (net.of_sphere[p].size() < full_contacts) wall_spheres += w[p];
  }
  // eq. (74), each sphere's contacts with the sphere's weight and l^2 / 2
  analysis::Voigt<T> C;
  for (const auto& ct : net.contacts) {
    const T share = w[ct.i] + w[ct.j];
    if (!(share > T(0))) continue;
    C += math::nnnn_voigt(ct.normal) * (share * k * ct.length * ct.length / T(2));
  }
  C *= T(1) / V;
  const T fraction = spheres * ball / V;
  vars["cell_volume" + sfx] = V;
  vars["cell_spheres" + sfx] = spheres;
  vars["cell_fraction" + sfx] = fraction;
  vars["cell_wall_spheres" + sfx] = wall_spheres;
  if (!(spheres > T(0))) throw std::invalid_argument(c.path + ": divisions " + std::to_string(d) + ": the center cell holds no sphere");
  const analysis::Voigt<T> Cc = analysis::density_corrected(C, fraction, phi_lattice);  // sec. 5.2.4
  for (std::size_t I = 0; I < 6; ++I)
    for (std::size_t J = 0; J < 6; ++J) {
      const std::string ij = std::to_string(I + 1) + std::to_string(J + 1);
      vars["emt_" + ij + sfx] = C(I, J);
      vars["emt_corrected_" + ij + sfx] = Cc(I, J);
    }
  vars["emt_deviation" + sfx] = analysis::max_deviation(C, affine).relative;
  vars["emt_corrected_deviation" + sfx] = analysis::max_deviation(Cc, affine).relative;
}

// eqs. (74), (147)-(151), Table 14; eqs. (156)-(158): phi_lattice and the cells of 0..8 divisions; records one stage.
template <class T>
void emt_observables(const Case& c, const core::PointSet<T>& ps, const analysis::ContactNetwork<T>& net,
                     const analysis::AlignedBox<T>& whole, const T& a, const T& l, const T& k, const T& ball,
                     std::map<std::string, T>& vars, RunRecord& rec) {
  using std::sqrt;
  auto t = std::chrono::steady_clock::now();
  const T Vp = sqrt(T(2)) * l * l * l / T(2);  // eq. (88): unit cell sqrt2 l^3 holds 2 spheres
  const T phi_lattice = ball / Vp;
  vars["phi_lattice"] = phi_lattice;
  // the affine theory: eq. (74) over the perfect lattice, (1/V_p) (k l^2 / 2) sum of the 12 exact nnnn
  analysis::Voigt<T> affine;
  for (const auto& n : exact_normals<T>(theory::Layer::A)) affine += math::nnnn_voigt(n);
  affine *= k * l * l / (T(2) * Vp);
  for (int d = 0; d <= 8; ++d) emt_cell_observables(c, ps, net, whole, d, a, k, ball, phi_lattice, affine, vars);
  rec.stages.push_back({"static EMT (eq. 74) of the whole box and the center cells of 1..8 divisions", seconds_since(t), 0});
}

// 2D (see the header comment): phi_lattice and the whole box (d = 0) against the affine theory of the lattice
// `lattice` (theory/lattice2d); `flat` is the planar copy, `net` its contacts. Records one stage.
template <class T>
void planar_emt_observables(const Case& c, const core::PointSet<T>& flat, const analysis::ContactNetwork<T>& net,
                            const std::string& lattice, const T& a, const T& l, const T& k, std::map<std::string, T>& vars,
                            RunRecord& rec) {
  namespace l2 = theory::lattice2d;
  auto t = std::chrono::steady_clock::now();
  if (lattice != "hex2d" && lattice != "square2d")
    throw std::invalid_argument(c.path + ": emt_ / cell_ / phi_lattice observables of a 2D run: packing.lattice = \"" + lattice +
                                "\": the affine reference needs the 2D lattice hex2d or square2d");
  const l2::Lattice lat = l2::parse_lattice(lattice);
  const T disk = math::pi<T>() * a * a;                                  // the disk area, for the sphere volume
  const T Ap = from_decimal<T>(l2::cell_area(lat).decimal(40)) * l * l;  // the area per disk (one disk per primitive cell)
  const T phi_lattice = disk / Ap;
  vars["phi_lattice"] = phi_lattice;
  // the affine theory: eq. (74) in 2D over the perfect lattice, (1/A_p) (k l^2 / 2) sum of the Z exact nnnn
  const auto normals = l2::contact_normals(lat);
  analysis::Voigt<T> affine;
  for (const auto& n : normals)
    affine += math::nnnn_voigt(math::Vec3<T>{from_decimal<T>(n.x.decimal(40)), from_decimal<T>(n.y.decimal(40)), T(0)});
  affine *= k * l * l / (T(2) * Ap);
  emt_cell_observables(c, flat, net, analysis::packing_box(flat), 0, a, k, disk, phi_lattice, affine, vars, true, normals.size());
  rec.stages.push_back({"static EMT (eq. 74 per unit area) of the whole 2D box", seconds_since(t), 0});
}

// Matches sphere p's twelve contacts (mine) to the exact normals of one layer in row order: row_of[r] is the
// index into mine of the unused contact nearest in direction to normal r; returns the largest distance.
template <class T>
T match_rows(const analysis::ContactNetwork<T>& net, const std::vector<std::size_t>& mine, std::size_t p,
             const std::array<math::Vec3<T>, 12>& exact, std::array<std::size_t, 12>& row_of) {
  using std::sqrt;
  T err(0);
  std::array<char, 12> used{};
  for (std::size_t r = 0; r < 12; ++r) {
    std::size_t best = 0;
    T bd(-1);
    for (std::size_t q = 0; q < 12; ++q) {
      if (used[q]) continue;
      const auto& ct = net.contacts[mine[q]];
      const math::Vec3<T> d = (ct.i == p ? ct.normal : math::Vec3<T>(-ct.normal)) - exact[r];
      const T e = sqrt(math::dot(d, d));
      if (bd < T(0) || e < bd) bd = e, best = q;
    }
    used[best] = 1;
    row_of[r] = best;
    if (bd > err) err = bd;
  }
  return err;
}

// Tables 9-12: sphere_row_R_other, _R_nK, _R_overlap, sphere_row_error, sphere_row_layer_B.
template <class T>
void sphere_row_observables(const Case& c, const core::PointSet<T>& ps, const analysis::ContactNetwork<T>& net,
                            std::map<std::string, T>& vars) {
  const auto s = vars.find("sphere");
  if (s == vars.end()) throw std::invalid_argument(c.path + ": sphere_row_ observables need the run variable sphere = ID");
  const double id = static_cast<double>(s->second);
  if (!(id >= 1 && id <= static_cast<double>(ps.size())) || id != std::floor(id))
    throw std::invalid_argument(c.path + ": run variable sphere = " + std::to_string(id) + ": must be a sphere number 1.." +
                                std::to_string(ps.size()));
  // Row R is the contact whose normal is nearest to the theory's normal R of the sphere's layer (each used
  // once; the layer whose largest distance is smaller): the theory lists normals_A / normals_B in the
  // thesis' row order, and matching by direction keeps a relaxed normal whose n_1 of a few 1e-6 in its row.
  const std::size_t p = static_cast<std::size_t>(id) - 1;
  const auto& mine = net.of_sphere[p];
  if (mine.size() != 12)
    throw std::invalid_argument(c.path + ": sphere " + std::to_string(p + 1) + " has " + std::to_string(mine.size()) +
                                " sphere contacts, not the 12 rows of Tables 9-12");
  const std::array<math::Vec3<T>, 12> exact[2] = {exact_normals<T>(theory::Layer::A), exact_normals<T>(theory::Layer::B)};
  std::array<std::size_t, 12> row_of[2];
  T err[2] = {T(0), T(0)};
  for (int L = 0; L < 2; ++L) err[L] = match_rows(net, mine, p, exact[L], row_of[L]);
  const int layer = err[1] < err[0] ? 1 : 0;
  for (std::size_t r = 0; r < 12; ++r) {
    const auto& ct = net.contacts[mine[row_of[layer][r]]];
    const std::string base = "sphere_row_" + std::to_string(r + 1) + "_";
    vars[base + "other"] = T(static_cast<double>(analysis::sphere_id(ps, ct.i == p ? ct.j : ct.i)));
    const math::Vec3<T> n = ct.i == p ? ct.normal : math::Vec3<T>(-ct.normal);
    for (std::size_t q = 0; q < 3; ++q) vars[base + "n" + std::to_string(q + 1)] = n[q];
    vars[base + "overlap"] = ct.overlap;
  }
  vars["sphere_row_layer_B"] = T(static_cast<double>(layer));
  vars["sphere_row_error"] = err[layer];
}

}  // namespace static_detail

// The static-snapshot observables of the final state (see the header comment); records one stage per family.
template <class T, class E>  // E: dem::Engine<T> or ImportedState (state_points.hpp)
void static_observables(const Case& c, const E& engine, std::map<std::string, T>& vars, RunRecord& rec) {
  namespace sd = static_detail;
  const bool want_ma = sd::names(c, {"moving_average_"});
  const bool want_emt = sd::names(c, {"emt_", "cell_", "phi_lattice"});
  const bool want_rows = sd::names(c, {"sphere_row_"});
  if (!want_ma && !want_emt && !want_rows) return;
  vars["time_steps"] = T(static_cast<double>(engine.steps()));  // 0 when the case took no time step (dynamics = false)
  const core::PointSet<T> ps = points_of(engine);
  const T a = engine.radius(), l = engine.branch(), k = T(engine.spec().material.stiffness);
  if (ps.dimension == 2) {  // 2D: the whole box's EMT only (see the header comment)
    const auto not_2d = [&](const std::string& what, const std::string& rule) {
      throw std::invalid_argument(c.path + ": observable " + what + " on a 2D run (dimension = 2): " + rule);
    };
    if (want_ma) not_2d("moving_average_*", "the moving average of the volume fraction is written for 3D cells of spheres only");
    if (want_rows) not_2d("sphere_row_*", "the contact rows of Tables 9-12 are the HCP's 12 contacts, not a 2D lattice's");
    const std::string sub = sd::first_subcell_name(c);
    if (!sub.empty()) not_2d(sub, "2D static EMT is computed for the whole box only (divisions d = 0), not for sub-cells d > 0");
    const core::PointSet<T> flat = analysis::planar(ps, analysis::planar_z_length(ps, ps));
    auto tc = std::chrono::steady_clock::now();
    const analysis::ContactNetwork<T> net = analysis::find_contacts(flat, k);
    rec.stages.push_back({"contact network (" + std::to_string(net.contacts.size()) + " disk contacts)", sd::seconds_since(tc), 0});
    sd::planar_emt_observables(c, flat, net, engine.spec().packing.lattice, a, l, k, vars, rec);
    return;
  }
  const T ball = T(4) / T(3) * math::pi<T>() * a * a * a;
  const analysis::AlignedBox<T> whole = analysis::packing_box(ps);

  if (want_ma) sd::moving_average_observables(c, ps, whole, a, ball, vars, rec);

  if (!want_emt && !want_rows) return;
  auto tc = std::chrono::steady_clock::now();
  const analysis::ContactNetwork<T> net = analysis::find_contacts(ps, k);
  rec.stages.push_back({"contact network (" + std::to_string(net.contacts.size()) + " sphere contacts)", sd::seconds_since(tc), 0});

  if (want_emt) sd::emt_observables(c, ps, net, whole, a, l, k, ball, vars, rec);
  if (want_rows) sd::sphere_row_observables(c, ps, net, vars);
}

}  // namespace grainproof::validation
