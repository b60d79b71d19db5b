#include "theory/output/tessellation_sections.hpp"

#include "theory/hcp/contacts.hpp"
#include "theory/hcp/dirichlet.hpp"
#include "theory/hcp/space_cells.hpp"
#include "theory/output/json_number.hpp"

namespace grainproof::theory {

using nlohmann::json;

namespace {
Q23 cube(const mpq_class& l) { return Q23(mpq_class(l * l * l)); }

json polygon_json(const std::vector<V3>& poly) {
  json out = json::array();
  for (const auto& v : poly) out.push_back(to_json_number(v));
  return out;
}
}  // namespace

void add_dirichlet_section(json& doc, const ThesisParameters& params) {
  const mpq_class l = 2 * params.radius - params.overlap;
  const auto& labels = contact_labels();
  for (Layer layer : {Layer::A, Layer::B}) {
    const std::string suffix = layer == Layer::A ? "A" : "B";
    const DirichletCell cell = dirichlet_cell(layer);
    json faces = json::array(), areas = json::array();
    for (std::size_t f = 0; f < cell.faces.size(); ++f) {
      const auto& face = cell.faces[f];
      faces.push_back(
          {{"contact", labels[f]}, {"polygon", polygon_json(face.polygon)}, {"area", to_json_number(face.area)}, {"shape", face.shape}});
      areas.push_back(to_json_number(face.area));
    }
    doc["voronoi_vertices_" + suffix] = polygon_json(cell.vertices);
    doc["voronoi_faces_" + suffix] = faces;
    doc["voronoi_face_areas_" + suffix] = areas;                              // eq. (193)
    doc["dual_branch_" + suffix] = to_json_list(dual_branch(layer));          // eq. (49)
    doc["contact_volumes_" + suffix] = to_json_list(contact_volumes(layer));  // eq. (51)
    if (layer == Layer::A) doc["voronoi_cell_volume"] = to_json_number(cell.volume);
  }
  const DirichletCell a = dirichlet_cell(Layer::A);
  const auto split = trapezoid_split(a.faces[0].polygon);       // face 1-2, Fig. 39
  const auto rhombus = rhombus_dimensions(a.faces[6].polygon);  // face 1-8
  doc["voronoi_worked"] = {{"face_1-2",
                            {{"short_side", to_json_number(split.short_side)},
                             {"long_side", to_json_number(split.long_side)},
                             {"height", to_json_number(split.height)},
                             {"rectangle_area", to_json_number(split.rectangle_area)},
                             {"triangles_area", to_json_number(split.triangles_area)}}},
                           {"face_1-8",
                            {{"side_length", to_json_number(rhombus.side)},
                             {"short_diagonal", to_json_number(rhombus.short_diagonal)},
                             {"long_diagonal", to_json_number(rhombus.long_diagonal)},
                             {"area", to_json_number(rhombus.area)}}}};

  // The thesis' Table 22 orientation (n from sphere n to sphere m of edge m-n) and face shapes.
  json t22, t22_normal, t22_face;
  const auto contacts = satake_periodic_contacts();
  for (const auto& [edge, h] : table22_dual_branch()) {
    t22[edge] = to_json_number(h);
    t22_normal[edge] = to_json_number(h / sqrt_exact(math::norm2(h)));
  }
  // Face shape of each Table 22 edge m-n: the face of sphere m's cell (A for m = 1, else a B sphere) whose
  // outward normal points to sphere n.
  const DirichletCell b = dirichlet_cell(Layer::B);
  const auto spheres = thesis_spheres(Layer::A);
  for (const auto& edge : table22_edges()) {
    const int m = std::stoi(edge.substr(0, edge.find('-'))), n = std::stoi(edge.substr(edge.find('-') + 1));
    const V3 dir = spheres[static_cast<std::size_t>(n)] - spheres[static_cast<std::size_t>(m)];
    const V3 unit = dir / sqrt_exact(math::norm2(dir));
    std::string shape = "none";
    for (const auto& face : (m == 1 ? a : b).faces)
      if (face.normal == unit) shape = face.shape;
    t22_face[edge] = shape;
  }
  doc["thesis_conventions"] = {{"dual_branch_table22", t22},
                               {"table22_normal", t22_normal},
                               {"dual_branch_table22_face", t22_face},
                               {"contact_volumes_table22", [] {
                                  json v;
                                  for (const auto& [e, x] : table22_contact_volumes()) v[e] = to_json_number(x);
                                  return v;
                                }()}};
  doc["satake_representative_volume"] = to_json_number(satake_volume());  // eq. (198)
  doc["thesis_parameters"]["satake_representative_volume"] = to_json_number(satake_volume() * cube(l));

  json centers;
  for (const auto& [key, cell] : delaunay_cells_around(Layer::A)) centers[key] = to_json_number(cell.center);
  doc["dirichlet_centers"] = centers;  // eqs. (47), (191), (192)

  auto& id = doc["identities"];
  id["satake_sum_l_outer_h"] = to_json_number(satake_branch_dual_sum());
  id["satake_sum_contact_volumes"] = to_json_number(satake_volume());
  int trapezoids = 0, rhombi = 0, squares = 0;
  for (const auto& f : a.faces) (f.shape == "trapezoid" ? trapezoids : f.shape == "rhombus" ? rhombi : squares)++;
  doc["counts"]["satake_edge_types"] = contacts.size();
  doc["counts"]["voronoi_faces"] = {{"trapezoid", trapezoids}, {"rhombus", rhombi}, {"diamond", rhombi}, {"square", squares}};
  doc["satake_strain_of_internal_shift_unit_y"] = to_json_number(satake_strain_of_internal_shift(V3{Q23(0), Q23(1), Q23(0)}));
}

void add_space_cell_section(json& doc, const ThesisParameters& params) {
  const mpq_class l = 2 * params.radius - params.overlap;
  const SpaceCellSystem thesis = space_cells("thesis");
  json d;
  for (const auto& [name, e] : thesis.unit_edges) d[name] = to_json_number(e.d);
  // The thesis states (after eq. 170) that edge 6-10 has the same cells and so the same d as 1-8: computed.
  {
    const auto sp = thesis_spheres(Layer::A);
    d["6-10"] = to_json_number(complementary_area(thesis, sp[6], sp[10]));
  }
  doc["complementary_area"] = d;                                                // eq. (20), Table 18
  doc["space_cell_volume"] = to_json_number(thesis.unit_cells.front().volume);  // eq. (171)
  doc["representative_volume"] = to_json_number(thesis.unit_volume);            // eq. (172)
  doc["thesis_parameters"]["space_cell_volume"] = to_json_number(thesis.unit_cells.front().volume * cube(l));
  doc["thesis_parameters"]["representative_volume"] = to_json_number(thesis.unit_volume * cube(l));

  auto& id = doc["identities"];
  id["bagi_sum_l_outer_d"] = to_json_number(edge_identity(thesis));
  Q23 vol(0);
  for (const auto& c : thesis.unit_cells) vol += c.volume;
  id["space_cell_volume_sum"] = to_json_number(vol);

  json subs;
  auto names = translation_consistent_subdivisions();
  names.push_back("cgal");
  for (const auto& name : names) {
    const SpaceCellSystem s = space_cells(name);
    json edges;
    for (const auto& [en, e] : s.unit_edges) edges[en] = to_json_number(e.d);
    subs[name] = {{"upper_diagonal", s.upper_diagonal},
                  {"lower_diagonal", s.lower_diagonal},
                  {"bagi_sum_l_outer_d", to_json_number(edge_identity(s))},
                  {"edges", edges},
                  {"bagi_gradient_internal_shift_unit_y", to_json_number(bagi_gradient_internal_shift(s, V3{Q23(0), Q23(1), Q23(0)}))}};
  }
  doc["complementary_area_subdivisions"] = subs;
  doc["space_cell_subdivision_cgal"] = {{"upper_diagonal", delaunay_holes().cgal_upper_diagonal},
                                        {"lower_diagonal", delaunay_holes().cgal_lower_diagonal},
                                        {"translation_consistent", delaunay_holes().cgal_translation_consistent}};

  // The worked example of sec. 5.3.1: the cells around edge 1-8 (Table 16), their b and a vectors
  // (eqs. 162-168, Table 17), and the branch vectors and face areas used on the way.
  json cells, keys = json::array();
  for (const auto& [key, cell] : cells_around_edge(thesis, 1, 8)) {
    json b, a;
    for (std::size_t k = 0; k < 4; ++k) {
      b[cell.label[k]] = to_json_number(cell.b[k]);
      a[cell.label[k]] = to_json_number(cell.a[k]);
    }
    cells[key] = {{"b", b}, {"a", a}, {"volume", to_json_number(cell.volume)}};
    keys.push_back(key);
  }
  const auto s = thesis_spheres(Layer::A);
  auto area = [](const V3& p, const V3& q, const V3& r) {
    const V3 c = math::cross(q - p, r - p);
    return sqrt_exact(math::norm2(c)) / Q23(2);
  };
  doc["bagi_worked"] = {
      {"edge", "1-8"},
      {"cells_of_edge", keys},
      {"cells", cells},
      {"branch", {{"14-1", to_json_number(s[14] - s[1])}, {"14-10", to_json_number(s[14] - s[10])}}},
      {"face_area", {{"8-10-14", to_json_number(area(s[8], s[10], s[14]))}, {"1-10-14", to_json_number(area(s[1], s[10], s[14]))}}}};
  doc["counts"]["bagi_cells_of_edge_1-8"] = keys.size();
  doc["counts"]["bagi_edge_types"] = thesis.unit_edges.size();
  doc["counts"]["bagi_cells_per_reu"] = thesis.unit_cells.size();
}

}  // namespace grainproof::theory
