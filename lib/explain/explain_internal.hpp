// Shared pieces of the explanations of lib/explain that the pipeline's result does not keep: the snapshots as
// analysed (3D as stored, 2D the planar copies of pipeline2d.cpp), their displacements, selection and rotations,
// and the exact 2D lattice of a planar snapshot. Internal to lib/explain.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/analysis/pipeline.hpp"
#include "lib/explain/explain_doc.hpp"
#include "lib/explain/explain_format.hpp"
#include "theory/lattice2d/lattice2d.hpp"

namespace grainproof::explain::detail {

// The snapshots as the pipeline analyses them (pipeline.cpp / pipeline2d.cpp, the same calls).
struct Analysed {
  int dimension = 3;
  core::PointSet<double> R, C;  // 2D: planar copies
  core::Selection selection;
  std::vector<char> in;                   // the selected particles of the reference
  analysis::DisplacementField<double> d;  // reference -> current (analysis::displacements)
  std::vector<math::Mat3<double>> Q;      // per particle rotation (eqs. 42-43), empty: none
  std::optional<double> measure;          // the selection's volume (3D) or area (2D), if it has one
  const char* particle() const { return dimension == 2 ? "disk" : "sphere"; }
  const char* particles() const { return dimension == 2 ? "disks" : "spheres"; }
};
Analysed analysed(const analysis::AnalysisRequest& q, int dimension);

// A planar snapshot that is an exact hex2d or square2d lattice (theory/lattice2d) about one of its disks.
struct ExactLattice2d {
  theory::lattice2d::Lattice lattice = theory::lattice2d::Lattice::hex2d;
  double l = 0;                                // branch length (nearest-neighbour distance)
  std::vector<theory::lattice2d::V2> site;     // per disk: exact (position as stored - that of `center`) / l
  std::array<theory::lattice2d::V2, 2> box{};  // periodic: the box sides / l, exact (zero otherwise)
};
// Nearest site i a1 + j a2 of `lattice` to r (units of l), if within tol max(1, |r|).
std::optional<theory::lattice2d::V2> snap2d(const D3& r, theory::lattice2d::Lattice lattice, double tol);
// The exact lattice about disk `center` (hex2d tried first), or nullopt when some position is further than
// rel_tol l from a site, or a periodic box side is not a lattice translation.
std::optional<ExactLattice2d> exact_lattice2d(const core::PointSet<double>& planar, std::size_t center, double rel_tol = 1e-12);
inline D3 to_d(const theory::lattice2d::V2& v) { return {v.x.to_double(), v.y.to_double(), 0.0}; }
inline bool matches2(const D3& d, const theory::lattice2d::V2& e, double scale) { return norm(d - to_d(e) * scale) <= 1e-12 * scale; }
inline Span exact2(const theory::lattice2d::V2& v) { return exact_vec({v.x, v.y}); }

// The exact branch vector (units l) of sites i -> j whose double value (units l) is `l`: site[j] - site[i] plus
// the box translation the double value says (periodic), or nullopt when it does not match within 1e-12.
std::optional<theory::V3> exact_branch(const std::vector<theory::V3>& site, const theory::V3& box, std::size_t i, std::size_t j,
                                       const D3& l, bool periodic);

// The strain of `name` the pipeline computed (nullptr if it was not asked).
const analysis::StrainResult<double>* pipeline_strain(const analysis::AnalysisResult& r, const std::string& name);

Doc explain_pairs(const analysis::AnalysisRequest& q, const analysis::AnalysisResult& r, analysis::ExplainKind kind, long m, long n);
Doc explain_bagi_2d(const analysis::AnalysisRequest& q, long m, long n);
Doc explain_satake_2d(const analysis::AnalysisRequest& q, long m, long n);
Doc explain_bestfit_2d(const analysis::AnalysisRequest& q, long id);
struct CellChoice;  // polygon_choice.hpp
// kruyt_rothenburg, kuhn (one contact polygon / void cell) and cambou_dedecker (one Delaunay triangle), then the sum
// over every used cell (explain_polygons.cpp).
Doc explain_polygon_2d(const analysis::AnalysisRequest& q, const analysis::AnalysisResult& r, analysis::ExplainKind kind,
                       const CellChoice& choice);

}  // namespace grainproof::explain::detail
