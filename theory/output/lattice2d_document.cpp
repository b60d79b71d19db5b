#include "theory/output/lattice2d_document.hpp"

#include <string>

#include "theory/lattice2d/cells2d.hpp"
#include "theory/lattice2d/counts2d.hpp"
#include "theory/lattice2d/emt2d.hpp"
#include "theory/output/json_number.hpp"

namespace grainproof::theory {

using nlohmann::json;
using namespace lattice2d;

namespace {
json number(const V2& v) { return json::array({to_json_number(v.x), to_json_number(v.y)}); }

template <class Range>
json vectors(const Range& r) {
  auto out = json::array();
  for (const V2& v : r) out.push_back(number(v));
  return out;
}

json delaunay_section(Lattice lattice, Diagonal diagonal) {
  json triangles = json::array();
  for (const Triangle& t : cell_triangles(lattice, diagonal))
    triangles.push_back({{"nodes", vectors(t.node)},
                         {"area", to_json_number(t.area)},
                         {"b", vectors(t.b)},
                         {"a", vectors(t.a)},
                         {"circumcentre", number(circumcentre(t))}});
  json neighbours, complementary, dual, dual_length, contact_area, contact;
  for (const EdgeVectors& ev : edge_vectors(lattice, diagonal)) {
    neighbours[ev.label] = number(ev.branch);
    complementary[ev.label] = number(ev.complementary);
    dual[ev.label] = number(ev.dual);
    dual_length[ev.label] = to_json_number(ev.dual_length);
    contact_area[ev.label] = to_json_number(ev.contact_area);
    contact[ev.label] = ev.contact;
  }
  const CellIdentities id = cell_identities(lattice, diagonal);
  const std::string subdivision = lattice == Lattice::hex2d  ? "unique: equilateral triangles, every edge a contact"
                                  : diagonal == Diagonal::ne ? "ne: every square split along a1 + a2 (the cocircular square has two)"
                                                             : "nw: every square split along a2 - a1 (the cocircular square has two)";
  return {{"subdivision", subdivision},
          {"triangles", triangles},
          {"neighbours", neighbours},
          {"is_contact", contact},
          {"complementary_area", complementary},
          {"dual_branch", dual},
          {"dual_length", dual_length},
          {"contact_areas", contact_area},
          {"identities",
           {{"bagi_sum_l_outer_d", to_json_number(id.bagi_sum_l_outer_d)},
            {"satake_sum_l_outer_h", to_json_number(id.satake_sum_l_outer_h)},
            {"satake_sum_contact_areas", to_json_number(id.satake_sum_contact_areas)},
            {"triangle_area_sum", to_json_number(id.triangle_area_sum)}}}};
}
json kruyt_rothenburg_section(Lattice lattice) {
  json g, h, left, right, sides;
  for (const PolygonVectors& pv : kruyt_rothenburg_vectors(lattice)) {
    g[pv.label] = number(pv.g);
    h[pv.label] = number(pv.h);
    left[pv.label] = vectors(pv.left);
    right[pv.label] = vectors(pv.right);
  }
  return {{"g", g},
          {"h", h},
          {"polygon_left", left},
          {"polygon_right", right},
          {"sum_l_outer_h", to_json_number(kruyt_rothenburg_sum_l_outer_h(lattice))},
          {"note",
           "eqs. 22-23: polygons of the contact graph; g from the centre (vertex mean) of the polygon left of l = x_j - x_1 to the "
           "one on its right, h = -e g (g turned by +90 degrees); e = (1/A) sum over the contacts 1-j of (u^j - u^1) (x) h^{1j}, e_ik = "
           "(1/A) sum (u^j - u^1)_i h^{1j}_k (the "
           "gradient du_i/dx_k)"}};
}
}  // namespace

json lattice2d_document(Lattice lattice, const ThesisParameters& params) {
  json doc;
  doc["lattice"] = std::string(name(lattice));
  doc["units"] =
      "lengths in units of the branch length l, areas l^2, EMT and stresses k (2D: per unit area), energy density k delta^2 / l^2";
  doc["primitive_vectors"] = json::array({number(primitive_a1(lattice)), number(primitive_a2(lattice))});
  doc["cell_area"] = to_json_number(cell_area(lattice));
  doc["coordination_number"] = coordination_number(lattice);
  doc["contact_labels"] = contact_labels(lattice);
  doc["normals"] = vectors(contact_normals(lattice));
  doc["fabric_sum"] = to_json_number(fabric_sum(lattice));
  doc["fabric_tensor"] = to_json_number(fabric_tensor(lattice));
  json per_contact = json::array();
  for (const V2& n : contact_normals(lattice)) per_contact.push_back(to_json_number(fabric_of_contact(n)));
  doc["fabric_voigt_per_contact"] = per_contact;
  doc["fabric_voigt"] = to_json_number(fabric_voigt(lattice));

  const Elasticity harmonic = elasticity(lattice);
  doc["emt_affine_voigt"] = to_json_number(harmonic.affine);
  {
    const Voigt3& C = harmonic.affine;
    json iso{{"c11_minus_c22", to_json_number(C(0, 0) - C(1, 1))},
             {"c66_minus_half_c11_minus_c12", to_json_number(C(2, 2) - (C(0, 0) - C(0, 1)) / Q23(2))},
             {"c16", to_json_number(C(0, 2))},
             {"c26", to_json_number(C(1, 2))}};
    if (C(0, 1).sign() != 0) {
      iso["c11_over_c12"] = to_json_number(C(0, 0) / C(0, 1));
      iso["c66_over_c12"] = to_json_number(C(2, 2) / C(0, 1));
    }
    iso["note"] = "isotropic in 2D iff c11 = c22, c16 = c26 = 0 and c66 = (c11 - c12)/2";
    doc["emt_isotropy"] = iso;
  }
  const mpq_class l = 2 * params.radius - params.overlap;
  const Q23 x(mpq_class(params.overlap / l));
  const Elasticity pre = elasticity(lattice, x), pre1 = elasticity(lattice, Q23(1));
  doc["emt_prestressed"] = {{"delta_over_l", to_json_number(x)},
                            {"affine_voigt", to_json_number(pre.affine)},
                            {"affine_voigt_d_dx", to_json_number(pre1.affine - harmonic.affine)},
                            {"prestress", to_json_number(pre.prestress)},
                            {"stress_strain_affine_voigt", to_json_number(pre.affine_cauchy)},
                            {"definition",
                             "springs of rest length 2a carrying k delta at the reference (x = delta/l); C = second derivative of "
                             "the energy per area w.r.t. the symmetric strain of x -> (I+eps)x; bond Hessian k[nn - x(I - nn)]. "
                             "stress_strain_affine_voigt: the tangent d sigma/d eps of the 2D Cauchy stress of eq. 11 (tension "
                             "positive, current area). One disk per primitive cell: no internal relaxation (relaxed = affine)"}};

  const EnergyDensity e = energy_density(lattice);
  doc["energy"] = {{"per_contact", to_json_number(e.per_contact)},
                   {"contacts_per_cell", to_json_number(e.contacts_per_cell)},
                   {"cell_total", to_json_number(e.cell_total)},
                   {"from_contact_count", to_json_number(e.from_contact_count)},
                   {"units", "per_contact, cell_total, from_contact_count: k delta^2 (per cell of area cell_area l^2)"}};
  doc["energy_density_coefficient"] = to_json_number(e.coefficient);
  doc["area_fraction"] = to_json_number(exact::PiTimes{Q23::rational(1, 4) / cell_area(lattice)});  // a = l/2
  doc["periodic_area_fraction"] = to_json_number(lattice_area_fraction(lattice, params.radius, params.overlap));
  doc["parameters"] = {{"radius", to_json_number(Q23(params.radius))},
                       {"overlap", to_json_number(Q23(params.overlap))},
                       {"branch_length", to_json_number(Q23(l))},
                       {"energy_density_per_k", to_json_number(e.coefficient * Q23(mpq_class(params.overlap * params.overlap / (l * l))))}};
  doc["kruyt_rothenburg"] = kruyt_rothenburg_section(lattice);
  if (lattice == Lattice::hex2d) {
    doc["delaunay"] = delaunay_section(lattice, Diagonal::ne);
  } else {
    doc["delaunay"] = delaunay_section(lattice, Diagonal::ne);
    doc["delaunay_nw"] = delaunay_section(lattice, Diagonal::nw);
  }
  return doc;
}

}  // namespace grainproof::theory
