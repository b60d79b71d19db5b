#include "theory/output/document.hpp"

#include <cmath>

#include "theory/hcp/cell.hpp"
#include "theory/hcp/contacts.hpp"
#include "theory/hcp/counts.hpp"
#include "theory/hcp/emt.hpp"
#include "theory/hcp/energy.hpp"
#include "theory/output/json_number.hpp"
#include "theory/output/packing_document.hpp"
#include "theory/output/hand_worked.hpp"
#include "theory/output/tessellation_sections.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::theory {

using nlohmann::json;

namespace {

json elasticity_section(json& doc, const ThesisParameters& p) {
  const auto harmonic = hcp_elasticity();
  doc["emt_affine_voigt"] = to_json_number(harmonic.affine);
  doc["emt_relaxed_voigt"] = to_json_number(harmonic.relaxed);
  doc["emt_relaxed_minus_affine"] = to_json_number(harmonic.relaxed - harmonic.affine);
  doc["internal_shift"] = to_json_number(harmonic.internal_shift);
  doc["internal_shift_stiffness"] = to_json_number(harmonic.shift_stiffness);

  const mpq_class l = 2 * p.radius - p.overlap;
  const Q23 x(mpq_class(p.overlap / l));
  const auto pre = hcp_elasticity(x);
  // C_affine(x) is linear in x: its slope is exact from two evaluations.
  const auto pre1 = hcp_elasticity(Q23(1));
  doc["emt_prestressed"] = {{"delta_over_l", to_json_number(x)},
                            {"affine_voigt", to_json_number(pre.affine)},
                            {"relaxed_voigt", to_json_number(pre.relaxed)},
                            {"internal_shift", to_json_number(pre.internal_shift)},
                            {"affine_voigt_d_dx", to_json_number(pre1.affine - harmonic.affine)},
                            {"prestress", to_json_number(pre.prestress)},
                            {"stress_strain_affine_voigt", to_json_number(pre.affine_cauchy)},
                            {"stress_strain_relaxed_voigt", to_json_number(pre.relaxed_cauchy)},
                            {"definition",
                             "springs of rest length 2a carrying k delta at the reference (x = delta/l); C = second derivative of "
                             "the energy per volume w.r.t. the symmetric strain of x -> (I+eps)x; bond Hessian k[nn - x(I - nn)]. "
                             "stress_strain_*: the tangent d sigma/d eps of the Cauchy stress of eq. 11 (tension positive, current "
                             "volume) -- what the slope of a DEM stress-strain curve measures"}};
  return doc;
}

json emt_conventions(const ThesisParameters& p) {
  // The thesis writes the same tensor three ways; all relative to C = (1/V) sum_c k l^2 nnnn (once).
  const mpq_class l = 2 * p.radius - p.overlap;
  const Voigt F = fabric_sum(Layer::A);
  // eq. (147) (TAV): C*/k = (N/V)(l^2/4) sum over one sphere's contacts; perfect HCP: N/V = sqrt2/l^3.
  Voigt tav = F * (Q23::sqrt2() / Q23(4) / Q23(l));
  return {
      {"canonical", "C = (1/V) sum over contacts, each once, of k l^2 n n n n (units k/l)"},
      {"eq74",
       {{"factor_to_canonical", to_json_number(Q23(1))},
        {"note", "(1/V) sum_p k sum_c (l^2/2) nnnn: every contact seen from both spheres with l^2/2"}}},
      {"eq147_tav",
       {{"factor_to_canonical", to_json_number(Q23::rational(1, 2))},
        {"note", "TAV output C* = (N/V)(l^2/4) sum_c nnnn, without k: k C* = C/2"},
        {"perfect_periodic_per_metre", to_json_number(tav)}}},
      {"eq149_eq157", {{"note", "nnnn = C* 4V/(N l^2): inverts eq. 147, recovers the per-sphere fabric"}}},
      {"eq153",
       {{"factor_to_canonical", to_json_number(Q23(1))}, {"note", "nnnn = C 2V/(N l^2): inverts the canonical C (slopes of sec. 5.2.4)"}}}};
}

// The packing sizes of a thesis table (inputs of the data file): rows <table>/<i>/{n,p,q}.
std::vector<PackingSize> table_sizes(const std::string& table) {
  std::vector<PackingSize> out;
  for (int i = 0;; ++i) {
    const std::string row = table + "/" + std::to_string(i) + "/";
    try {
      out.push_back({static_cast<int>(thesis_input(row + "n").get_d()), static_cast<int>(thesis_input(row + "p").get_d()),
                     static_cast<int>(thesis_input(row + "q").get_d())});
    } catch (const std::out_of_range&) {
      return out;
    }
  }
}

json counts_section(const ThesisParameters& p) {
  json walls = json::array(), periodic = json::array();
  std::vector<PackingVolume> wall_list;
  auto row = [](const PackingVolume& v) {
    return json{{"n", v.size.n},
                {"p", v.size.p},
                {"q", v.size.q},
                {"N", v.spheres},
                {"box", to_json_number(v.box)},
                {"volume", to_json_number(v.volume)},
                {"volume_fraction", to_json_number(v.volume_fraction)}};
  };
  for (const auto s : table_sizes("wall_counts")) {
    wall_list.push_back(wall_packing(s, p.radius, p.overlap));
    walls.push_back(row(wall_list.back()));
  }
  for (const auto s : table_sizes("periodic_counts")) periodic.push_back(row(periodic_packing(s, p.radius, p.overlap)));
  const auto fit = fit_eta_times_n(wall_list);
  return {{"wall_counts", walls},
          {"periodic_counts", periodic},
          {"wall_volume_fraction_limit", to_json_number(wall_volume_fraction_limit(p.radius, p.overlap))},
          {"wall_fit_eq142",
           {{"slope", to_json_number(fit.slope)},
            // what eta approaches for N -> infinity (the thesis reads the slope off as this limit)
            {"limit", to_json_number(wall_volume_fraction_limit(p.radius, p.overlap))},
            {"intercept", to_json_number(fit.intercept)},
            {"r_squared", json{{"exact", nullptr}, {"value", fit.r_squared}, {"decimal", std::to_string(fit.r_squared)}}}}}};
}

// Table 19: relative displacements Delta u^{mn} = u_m - u_n predicted for the P_1000_x run (periodic
// n = p = q... n = 10, box shortened in x by the amplitude): affine strain plus the internal shift of B.
json table19_prediction(const ThesisParameters& p) {
  const mpq_class l = 2 * p.radius - p.overlap;
  const mpq_class eps11 = -p.amplitude / (10 * l);
  const auto el = hcp_elasticity();
  V3 shift;  // metres
  for (std::size_t i = 0; i < 3; ++i) shift[i] = el.internal_shift(i, 0) * Q23(eps11) * Q23(l);
  const auto s = thesis_spheres(Layer::A);
  auto is_b = [](int sphere) { return sphere >= 8 && sphere <= 15; };  // 8..15 are B spheres around an A sphere 1
  json edges = json::array();                                          // in the order of Table 19
  const std::vector<std::pair<int, int>> list{{1, 2},   {1, 3},  {1, 4},  {1, 8},  {1, 9},  {1, 10}, {1, 14},
                                              {10, 14}, {8, 10}, {9, 10}, {1, 11}, {1, 12}, {1, 13}, {1, 15}};
  for (const auto& [m, n] : list) {
    V3 du = (s[static_cast<std::size_t>(m)] - s[static_cast<std::size_t>(n)]) * Q23(l);
    du[0] *= Q23(eps11);
    du[1] = Q23(0);
    du[2] = Q23(0);
    if (is_b(m) != is_b(n)) du += is_b(m) ? shift : -shift;
    edges.push_back({{"edge", std::to_string(m) + "-" + std::to_string(n)}, {"delta_u", to_json_number(du)}});
  }
  return {{"strain_xx", to_json_number(Q23(eps11))},
          {"internal_shift_m", to_json_number(shift)},
          {"delta_u", edges},
          {"note", "u = eps x + s [sphere in layer B], s = internal_shift column 11 * eps_xx * l (harmonic springs)"}};
}

json thesis_parameter_values(const ThesisParameters& p, const EnergyDensity& energy) {
  const mpq_class l = 2 * p.radius - p.overlap;
  const Q23 l3(mpq_class(l * l * l));
  // eq. (117) t_c (lib/physics/contact_time.hpp); not in the field (pi under a root): evaluated in long double.
  auto contact_time = [&](const mpq_class& a) {
    ThesisParameters q = p;
    q.radius = a;
    return contact_time_of(q);
  };
  auto inexact = [](double v, const std::string& formula) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return json{{"exact", nullptr}, {"value", v}, {"decimal", buf}, {"formula", formula}};
  };
  const double tc = contact_time(p.radius), tc_1mm = contact_time(thesis_input("sim/sec411/radius"));
  // eq. (46) for the tetrahedron 1-2-3-8 of Table 20: c^i = (r_i^2 - i.i)/2, positions in metres.
  json satake_c;
  const auto spheres = thesis_spheres(Layer::A);
  for (int i : {1, 2, 3, 8}) {
    const Q23 ii = math::norm2(spheres[static_cast<std::size_t>(i)]) * Q23(mpq_class(l * l));
    satake_c[std::to_string(i)] = to_json_number((Q23(mpq_class(p.radius * p.radius)) - ii) / Q23(2));
  }
  return {{"radius", to_json_number(Q23(p.radius))},
          {"overlap", to_json_number(Q23(p.overlap))},
          {"branch", to_json_number(Q23(l))},
          {"branch_length", to_json_number(Q23(l))},
          {"stiffness", to_json_number(Q23(p.stiffness))},
          {"k", to_json_number(Q23(p.stiffness))},
          {"satake_c", satake_c},
          {"energy_density", to_json_number(energy.coefficient * Q23(mpq_class(p.stiffness * p.overlap * p.overlap)) / l3)},
          {"space_cell_volume", to_json_number(Q23::sqrt2() / Q23(12) * l3)},
          {"representative_volume", to_json_number(Q23::sqrt2() * l3)},
          {"t_c", inexact(tc, "eq. 117 at the radius above")},
          {"t_c_radius_1mm", inexact(tc_1mm, "eq. 117 at the radius sec. 4.1.1 states")},
          {"dt", inexact(tc / 50, "t_c/50 (sec. 4.1.1: 40 to 50 steps a collision)")}};
}

}  // namespace

