// The worked 2D polygon definitions at one cell (explain_internal.hpp): Kruyt & Rothenburg (thesis sec. 2.2.2,
// eqs. 22-23) and Kuhn (sec. 2.2.3, eqs. 24-26) on one contact polygon / void cell of the reference contact graph,
// Cambou & Dedecker (sec. 2.2.4, eqs. 27-29) on one Delaunay triangle; then the sum over every used cell, which is
// the strain `analyze` prints. Every number is the analysis' own (lib/analysis/strain2d_polygons.hpp:
// kruyt_rothenburg_pieces, kruyt_rothenburg_vectors, kuhn_edge_vectors, kuhn_relative_displacements, kuhn_q,
// kuhn_cell_gradient, cambou_dedecker_triangle_gradient and the three *_strain sums), never recomputed here.
// Exact columns on an exact hex2d / square2d lattice (theory/lattice2d): the cell's vertices snapped to lattice
// vectors (units of the branch length l), and from them the center, areas, g, h and b in Q(sqrt2, sqrt3), printed
// after the double value matched them within 1e-12 relative; Kruyt & Rothenburg's whole h^c is also matched to the
// theory's (kruyt_rothenburg_vectors of theory/lattice2d/cells2d.hpp).
#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <stdexcept>

#include "lib/analysis/contact_listing.hpp"
#include "lib/analysis/strain2d_cells.hpp"
#include "lib/analysis/strain2d_polygons.hpp"
#include "lib/explain/explain_internal.hpp"
#include "lib/explain/polygon_choice.hpp"
#include "theory/lattice2d/cells2d.hpp"

namespace grainproof::explain::detail {

namespace {

namespace L2 = theory::lattice2d;
using analysis::sphere_id;

std::string node_label(const core::PointSet<double>& ps, const tessellation::Node& n) {
  std::string s = std::to_string(sphere_id(ps, n.sphere));
  if (n.image[0] != 0 || n.image[1] != 0) s += fmt::format("[{},{}]", int(n.image[0]), int(n.image[1]));
  return s;
}

std::string vertex_list(const core::PointSet<double>& ps, const std::vector<tessellation::Node>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + node_label(ps, n);
  return s;
}

std::string header_line(const std::optional<ExactLattice2d>& lat) {
  if (!lat) return "The positions are not an exact hex2d or square2d lattice (within 1e-12 l): double values only.";
  return fmt::format(
      "The positions are an exact {} lattice (within 1e-12 l, theory/lattice2d) with branch length l = {}: exact values in units of "
      "l (lengths l, areas l^2).",
      L2::name(lat->lattice), num(lat->l));
}

L2::V2 rot_cw(const L2::V2& v) { return {v.y, -v.x}; }  // (x, y) -> (y, -x), as analysis::rotate_cw

// The cell's vertices as exact lattice vectors relative to its first (units l), if every offset snaps.
std::optional<std::vector<L2::V2>> exact_offsets(const std::optional<ExactLattice2d>& lat, const std::vector<D3>& x) {
  if (!lat) return std::nullopt;
  std::vector<L2::V2> y;
  for (const auto& p : x) {
    const auto s = snap2d((p - x[0]) / lat->l, lat->lattice, 1e-12);
    if (!s) return std::nullopt;
    y.push_back(*s);
  }
  return y;
}

L2::Q23 exact_area(const std::vector<L2::V2>& y) {
  L2::Q23 s(0);
  for (std::size_t k = 1; k + 1 < y.size(); ++k) s += L2::cross(y[k] - y[0], y[k + 1] - y[0]);
  return s / L2::Q23(2);
}

bool area_matches(double a, const L2::Q23& e, double l) { return std::abs(a - e.to_double() * l * l) <= 1e-12 * l * l; }

Span m2(const std::string& md, const std::string& tex) { return math(md, tex); }

// The vertex table of a cell: k, disk, x_k - x_0 (and exact).
void vertex_table(Doc& doc, const core::PointSet<double>& R, const std::vector<tessellation::Node>& v, const std::vector<D3>& x,
                  const std::optional<std::vector<L2::V2>>& y, const char* index) {
  std::vector<std::vector<Line>> rows;
  for (std::size_t k = 0; k < v.size(); ++k) {
    std::vector<Line> row{{text(std::to_string(k))}, {text(node_label(R, v[k]))}, {vec2(x[k] - x[0])}};
    if (y) row.push_back({exact2((*y)[k])});
    rows.push_back(row);
  }
  std::vector<Line> head{{math(index)}, {text("disk")}, {math(fmt::format("x_{0} - x_0", index), fmt::format("x_{0} - x_0", index))}};
  if (y) head.push_back({text("exact / l")});
  doc.table(head, rows);
}

// The closing section: the sum over every used cell (area-weighted mean of the cells' gradients) and the strain.
void sum_section(Doc& doc, const analysis::PolygonStrain<double>& ps, const analysis::AnalysisResult& r, const std::string& name,
                 const std::string& cells_word, const Line& formula, const std::string& eq) {
  tessellation::CascadeSum<math::Mat3<double>> s;
  tessellation::CascadeSum<double> A;
  for (const auto& c : ps.cells) s.add(c.gradient * c.area), A.add(c.area);
  const math::Mat3<double> mean = s.value() * (1.0 / A.value());
  doc.heading(3, {text(fmt::format("Sum over all {} used {}: the strain", ps.cells.size(), cells_word))});
  doc.equation(formula, eq);
  doc.paragraph({text(fmt::format("A = sum of the {} areas = ", cells_word)), number(A.value()), text("; "),
                 math("(1/A) sum_i A^i e^i", "\\frac{1}{A} \\sum_i A^i e^i"), text(" =")});
  doc.matrix(mean, 2);
  const auto* printed = pipeline_strain(r, name);
  const auto& g = printed ? printed->gradient : ps.strain.gradient;
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 2; ++j) diff = std::max(diff, std::abs(mean(i, j) - g(i, j))), scale = std::max(scale, std::abs(g(i, j)));
  doc.paragraph({text(printed ? fmt::format("strain.{} as analyze prints it (--strain {}):", name, name)
                              : fmt::format("strain.{} (what --strain {} prints, the same call):", name, name))});
  doc.matrix(g, 2);
  doc.paragraph(
      {text(fmt::format("largest difference of the two: {} ({} relative to the largest entry; round-off of the order of the "
                        "summation)",
                        num(diff), scale > 0 ? num(diff / scale) : std::string("0")))});
}

}  // namespace

