// The picture beside a 2D explanation (explain.hpp explain_figure_svg): which layers of the SVG picture (svg.hpp)
// draw the edge or cell that `--explain KIND` works through. The cell is chosen as the explanation chooses it
// (polygon_choice.hpp) and handed to the picture as its first counter-clockwise edge, so the picture's cell layer
// (svg_polygons.cpp) finds the same cell whatever the selection.
#include <fmt/format.h>

#include <stdexcept>

#include "lib/analysis/contact_listing.hpp"
#include "lib/analysis/strain2d_cells.hpp"
#include "lib/explain/explain.hpp"
#include "lib/explain/explain_internal.hpp"
#include "lib/explain/polygon_choice.hpp"

namespace grainproof::explain {

std::string explain_figure_caption(const ExplainOptions& o) {
  using analysis::ExplainKind;
  switch (o.kind) {
    case ExplainKind::bagi:
      return fmt::format("Figure: edge {}-{} with Bagi's b^k, a^k (eqs. 15-16) and d (eq. 20) over the Delaunay triangles.", o.m, o.n);
    case ExplainKind::satake:
      return fmt::format("Figure: contact {}-{} with Satake's h (eq. 50) and its side of the power diagram.", o.m, o.n);
    case ExplainKind::kruyt_rothenburg:
      return "Figure: the contact polygon with its center P and, per contact c, Kruyt & Rothenburg's g^c and h^c (eq. 23).";
    case ExplainKind::kuhn:
      return "Figure: the void cell i with Kuhn's edge vectors b^{i,j} (eq. 25, Fig. 8).";
    case ExplainKind::cambou_dedecker:
      return "Figure: the Delaunay triangle e with its vertices x0, x1, x2 and the sides of eq. 28.";
    default:
      break;
  }
  return "Figure";
}

SvgOptions explain_figure_svg(const analysis::AnalysisRequest& q, const analysis::AnalysisResult& r, const ExplainOptions& o) {
  using analysis::ExplainKind;
  const std::string name = explain_kind_name(o.kind);
  if (r.dimension != 2)
    throw std::invalid_argument("--explain-figure " + o.figure +
                                ": the pictures are of 2D snapshots (SVG, disks in the x-y plane), and this analysis is 3D");
  SvgOptions s;
  s.title = "grainproof analyze --explain " + name;
  switch (o.kind) {
    case ExplainKind::bagi:
      s.layers = {"box", "particles", "delaunay", "ids"};
      s.edge = SvgEdge{o.m, o.n};
      return s;
    case ExplainKind::satake:
      s.layers = {"box", "particles", "power", "ids"};
      s.edge = SvgEdge{o.m, o.n};
      return s;
    case ExplainKind::kruyt_rothenburg:
    case ExplainKind::kuhn:
    case ExplainKind::cambou_dedecker:
      break;
    default:
      throw std::invalid_argument("--explain-figure " + o.figure + ": --explain " + name +
                                  " has no picture (pictures: bagi, satake, kruyt_rothenburg, kuhn, cambou_dedecker in 2D)");
  }
  const detail::Analysed a = detail::analysed(q, 2);
  detail::CellChoice c;
  c.number = o.cell;
  c.m = o.m;
  c.n = o.n;
  std::vector<tessellation::Node> v;
  if (o.kind == ExplainKind::cambou_dedecker) {
    const analysis::Bagi2dSystem<double> bagi(a.R, a.selection);
    const auto& t = bagi.triangles();
    const auto& tri = t.tessellation().triangles[detail::choose_triangle(t, c, o.m != 0 ? "--edge" : "--cell")];
    v = {tri[0], tri[1]};
    s.layers = {"box", "particles", "delaunay", "ids", "triangle"};
  } else {
    const analysis::ContactPolygons2d<double> p(a.R, a.selection, name.c_str());
    v = p.faces().faces[detail::choose_contact_face(p, c, o.m != 0 ? "--edge" : "--cell")].vertices;
    s.layers = {"box", "particles", "contacts", "ids", o.kind == ExplainKind::kuhn ? "voidcell" : "polygon"};
  }
  s.edge = SvgEdge{analysis::sphere_id(a.R, v[0].sphere), analysis::sphere_id(a.R, v[1].sphere)};
  return s;
}

}  // namespace grainproof::explain
