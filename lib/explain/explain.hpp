// Explain mode of `grainproof analyze --explain` (teaching; lib/explain renders, lib/analysis computes): the worked computation of one edge
// or one sphere, in Markdown, in the thesis' layout.
//   Bagi (secs. 2.2.1, 5.3.1; Tables 16-17, eqs. 162-170): the space cells containing edge m-n, their
//     b^{k(t)} (eq. 15) and a^{k(t)} = -b^{k(t)}/3 (eq. 16) of the two edge nodes, the sum of eq. (20)
//     d^{mn} = (1/4) sum_t (a^{m(t)} - a^{n(t)}), Delta u^{mn} = u^m - u^n, and the edge's contribution
//     Delta u^{mn} (x) d^{mn} / V to e-bar (eq. 21, gradient convention e_ij = du_i/dx_j).
//   Satake (sec. 2.4, eqs. 44-56): the power (Dirichlet) face of contact m-n, its Dirichlet centers (eq. 47),
//     area S_c, dual branch vector h_c (eq. 49), V_c = l.h/3 (eq. 51), u_c, and u_c (x) h_c / V (eq. 56).
//   Best-fit (eqs. 30-33): the sphere's x - x_mean, u - u_mean, the fitted e (x - x_mean) and the residual.
//   Liao, Cambou, Cambou on Delaunay edges (sec. 2.3, eqs. 39-43), 2D and 3D: the fabric tensor
//     F = sum_c l l^T and F^-1, per pair l, Delta u (eq. 40; Liao: the rotation part, eqs. 42-43), g = F^-1 l and
//     the contribution Delta (x) g; for one pair (--edge) or every pair (the whole sum, adding up to the strain).
//   2D (disks, pipeline2d.cpp): Bagi over the Delaunay triangles (b, a = -b/2, d = (1/3) sum, eqs. 15-21 with
//     D = 2), Satake's power-diagram side h (eqs. 48-52, 56), best-fit (eqs. 30-33); exact on hex2d / square2d.
// Every explanation is computed once into a Doc (explain_doc.hpp) and rendered as Markdown or LaTeX.
// Exact values: when the reference snapshot is a perfect HCP of the thesis' generator (every center within
// 1e-12 l of a site of theory/hcp/lattice.hpp about the edge's first sphere, box a lattice vector), each
// vector is also printed exactly in Q(sqrt2, sqrt3), in units of the branch length l, after the double
// value computed from the snapshot was matched to it within 1e-12 relative (else the exact column says so).
// Bagi's exact print uses the subdivision `split` (theory/hcp/space_cells.hpp): "cgal" is the split the
// snapshot's tessellation makes (lib/tessellation/resplit.hpp), "thesis" that of Fig. 36 / Table 16.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/analysis/bagi.hpp"
#include "lib/analysis/pipeline.hpp"
#include "lib/explain/explain_doc.hpp"
#include "lib/explain/svg.hpp"
#include "lib/core/point_set.hpp"
#include "lib/analysis/satake.hpp"
#include "lib/math/vec.hpp"
#include "theory/hcp/lattice.hpp"

namespace grainproof::explain {

using analysis::BagiSystem;
using analysis::SatakeSystem;
using core::PointSet;

// A snapshot that is an exact HCP lattice about one of its spheres.
struct ExactLattice {
  double l = 0;                  // branch length (nearest-neighbour distance)
  math::Vec3<double> origin;     // the A site the exact coordinates are taken from
  std::vector<theory::V3> site;  // per sphere: exact (frame-wrapped position - origin) / l
  theory::V3 box;                // periodic: exact box lengths / l (zero otherwise)
};

// The exact lattice about sphere `center` (index), or nullopt when some position is further than
// rel_tol l from an HCP site (A site at `center`, or `center` a B site) or a periodic box length is not a
// lattice translation.
std::optional<ExactLattice> exact_hcp_lattice(const tessellation::Frame<double>& frame, const core::PointSet<double>& ps,
                                              std::size_t center, double rel_tol = 1e-12);

// What `grainproof analyze --explain KIND` asks: the kind, the edge (sphere ids; 0 0 for the whole sum of
// liao / cambou / cambou_delaunay), the sphere (bestfit), Bagi's split for the exact 3D print.
// kruyt_rothenburg, kuhn, cambou_dedecker (2D): the cell is `cell` (1-based, the order of cells.<name>), else the
// one on the left of --edge M-N, else cell 1. `figure`: the picture beside the explanation (2D), linked from the
// Markdown as written and included in the LaTeX as the same name with .pdf (explain_figure.hpp); empty: none.
struct ExplainOptions {
  analysis::ExplainKind kind = analysis::ExplainKind::none;
  long m = 0, n = 0;
  long sphere = 0;
  std::string split = "cgal";
  long cell = 0;
  std::string figure;
};
const char* explain_kind_name(analysis::ExplainKind kind);
// The ExplainKind of a name; throws std::invalid_argument naming --explain and the value.
analysis::ExplainKind parse_explain_kind(const std::string& text);
bool explain_needs_edge(analysis::ExplainKind kind);  // bagi, satake

// The explanation of `o` for the analysis `r` of request `q` (run_analysis with q.explain = o.kind): 2D or 3D
// by r.dimension. Throws std::invalid_argument naming the option and value (--edge M-N not an edge / contact,
// a 2D-only kind in 3D, ...).
Doc explain_analysis(const analysis::AnalysisRequest& q, const analysis::AnalysisResult& r, const ExplainOptions& o);

// The picture beside the 2D explanation of `o` (o.figure: --explain-figure FILE.svg; explain_figure.cpp): the options
// of render_svg (svg.hpp) that draw the edge or cell the explanation shows -- bagi: the Delaunay triangles and the
// edge's vectors (b, a, d); satake: the power cells and h; kruyt_rothenburg: the polygon with g^c and h^c; kuhn:
// the void cell with b^{i,j}; cambou_dedecker: the Delaunay triangle and its sides. Throws std::invalid_argument
// naming --explain-figure for a 3D analysis or a definition without a picture (liao, cambou, cambou_delaunay, bestfit).
SvgOptions explain_figure_svg(const analysis::AnalysisRequest& q, const analysis::AnalysisResult& r, const ExplainOptions& o);
// The caption under the picture (the same words in Markdown and LaTeX).
std::string explain_figure_caption(const ExplainOptions& o);

// The 3D explanations of Bagi, Satake and best-fit as models, and rendered as Markdown.
Doc bagi_edge_doc(const BagiSystem<double>& system, const core::PointSet<double>& reference, const tessellation::Displacement<double>& u,
                  long m, long n, const std::string& split = "cgal");
Doc satake_edge_doc(const SatakeSystem<double>& system, const core::PointSet<double>& reference,
                    const tessellation::Displacement<double>& u, long m, long n);
Doc bestfit_sphere_doc(const core::PointSet<double>& reference, const std::vector<math::Vec3<double>>& u, const std::vector<char>& in,
                       long id);
std::string explain_bagi_edge(const BagiSystem<double>& system, const core::PointSet<double>& reference,
                              const tessellation::Displacement<double>& u, long m, long n, const std::string& split = "cgal");
std::string explain_satake_edge(const SatakeSystem<double>& system, const core::PointSet<double>& reference,
                                const tessellation::Displacement<double>& u, long m, long n);
std::string explain_bestfit_sphere(const core::PointSet<double>& reference, const std::vector<math::Vec3<double>>& u,
                                   const std::vector<char>& in, long id);

}  // namespace grainproof::explain
