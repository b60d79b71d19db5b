// The cell layers of the SVG picture (svg.hpp): one contact polygon with Kruyt & Rothenburg's g^c and h^c
// (eqs. 22-23), one void cell with Kuhn's b^{i,j} (eqs. 24-26), one Delaunay triangle of Cambou & Dedecker
// (eqs. 27-29). Every vector drawn is the analysis' own (lib/analysis/strain2d_polygons.hpp:
// kruyt_rothenburg_vectors, polygon_center_offset, kuhn_edge_vectors), never recomputed.
#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "lib/explain/polygon_choice.hpp"
#include "lib/explain/svg_writer.hpp"

namespace grainproof::explain::svg_detail {

namespace {

// "NAME:N" -> N (1-based), "NAME" -> 0 (the cell of --svg-edge).
detail::CellChoice cell_choice(const std::string& layer, const std::optional<SvgEdge>& edge) {
  detail::CellChoice c;
  const auto colon = layer.find(':');
  if (colon != std::string::npos) {
    c.number = std::stol(layer.substr(colon + 1));  // checked by parse_svg_layers
    return c;
  }
  if (!edge) throw std::invalid_argument("--svg-layers " + layer + ": needs a cell, " + layer + ":N (N = 1, 2, ...) or --svg-edge M-N");
  c.m = edge->m, c.n = edge->n;
  return c;
}

std::string ids_of(const Scene& s, const std::vector<tessellation::Node>& v) {
  std::string t;
  for (const auto& n : v) t += (t.empty() ? "" : " ") + std::to_string(s.id(n.sphere));
  return t;
}

// The cell's vertices in the scene's coordinates: the analysis' (frame) positions shifted so that the first is the
// scene's wrapped position of its disk (both wrap alike; the shift is zero or a box translation).
std::vector<V> scene_vertices(const Scene& s, const std::vector<V>& x, const std::vector<tessellation::Node>& v) {
  const V shift = s.x[v[0].sphere] - x[0];
  std::vector<V> p;
  for (const auto& q : x) p.push_back(q + shift);
  return p;
}

std::string outline(const Scene& s, const std::vector<V>& p, const std::string& cls, const std::string& ids, long number) {
  std::string d;
  for (std::size_t i = 0; i < p.size(); ++i) d += (i == 0 ? "M" : " L") + s.pt(p[i]);
  return fmt::format(
             R"(<path class="{}" data-cell="{}" data-vertices="{}" fill="#fdb863" fill-opacity="0.25" stroke="#e66101" stroke-width="{}" d="{} Z"/>)",
             cls, number, ids, num(0.5 * s.unit), d) +
         "\n";
}

long used_number(const std::vector<char>& used, std::size_t index) {
  long k = 0;
  for (std::size_t i = 0; i <= index; ++i) k += used[i] ? 1 : 0;
  return k;
}

// The contact polygon a cell layer draws (`NAME:N`, or the one --svg-edge runs along), its number among the used
// faces and its vertices in scene coordinates: what the polygon and void-cell layers both start from.
struct ChosenFace {
  const tessellation::ContactFace& face;
  long number;
  std::vector<V> x;
};
ChosenFace chosen_face(const Scene& s, const analysis::ContactPolygons2d<double>& p, const std::string& layer,
                       const std::optional<SvgEdge>& edge) {
  const std::size_t f = detail::choose_contact_face(
      p, cell_choice(layer, edge), "--svg-layers " + layer + (edge && layer.find(':') == std::string::npos ? " --svg-edge" : ""));
  const auto& face = p.faces().faces[f];
  return {face, used_number(p.face_used(), f), scene_vertices(s, p.vertices(face), face.vertices)};
}

}  // namespace

LayerOut polygon_layer(const Scene& s, const analysis::ContactPolygons2d<double>& p, const std::string& layer,
                       const std::optional<SvgEdge>& edge) {
  const ChosenFace c = chosen_face(s, p, layer, edge);
  const auto& face = c.face;
  const long number = c.number;
  const auto& x = c.x;
  const std::size_t m = x.size();
  const V P = x[0] + analysis::polygon_center_offset(x);  // eq. (23): the polygon's center
  const auto hc = analysis::kruyt_rothenburg_vectors(p);
  LayerOut o;
  o.svg += outline(s, x, "polygon-cell", ids_of(s, face.vertices), number);
  o.svg += fmt::format(R"(<circle class="polygon-center" data-x="{}" data-y="{}" cx="{}" cy="{}" r="{}" fill="#5e3c99"/>)",
                       exact_text(P[0]), exact_text(P[1]), num(s.X(P[0])), num(s.Y(P[1])), num(0.8 * s.unit)) +
           "\n";
  for (std::size_t k = 0; k < m; ++k) {
    const auto& st = face.steps[k];
    const V h = st.sign > 0 ? hc[st.edge] : -hc[st.edge];  // eq. (23), along the step k -> k+1
    const V g{-h[1], h[0], 0.0};                           // h = rot_cw(g): g from the right polygon's center to P
    const V mid = (x[k] + x[(k + 1) % m]) * 0.5;
    const std::string sup = std::to_string(s.id(face.vertices[k].sphere)) + "," + std::to_string(s.id(face.vertices[(k + 1) % m].sphere));
    o.svg += arrow(s, P - g, g, "#5e3c99", "g", sup, 0.35, 1);
    o.svg += arrow(s, mid, h, "#1b7837", "h", sup, 0.45);
  }
  o.legend.push_back(
      {"fill", "#fdb863", fmt::format("contact polygon {} ({} disks), center P\n(vertex mean): Kruyt & Rothenburg", number, m)});
  o.legend.push_back(
      {"line", "#5e3c99", "g^{c}: from the center of the polygon on the right\nof contact c to P (boundary: from mid c) (eq. 23)"});
  o.legend.push_back({"line", "#1b7837", "h^{c} = -e g^{c}: g turned clockwise, parallel\nto the branch, at its middle (eqs. 22-23)"});
  return o;
}

LayerOut voidcell_layer(const Scene& s, const analysis::ContactPolygons2d<double>& p, const std::string& layer,
                        const std::optional<SvgEdge>& edge) {
  const ChosenFace c = chosen_face(s, p, layer, edge);
  const auto& face = c.face;
  const long number = c.number;
  const auto& x = c.x;
  const std::size_t m = x.size();
  const auto b = analysis::kuhn_edge_vectors(x);  // eq. (25)'s b^{i,j}
  LayerOut o;
  o.svg += outline(s, x, "void-cell", ids_of(s, face.vertices), number);
  const std::string i = std::to_string(number);
  for (std::size_t j = 0; j < m; ++j) {
    const V mid = (x[j] + x[(j + 1) % m]) * 0.5;
    o.svg += arrow(s, mid, b[j], "#b2182b", "b", i + "," + std::to_string(j), 0.45);
  }
  for (std::size_t j = 0; j < m; ++j)
    o.svg += fmt::format(R"(<text class="label vertex-label" x="{}" y="{}" font-size="{}" fill="#b2182b">{}</text>)",
                         num(s.X(x[j][0]) + 0.8 * s.unit), num(s.Y(x[j][1]) - 0.8 * s.unit), num(2.4 * s.unit), j) +
             "\n";
  o.legend.push_back({"fill", "#fdb863", fmt::format("void cell i = {} ({} edges; vertex j at disk j): Kuhn", number, m)});
  o.legend.push_back(
      {"line", "#b2182b", "b^{i,j}: edge j (vertex j to j+1) turned clockwise,\nthe outward normal times its length (eq. 25, Fig. 8)"});
  return o;
}

LayerOut triangle_layer(const Scene& s, const analysis::Bagi2dSystem<double>& bagi, const std::string& layer,
                        const std::optional<SvgEdge>& edge) {
  const auto& t = bagi.triangles();
  const std::size_t c = detail::choose_triangle(
      t, cell_choice(layer, edge), "--svg-layers " + layer + (edge && layer.find(':') == std::string::npos ? " --svg-edge" : ""));
  const auto& tri = t.tessellation().triangles[c];
  const std::vector<tessellation::Node> nodes{tri[0], tri[1], tri[2]};
  const auto xa = t.nodes(tri);
  const auto x = scene_vertices(s, {xa[0], xa[1], xa[2]}, nodes);
  const long number = used_number(t.triangle_used(), c);
  LayerOut o;
  o.svg += outline(s, x, "delaunay-triangle", ids_of(s, nodes), number);
  o.svg += arrow(s, x[0], x[1] - x[0], "#2166ac", "x1 - x0", "", 0.45, -1);
  o.svg += arrow(s, x[0], x[2] - x[0], "#2166ac", "x2 - x0", "", 0.45, 1);
  for (std::size_t k = 0; k < 3; ++k)
    o.svg += fmt::format(R"(<text class="label vertex-label" x="{}" y="{}" font-size="{}" fill="#2166ac">x{}</text>)",
                         num(s.X(x[k][0]) + 0.8 * s.unit), num(s.Y(x[k][1]) - 0.8 * s.unit), num(2.4 * s.unit), k) +
             "\n";
  o.legend.push_back(
      {"fill", "#fdb863", fmt::format("Delaunay triangle e = {} (x0, x1, x2 counter-\nclockwise): Cambou & Dedecker", number)});
  o.legend.push_back({"line", "#2166ac", "x1 - x0, x2 - x0: a^e [x1 - x0, x2 - x0] =\n[u1 - u0, u2 - u0] (eq. 28)"});
  return o;
}

}  // namespace grainproof::explain::svg_detail