ThesisParameters thesis_parameters() {
  return {thesis_input("sim/table15/sphere_radius"),           thesis_input("sim/table15/overlap"),
          thesis_input("sim/table15/normal_stiffness"),        thesis_input("sim/table15/sphere_density"),
          thesis_input("sim/table15/linear_dashpot_constant"), thesis_input("sim/table15/amplitude_moving_wall")};
}

json theory_document(const ThesisParameters& params) {
  json doc;
  doc["units"] = "lengths in units of the branch length l, areas l^2, volumes l^3, EMT k/l; thesis_parameters in SI";
  doc["contact_labels"] = contact_labels();
  {
    const auto spheres = thesis_spheres(Layer::A);
    json pos;
    for (std::size_t i = 1; i < spheres.size(); ++i) pos[std::to_string(i)] = to_json_number(spheres[i]);
    doc["sphere_positions_A"] = pos;  // the thesis' numbered spheres of Figs. 14, 33, 36 (units l)
  }
  doc["normals_A"] = to_json_list(contact_normals(Layer::A));
  doc["normals_B"] = to_json_list(contact_normals(Layer::B));

  json per_contact = json::array();
  for (const auto& n : contact_normals(Layer::A)) per_contact.push_back(to_json_number(fabric_of_contact(n)));
  doc["fabric_voigt_per_contact_A"] = per_contact;
  doc["fabric_voigt"] = to_json_number(fabric_sum(Layer::A));
  doc["fabric_voigt_B"] = to_json_number(fabric_sum(Layer::B));
  elasticity_section(doc, params);
  doc["emt_conventions"] = emt_conventions(params);

  const auto cell = hcp_unit_cell();
  doc["unit_cell"] = {{"triangle_height", to_json_number(cell.triangle_height)},
                      {"triangle_area", to_json_number(cell.triangle_area)},
                      {"hexagon_area", to_json_number(cell.hexagon_area)},
                      {"prism_height", to_json_number(cell.prism_height)},
                      {"lattice_volume", to_json_number(cell.lattice_volume)}};
  doc["unit_cell_volume"] = to_json_number(cell.volume);
  doc["sphere_volume_per_cell"] = to_json_number(cell.sphere_volume);
  doc["volume_fraction"] = to_json_number(cell.volume_fraction);
  const auto ov = hcp_overlap_fraction(params.radius, params.overlap);
  doc["volume_fraction_overlap"] = {{"radius", to_json_number(Q23(ov.radius))},
                                    {"overlap", to_json_number(Q23(ov.overlap))},
                                    {"lens_volume", to_json_number(ov.lens_volume)},
                                    {"sphere_volume_over_box", to_json_number(ov.sphere_volume_over_box)},
                                    {"solid_fraction_lens_corrected", to_json_number(ov.solid_fraction_lens_corrected)}};
  doc["periodic_volume_fraction"] = to_json_number(ov.sphere_volume_over_box);

  const auto energy = hcp_energy_density();
  json dy, pc, pt;
  for (const auto& [k, v] : energy.dyadic) dy[k] = to_json_number(v);
  for (const auto& [k, v] : energy.per_contact) pc[k] = to_json_number(v);
  for (const auto& [k, v] : energy.per_type) pt[k] = to_json_number(v);
  doc["energy"] = {{"dyadic", dy},
                   {"per_contact", pc},
                   {"per_type", pt},
                   {"cell_total", to_json_number(energy.cell_total)},
                   {"from_contact_count", to_json_number(energy.from_contact_count)},
                   {"units", "per_contact, per_type, cell_total: k delta^2 / V_cell"}};
  doc["energy_density_coefficient"] = to_json_number(energy.coefficient);
  {
    const auto s = thesis_spheres(Layer::A);
    const V3 n89 = (s[9] - s[8]) / sqrt_exact(math::norm2(s[9] - s[8]));
    doc["energy"]["normal"] = {{"8-9", to_json_number(n89)}};
  }
  // Relative differences (percent) the thesis quotes in sec. 5.2.1.
  const Q23 eta = cell.volume_fraction.coefficient;
  doc["periodic_volume_fraction_error"] = to_json_number(Q23(100) * (ov.sphere_volume_over_box.coefficient / eta - Q23(1)));
  doc["thesis_parameters"] = thesis_parameter_values(params, energy);

  doc.update(counts_section(params));
  doc["wall_volume_fraction_limit_error"] =
      to_json_number(Q23(100) * (wall_volume_fraction_limit(params.radius, params.overlap).coefficient / eta - Q23(1)));
  {
    // Counts the text states, derived: spheres per cell from the lattice basis, contacts from the shell.
    const auto patch = hcp_patch(0, 0, 0);
    const std::size_t contacts = contact_normals(Layer::A).size();
    doc["counts"] = {{"spheres_per_unit_cell", patch.size()},
                     {"contacts_per_sphere", contacts},
                     {"full_contacts_per_sphere", contacts / 2},
                     {"full_contacts_per_unit_cell", patch.size() * contacts / 2}};
  }
  doc["table19_prediction"] = table19_prediction(params);
  add_dirichlet_section(doc, params);
  add_space_cell_section(doc, params);
  add_hand_worked_section(doc, params);
  // Last: the printed thesis values checked against everything above.
  doc["thesis_checks"] = check_thesis_values(doc, thesis_printed_values(), thesis_errata_notes());
  return doc;
}

}  // namespace grainproof::theory
