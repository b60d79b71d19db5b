// explain_analysis (explain.hpp): the explanation asked of `grainproof analyze --explain`, dispatched by kind and
// dimension, and the snapshots as the pipeline analyses them (explain_internal.hpp).
#include <fmt/format.h>

#include <stdexcept>

#include "lib/analysis/contact_listing.hpp"
#include "lib/analysis/planar.hpp"
#include "lib/analysis/rotation.hpp"
#include "lib/explain/explain.hpp"
#include "lib/explain/explain_internal.hpp"
#include "lib/explain/polygon_choice.hpp"

namespace grainproof::explain {

namespace detail {

Analysed analysed(const analysis::AnalysisRequest& q, int dimension) {
  Analysed a;
  a.dimension = dimension;
  if (dimension == 2) {  // pipeline2d.cpp: the planar copies
    const double Lz = analysis::planar_z_length(q.reference.points, q.current.points);
    a.R = analysis::planar(q.reference.points, Lz);
    a.C = analysis::planar(q.current.points, Lz);
    a.selection = analysis::parse_selection(q.selection, a.R);
    a.in = analysis::select(a.R, analysis::planar_selection(a.selection));
    a.measure = analysis::planar_selection_area(a.R, a.selection);
  } else {
    a.R = q.reference.points;
    a.C = q.current.points;
    a.selection = analysis::parse_selection(q.selection, a.R);
    a.in = analysis::select(a.R, a.selection);
    a.measure = analysis::selection_volume(a.R, a.selection);
  }
  a.d = analysis::displacements(a.R, a.C);
  const bool carried = !q.reference.orientation.empty() && !q.current.orientation.empty();
  if (carried && (q.reference.orientation_angles || q.current.orientation_angles))
    a.Q = analysis::relative_rotations(q.reference.orientation, q.current.orientation);
  return a;
}

const analysis::StrainResult<double>* pipeline_strain(const analysis::AnalysisResult& r, const std::string& name) {
  for (const auto& s : r.strains)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace detail

const char* explain_kind_name(analysis::ExplainKind k) {
  using analysis::ExplainKind;
  switch (k) {
    case ExplainKind::bagi:
      return "bagi";
    case ExplainKind::satake:
      return "satake";
    case ExplainKind::bestfit:
      return "bestfit";
    case ExplainKind::liao:
      return "liao";
    case ExplainKind::cambou:
      return "cambou";
    case ExplainKind::cambou_delaunay:
      return "cambou_delaunay";
    case ExplainKind::kruyt_rothenburg:
      return "kruyt_rothenburg";
    case ExplainKind::kuhn:
      return "kuhn";
    case ExplainKind::cambou_dedecker:
      return "cambou_dedecker";
    case ExplainKind::none:
      break;
  }
  return "none";
}

analysis::ExplainKind parse_explain_kind(const std::string& text) {
  using analysis::ExplainKind;
  for (const auto k : {ExplainKind::bagi, ExplainKind::satake, ExplainKind::bestfit, ExplainKind::liao, ExplainKind::cambou,
                       ExplainKind::cambou_delaunay, ExplainKind::kruyt_rothenburg, ExplainKind::kuhn, ExplainKind::cambou_dedecker})
    if (text == explain_kind_name(k)) return k;
  throw std::invalid_argument("--explain " + text +
                              ": not a definition (bagi, satake, bestfit, liao, cambou, cambou_delaunay, kruyt_rothenburg, kuhn, "
                              "cambou_dedecker)");
}

bool explain_needs_edge(analysis::ExplainKind k) {
  using analysis::ExplainKind;
  return k == ExplainKind::bagi || k == ExplainKind::satake;
}

namespace {

Doc explanation_doc(const analysis::AnalysisRequest& q, const analysis::AnalysisResult& r, const ExplainOptions& o) {
  using analysis::ExplainKind;
  const std::string name = explain_kind_name(o.kind);
  if (explain_needs_edge(o.kind) && (o.m == 0 || o.n == 0)) throw std::invalid_argument("--explain " + name + " needs --edge M-N");
  if (o.kind == ExplainKind::bestfit && o.sphere == 0) throw std::invalid_argument("--explain bestfit needs --sphere ID");
  // ids that are not in the snapshot: named with the option that gave them
  const auto check_id = [&](long id, const std::string& option) {
    try {
      analysis::sphere_index(q.reference.points, id);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(option + ": " + e.what());
    }
  };
  if (o.m != 0) check_id(o.m, fmt::format("--edge {}-{}", o.m, o.n)), check_id(o.n, fmt::format("--edge {}-{}", o.m, o.n));
  if (o.kind == ExplainKind::bestfit) check_id(o.sphere, fmt::format("--sphere {}", o.sphere));
  if (o.kind == ExplainKind::kruyt_rothenburg || o.kind == ExplainKind::kuhn || o.kind == ExplainKind::cambou_dedecker) {
    if (r.dimension == 3) {
      const char* why = o.kind == ExplainKind::kruyt_rothenburg
                            ? "Kruyt & Rothenburg's polygons of contacting disks, thesis sec. 2.2.2; in 3D they would be complexly "
                              "shaped polyhedra that the papers do not define, sec. 2.5"
                        : o.kind == ExplainKind::kuhn
                            ? "Kuhn's void cells of the particle graph, thesis sec. 2.2.3; in 3D they would be complexly shaped "
                              "polyhedra that the papers do not define, sec. 2.5"
                            : "Cambou & Dedecker's definition is 'only valid for two dimensional assemblies', thesis sec. 2.2.4; its 3D "
                              "counterpart on the Delaunay tetrahedra is bagi";
      throw std::invalid_argument("--explain " + name + ": a 2D definition (" + why + "); the snapshots are 3D");
    }
    if (o.cell < 0) throw std::invalid_argument(fmt::format("--cell {}: a cell number is 1 or more", o.cell));
    if (o.cell != 0 && o.m != 0)
      throw std::invalid_argument(
          fmt::format("--cell {} and --edge {}-{}: give one of them (the cell by number or by an edge)", o.cell, o.m, o.n));
    detail::CellChoice choice;
    choice.number = o.cell;
    choice.m = o.m;
    choice.n = o.n;
    return detail::explain_polygon_2d(q, r, o.kind, choice);
  }
  if (o.cell != 0)
    throw std::invalid_argument(fmt::format("--cell {}: only for --explain kruyt_rothenburg, kuhn, cambou_dedecker", o.cell));
  if (o.kind == ExplainKind::liao || o.kind == ExplainKind::cambou || o.kind == ExplainKind::cambou_delaunay)
    return detail::explain_pairs(q, r, o.kind, o.m, o.n);
  if (r.dimension == 2) {
    if (o.kind == ExplainKind::bagi) return detail::explain_bagi_2d(q, o.m, o.n);
    if (o.kind == ExplainKind::satake) return detail::explain_satake_2d(q, o.m, o.n);
    if (o.kind == ExplainKind::bestfit) return detail::explain_bestfit_2d(q, o.sphere);
  } else {
    const auto& R = q.reference.points;
    if (o.kind == ExplainKind::bagi) {
      if (!r.bagi || !r.bagi_displacement)
        throw std::logic_error("explain bagi: the analysis kept no Bagi system (request.explain unset?)");
      return bagi_edge_doc(*r.bagi, R, *r.bagi_displacement, o.m, o.n, o.split);
    }
    if (o.kind == ExplainKind::satake) {
      if (!r.satake || !r.satake_displacement)
        throw std::logic_error("explain satake: the analysis kept no Satake system (request.explain unset?)");
      return satake_edge_doc(*r.satake, R, *r.satake_displacement, o.m, o.n);
    }
    if (o.kind == ExplainKind::bestfit) {
      const auto d = r.displacements.u.empty() ? analysis::displacements(R, q.current.points).u : r.displacements.u;
      return bestfit_sphere_doc(R, d, r.in_reference, o.sphere);
    }
  }
  throw std::invalid_argument("--explain: nothing asked");
}

}  // namespace

Doc explain_analysis(const analysis::AnalysisRequest& q, const analysis::AnalysisResult& r, const ExplainOptions& o) {
  if (!o.figure.empty()) explain_figure_svg(q, r, o);  // a kind or dimension without a picture: refused first
  Doc doc = explanation_doc(q, r, o);
  if (!o.figure.empty()) {
    // the picture beside the explanation: after the heading and the set-up paragraph
    Block b;
    b.kind = Block::Kind::figure;
    b.file = o.figure;
    b.line = {text(explain_figure_caption(o))};
    const auto at = doc.blocks.size() >= 2 ? doc.blocks.begin() + 2 : doc.blocks.end();
    doc.blocks.insert(at, b);
  }
  return doc;
}

}  // namespace grainproof::explain