Doc explain_polygon_2d(const analysis::AnalysisRequest& q, const analysis::AnalysisResult& r, analysis::ExplainKind kind,
                       const CellChoice& choice) {
  using analysis::ExplainKind;
  const Analysed a = analysed(q, 2);
  Doc doc;
  const std::string what = choice.m != 0 ? "--edge" : "--cell";
  if (kind == ExplainKind::cambou_dedecker) {
    const analysis::Bagi2dSystem<double> bagi(a.R, a.selection);  // pipeline2d.cpp: the Delaunay triangles of Bagi in 2D
    const auto& t = bagi.triangles();
    const std::size_t c = choose_triangle(t, choice, what);
    const auto& tri = t.tessellation().triangles[c];
    const std::vector<tessellation::Node> nodes{tri[0], tri[1], tri[2]};
    const auto xa = t.nodes(tri);
    const std::vector<D3> x{xa[0], xa[1], xa[2]};
    const auto u = t.displacement_to(a.C);
    const auto d = analysis::planar_node_displacements(t.frame(), u, nodes);
    const auto g = analysis::cambou_dedecker_triangle_gradient(xa, std::array<D3, 3>{d[0], d[1], d[2]});  // eq. (28)
    long cell_no = 0;
    for (std::size_t k = 0; k <= c; ++k) cell_no += t.triangle_used()[k] ? 1 : 0;
    const auto lat = exact_lattice2d(a.R, tri[0].sphere);
    const auto y = exact_offsets(lat, x);
    doc.heading(2, {text(fmt::format("Cambou & Dedecker in 2D: Delaunay triangle {} (disks {}) (thesis sec. 2.2.4, eqs. 27-29, Figs. 9-10)",
                                     cell_no, vertex_list(a.R, nodes)))});
    doc.paragraph({text(fmt::format("Reference snapshot: {} disks, {} Delaunay triangles used (a triangle is used when its three disks "
                                    "are selected). Triangle {} is number {} of cells.cambou_dedecker (analyze --cells --json). ",
                                    a.R.size(), t.triangles_used(), cell_no, cell_no)),
                   text(header_line(lat))});
    doc.heading(3, {text("The triangle e (counter-clockwise) and its displacements")});
    std::vector<std::vector<Line>> rows;
    for (std::size_t k = 0; k < 3; ++k) {
      std::vector<Line> row{{text(std::to_string(k))}, {text(node_label(a.R, nodes[k]))}, {vec2(x[k] - x[0])}, {vec2(d[k])}};
      if (y) row.push_back({exact2((*y)[k])});
      rows.push_back(row);
    }
    std::vector<Line> head{{math("k")}, {text("disk")}, {math("x_k - x_0")}, {math("u_k")}};
    if (y) head.push_back({text("exact x_k - x_0 / l")});
    doc.table(head, rows);
    doc.equation({math("A^e = (x_1 - x_0) x (x_2 - x_0) / 2", "A^e = (x_1 - x_0) \\times (x_2 - x_0) / 2"), math(" = "), number(g.area)},
                 "");
    if (y) {
      const auto Ae = exact_area(*y);
      doc.paragraph(area_matches(g.area, Ae, lat->l)
                        ? Line{text("exact: "), math("A^e = "), exact(Ae), text(" l^2")}
                        : Line{text("(exact area not printed: the double differs from the lattice's by more than 1e-12 relative)")});
    }
    doc.heading(3, {text("The displacement gradient of the triangle")});
    doc.paragraph({text("The displacement is linear in each triangle, "), math("u^e(x) = a^e x + u_0^e", "u^e(x) = a^e x + u^e_0"),
                   text(" (eq. 28), so "),
                   math("a^e [x_1 - x_0, x_2 - x_0] = [u_1 - u_0, u_2 - u_0]", "a^e [x_1 - x_0,\\ x_2 - x_0] = [u_1 - u_0,\\ u_2 - u_0]"),
                   text(" (solved by Cramer's rule; gradient convention a_ij = du_i/dx_j):")});
    doc.matrix(g.gradient, 2);
    math::Mat3<double> eps, om;
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t j = 0; j < 2; ++j)
        eps(i, j) = 0.5 * (g.gradient(i, j) + g.gradient(j, i)), om(i, j) = 0.5 * (g.gradient(i, j) - g.gradient(j, i));
    doc.equation({math("epsilon^e = (a^e + a^e^T) / 2", "\\epsilon^e = (a^e + a^{e\\,T}) / 2")}, "29");
    doc.matrix(eps, 2);
    doc.equation({math("omega^e = (a^e - a^e^T) / 2", "\\omega^e = (a^e - a^{e\\,T}) / 2")}, "29");
    doc.matrix(om, 2);
    const auto all = analysis::cambou_dedecker_strain(t, u);
    sum_section(doc, all, r, "cambou_dedecker", "triangles",
                {math("a = <a^e> = sum_e A^e a^e / sum_e A^e", "\\bar a = \\langle a^e \\rangle = \\sum_e A^e a^e \\big/ \\sum_e A^e"),
                 text(" (the area-weighted mean; its symmetric part is eq. 27's strain)")},
                "27");
    return doc;
  }

  const char* name = kind == ExplainKind::kuhn ? "kuhn" : "kruyt_rothenburg";
  const analysis::ContactPolygons2d<double> p(a.R, a.selection, name);  // pipeline2d.cpp: the same call
  const std::size_t f = choose_contact_face(p, choice, what);
  const auto& face = p.faces().faces[f];
  const auto x = p.vertices(face);
  const std::size_t m = x.size();
  const auto u = p.displacement_to(a.C);
  const auto d = analysis::planar_node_displacements(p.frame(), u, face.vertices);
  long cell_no = 0;
  for (std::size_t k = 0; k <= f; ++k) cell_no += p.face_used()[k] ? 1 : 0;
  const auto lat = exact_lattice2d(a.R, face.vertices[0].sphere);
  const auto y = exact_offsets(lat, x);
  const double Ai = p.face_area()[f];
  const auto& fc = p.faces();
  const std::string setup = fmt::format(
      "Reference snapshot: {} disks; the contact graph (overlapping or touching disks) has {} bounded faces, {} used (a cell is used "
      "when all its disks are selected), total area A = {}; {} disks take no part ({} rattlers with fewer than 2 contacts, then "
      "dangling chains and islands, lib/tessellation/contact_faces2d.hpp). Cell {} is number {} of cells.{} (analyze --cells --json). ",
      a.R.size(), fc.faces.size(), p.faces_used(), num(p.area()), fc.pruned, fc.rattlers, cell_no, cell_no, name);

  if (kind == ExplainKind::kruyt_rothenburg) {
    doc.heading(2, {text(fmt::format("Kruyt & Rothenburg in 2D: contact polygon {} ({} disks: {}) (thesis sec. 2.2.2, eqs. 22-23, Fig. 6)",
                                     cell_no, m, vertex_list(a.R, face.vertices)))});
    doc.paragraph({text(setup), text(header_line(lat))});
    doc.heading(3, {text("The polygon (counter-clockwise) and its center")});
    vertex_table(doc, a.R, face.vertices, x, y, "k");
    const D3 P = analysis::polygon_center_offset(x);  // eq. (23)'s center, relative to x_0
    doc.equation({math("P - x_0 = (1/m) sum_k (x_k - x_0)", "P - x_0 = \\frac{1}{m} \\sum_k (x_k - x_0)"), math(" = "), vec2(P)}, "");
    doc.paragraph({text(fmt::format("P: the polygon's center (the mean of its m = {} vertices, as theory/lattice2d), area ", m)),
                   math("A^i = "), number(Ai), text(" (shoelace).")});
    std::optional<L2::V2> Pe;
    if (y) {
      L2::V2 s{};
      for (const auto& v : *y) s += v;
      Pe = s / L2::Q23(long(m));
      const auto Ae = exact_area(*y);
      if (matches2(P, *Pe, lat->l) && area_matches(Ai, Ae, lat->l))
        doc.paragraph({text("exact: "), math("P - x_0 = "), exact2(*Pe), text(" l, "), math("A^i = "), exact(Ae), text(" l^2")});
      else
        Pe.reset();
    }
    const auto pieces = analysis::kruyt_rothenburg_pieces(x);  // eq. (23), this polygon's share
    const auto hc = analysis::kruyt_rothenburg_vectors(p);     // eq. (23), both polygons
    // the polygon on the other side of each step: the used face that walks the same edge the other way
    std::vector<long> other(m, 0);
    std::vector<long> face_number(fc.faces.size(), 0);
    for (std::size_t k = 0, c = 0; k < fc.faces.size(); ++k)
      if (p.face_used()[k]) face_number[k] = long(++c);
    for (std::size_t k = 0; k < m; ++k)
      for (std::size_t o = 0; o < fc.faces.size() && other[k] == 0; ++o) {
        if (!p.face_used()[o]) continue;
        for (std::size_t s = 0; s < fc.faces[o].steps.size(); ++s)
          if (fc.faces[o].steps[s].edge == face.steps[k].edge && fc.faces[o].steps[s].sign != face.steps[k].sign && !(o == f && s == k)) {
            other[k] = face_number[o];
            break;
          }
      }
    doc.heading(3, {text("The vectors g and h of each contact of the polygon")});
    doc.paragraph({text("For contact c (branch "), math("l^c = x_{k+1} - x_k", "l^c = x_{k+1} - x_k"),
                   text(", the polygon i on its left), "), math("g^c"),
                   text(" joins the center of the polygon on its right to the center P of polygon i (on the boundary of the used "
                        "cells: from the middle of the branch to P); this polygon's part of it is "),
                   math("P - mid_k", "P - \\mathrm{mid}_k"), text(", and "), math("h^c = -e g^c", "h^c_i = -e_{ij} g^c_j"),
                   text(" (eq. 23: g turned clockwise, parallel to l) is the sum of the two polygons' parts.")});
    std::vector<std::vector<Line>> rows, urows;
    const auto thy = lat ? L2::kruyt_rothenburg_vectors(lat->lattice) : std::vector<L2::PolygonVectors>{};
    std::size_t exact_h = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const auto& st = face.steps[k];
      const D3 h_full = st.sign > 0 ? hc[st.edge] : -hc[st.edge];
      const D3 g_full{-h_full[1], h_full[0], 0.0};  // h = rot_cw(g) -> g = rot_ccw(h)
      const D3 l = x[(k + 1) % m] - x[k];
      const D3 gk = analysis::rotate_cw(pieces[k]) * -1.0;  // rot_cw twice is -1: -rot_cw(rot_cw(P - mid)) = P - mid
      std::vector<Line> row{{text(std::to_string(k))},
                            {text(node_label(a.R, face.vertices[k]) + " -> " + node_label(a.R, face.vertices[(k + 1) % m]))},
                            {vec2(l)},
                            {vec2(gk)},
                            {vec2(pieces[k])},
                            {text(other[k] ? std::to_string(other[k]) : "none (boundary)")},
                            {vec2(g_full)},
                            {vec2(h_full)}};
      if (y) {
        const L2::V2 le = (*y)[(k + 1) % m] - (*y)[k];
        const L2::V2 mid = ((*y)[(k + 1) % m] + (*y)[k]) / L2::Q23(2);
        std::string cell;
        Line ex;
        if (Pe && matches2(pieces[k], rot_cw(*Pe - mid), lat->l)) ex = {text("h_k = "), exact2(rot_cw(*Pe - mid))};
        for (const auto& pv : thy) {
          const int sg = pv.branch == le ? 1 : pv.branch == -le ? -1 : 0;
          if (sg == 0) continue;
          const L2::V2 he = sg > 0 ? pv.h : -pv.h;
          if (matches2(h_full, he, lat->l)) {
            ex = ex + Line{text(ex.empty() ? "" : "; "), math("h^c = "), exact2(he), text(fmt::format(" (theory contact {})", pv.label))};
            ++exact_h;
          }
          break;
        }
        if (ex.empty()) ex = {text("(no exact match)")};
        row.push_back(ex);
      }
      rows.push_back(row);
      const D3 du = d[(k + 1) % m] - d[k];
      urows.push_back({{text(std::to_string(k))}, {vec2(du)}, {vec2(pieces[k])}});
    }
    std::vector<Line> head{{math("k")},
                           {text("contact")},
                           {math("l^c")},
                           {m2("g_k = P - mid_k", "g_k = P - \\mathrm{mid}_k")},
                           {m2("h_k = -e g_k", "h_k = -e\\, g_k")},
                           {text("polygon on the right")},
                           {math("g^c")},
                           {math("h^c")}};
    if (y) head.push_back({text("exact / l")});
    doc.table(head, rows);
    if (y)
      doc.paragraph(
          {text(fmt::format("{} of the {} whole h^c match theory/lattice2d kruyt_rothenburg_vectors({}) exactly (a contact on "
                            "the boundary of the used cells has only this polygon's part).",
                            exact_h, m, L2::name(lat->lattice)))});
    doc.heading(3, {text("The polygon's gradient")});
    doc.paragraph({text("Per contact "), math("Delta u^c = u_{k+1} - u_k", "\\Delta u^c = u_{k+1} - u_k"),
                   text(" (the relative translation of the two centers). Summed over the polygon's contacts with this polygon's "
                        "parts h_k, eq. 22 restricted to the polygon gives its gradient (each contact's other part belongs to the "
                        "polygon on its right):")});
    doc.table({{math("k")}, {math("Delta u^c", "\\Delta u^c")}, {math("h_k")}}, urows);
    std::size_t idx = 0;
    const auto all = analysis::kruyt_rothenburg_strain(p, u);
    for (std::size_t k = 0; k < f; ++k) idx += p.face_used()[k] ? 1 : 0;
    doc.equation({math("e^i = (1/A^i) sum_k Delta u^c (x) h_k", "e^i_{ij} = \\frac{1}{A^i} \\sum_k \\Delta u_j^c\\, h_{k,i}")}, "22");
    doc.paragraph({text("(gradient convention e_ij = du_i/dx_j; the thesis writes eq. 22 as the transpose, Delta u_j h_i):")});
    doc.matrix(all.cells[idx].gradient, 2);
    sum_section(doc, all, r, "kruyt_rothenburg", "polygons",
                {math("e = (1/A) sum_c Delta u^c (x) h^c", "\\bar e_{ij} = \\frac{1}{A} \\sum_c \\Delta u_j^c\\, h_i^c"),
                 text(fmt::format(" over the {} contacts that bound a used polygon (what analyze computes) = (1/A) sum_i A^i e^i",
                                  all.strain.n_used))},
                "22");
    return doc;
  }

  // Kuhn
  doc.heading(2, {text(fmt::format("Kuhn in 2D: void cell {} ({} edges: disks {}) (thesis sec. 2.2.3, eqs. 24-26, Figs. 7-8)", cell_no, m,
                                   vertex_list(a.R, face.vertices)))});
  doc.paragraph({text(setup), text(header_line(lat))});
  doc.heading(3, {text(fmt::format("The void cell i = {} of the particle graph (counter-clockwise)", cell_no))});
  vertex_table(doc, a.R, face.vertices, x, y, "k");
  doc.paragraph({math("A^i = "), number(Ai), text(" (shoelace)")});
  if (y) {
    const auto Ae = exact_area(*y);
    if (area_matches(Ai, Ae, lat->l)) doc.paragraph({text("exact: "), math("A^i = "), exact(Ae), text(" l^2")});
  }
  const auto b = analysis::kuhn_edge_vectors(x);
  const auto du = analysis::kuhn_relative_displacements(d);
  doc.heading(3, {text("The edge vectors b and relative displacements of the cell")});
  doc.paragraph({text("Edge j runs from vertex j to vertex j + 1; "),
                 math("b^{i,j} = rot_cw(x_{j+1} - x_j)", "b^{i,j} = \\mathrm{rot}_{cw}(x_{j+1} - x_j)"),
                 text(" is its outward normal times its length (Fig. 8), "),
                 math("u^{i,j} = u_{j+1} - u_j", "\\hat u^{i,j} = u_{j+1} - u_j"),
                 text(" the relative displacement of its two disks (eq. 25's relative velocity, here over the step).")});
  std::vector<std::vector<Line>> rows;
  for (std::size_t j = 0; j < m; ++j) {
    std::vector<Line> row{{text(std::to_string(j))},
                          {text(node_label(a.R, face.vertices[j]) + " -> " + node_label(a.R, face.vertices[(j + 1) % m]))},
                          {vec2(b[j])},
                          {vec2(du[j])}};
    if (y) {
      const L2::V2 be = rot_cw((*y)[(j + 1) % m] - (*y)[j]);
      row.push_back(matches2(b[j], be, lat->l) ? Line{exact2(be)} : Line{text("(no exact match)")});
    }
    rows.push_back(row);
  }
  std::vector<Line> head{{math("j")}, {text("edge")}, {math("b^{i,j}")}, {math("u^{i,j}", "\\hat u^{i,j}")}};
  if (y) head.push_back({text("exact b / l")});
  doc.table(head, rows);
  doc.heading(3, {text(fmt::format("The matrix Q^{}", m))});
  doc.paragraph({text(fmt::format(
                     "Q^m from Kuhn's assumption (the velocity linear along each edge): "
                     "Q_{{j1 j2}} = 3 (2 delta - m) / m with delta = (j1 - j2) mod m, Q_jj = 0 (lib/analysis/"
                     "strain2d_polygons.hpp kuhn_q; {}).",
                     m == 3 ? "for m = 3 this is eq. 26" : "the thesis prints m = 3 only, eq. 26, and refers to Kuhn (1997) for m >= 4")),
                 text("")});
  const auto Qe = analysis::kuhn_q<Q23>(m);
  std::vector<std::vector<Line>> qrows;
  std::vector<Line> qhead{{text("j1, j2")}};
  for (std::size_t j = 0; j < m; ++j) qhead.push_back({text(std::to_string(j))});
  for (std::size_t j1 = 0; j1 < m; ++j1) {
    std::vector<Line> row{{text(std::to_string(j1))}};
    for (std::size_t j2 = 0; j2 < m; ++j2) row.push_back({exact(Qe[j1 * m + j2])});
    qrows.push_back(row);
  }
  doc.table(qhead, qrows);
  if (m == 3)
    doc.equation({math("Q^3 = [[0, 1, -1], [-1, 0, 1], [1, -1, 0]]",
                       "Q^3 = \\begin{bmatrix} 0 & 1 & -1 \\\\ -1 & 0 & 1 \\\\ 1 & -1 & 0 \\end{bmatrix}")},
                 "26");
  const auto c = analysis::kuhn_cell_gradient(x, d);  // eq. (25)
  doc.heading(3, {text("The cell's gradient")});
  doc.equation({math("L^i = 1/(6 A^i) sum_{j1,j2} Q^m_{j1 j2} u^{i,j1} (x) b^{i,j2}",
                     "\\bar L^i = \\frac{1}{6 A^i} \\sum_{j_1, j_2} Q^{m}_{j_1 j_2}\\, \\hat u^{i,j_1} \\otimes b^{i,j_2}")},
               "25");
  doc.paragraph({text("(gradient convention L_ij = du_i/dx_j):")});
  doc.matrix(c.gradient, 2);
  const auto all = analysis::kuhn_strain(p, u);
  sum_section(doc, all, r, "kuhn", "void cells", {math("L = (1/A) sum_i A^i L^i", "\\bar L = \\frac{1}{A} \\sum_{i} A^i \\bar L^i")}, "24");
  return doc;
}

}  // namespace grainproof::explain::detail
