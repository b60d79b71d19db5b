// Which cell an explanation or a picture of the 2D polygon definitions shows (internal to lib/explain): a contact
// polygon / void cell of the reference contact graph (Kruyt & Rothenburg, Kuhn; lib/analysis/strain2d_polygons.hpp)
// or a Delaunay triangle (Cambou & Dedecker), chosen by its number N (1-based, in the order of the used cells:
// the order of `cells.<name>` in `analyze --cells --json`) or by a directed edge M-N (disk ids): the cell on the
// left of M -> N (the one whose counter-clockwise boundary runs from M to N). Without either: cell 1.
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <stdexcept>
#include <string>

#include "lib/analysis/contact_listing.hpp"
#include "lib/analysis/strain2d_polygons.hpp"

namespace grainproof::explain::detail {

struct CellChoice {
  long number = 0;    // 1-based among the used cells; 0: by edge or the first
  long m = 0, n = 0;  // the directed edge M -> N (disk ids); 0 0: none
};

// The face index (into faces().faces) of the chosen used contact polygon. `what` names the option in errors.
inline std::size_t choose_contact_face(const analysis::ContactPolygons2d<double>& p, const CellChoice& c, const std::string& what) {
  const auto& faces = p.faces().faces;
  const auto& R = p.reference();
  if (c.m != 0) {
    const std::size_t M = analysis::sphere_index(R, c.m), N = analysis::sphere_index(R, c.n);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (!p.face_used()[f]) continue;
      const auto& v = faces[f].vertices;
      for (std::size_t k = 0; k < v.size(); ++k)
        if (v[k].sphere == M && v[(k + 1) % v.size()].sphere == N) return f;
    }
    throw std::invalid_argument(fmt::format(
        "{} {}-{}: no used contact polygon has the contact {} -> {} on its counter-clockwise boundary (disks {} and {} are not in "
        "contact, or the contact bounds no used polygon on that side: try {}-{}, or choose by number with --cell N, 1 to {})",
        what, c.m, c.n, c.m, c.n, c.m, c.n, c.n, c.m, p.faces_used()));
  }
  const long want = c.number == 0 ? 1 : c.number;
  if (want < 1 || std::size_t(want) > p.faces_used())
    throw std::invalid_argument(
        fmt::format("{} {}: not a used contact polygon (there are {}: 1 to {})", what, want, p.faces_used(), p.faces_used()));
  long k = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (p.face_used()[f] && ++k == want) return f;
  throw std::logic_error("choose_contact_face: face count");
}

// The triangle index (into tessellation().triangles) of the chosen used Delaunay triangle.
inline std::size_t choose_triangle(const analysis::Triangles2d<double>& t, const CellChoice& c, const std::string& what) {
  const auto& ts = t.tessellation().triangles;
  if (c.m != 0) {
    const std::size_t M = analysis::sphere_index(t.reference(), c.m), N = analysis::sphere_index(t.reference(), c.n);
    for (std::size_t k = 0; k < ts.size(); ++k) {
      if (!t.triangle_used()[k]) continue;
      for (std::size_t j = 0; j < 3; ++j)
        if (ts[k][j].sphere == M && ts[k][(j + 1) % 3].sphere == N) return k;
    }
    throw std::invalid_argument(fmt::format(
        "{} {}-{}: no used Delaunay triangle has the edge {} -> {} on its counter-clockwise boundary (not a Delaunay edge, or on "
        "the boundary of the used triangles on that side: try {}-{}, or choose by number with --cell N, 1 to {})",
        what, c.m, c.n, c.m, c.n, c.n, c.m, t.triangles_used()));
  }
  const long want = c.number == 0 ? 1 : c.number;
  if (want < 1 || std::size_t(want) > t.triangles_used())
    throw std::invalid_argument(
        fmt::format("{} {}: not a used Delaunay triangle (there are {}: 1 to {})", what, want, t.triangles_used(), t.triangles_used()));
  long k = 0;
  for (std::size_t i = 0; i < ts.size(); ++i)
    if (t.triangle_used()[i] && ++k == want) return i;
  throw std::logic_error("choose_triangle: triangle count");
}

}  // namespace grainproof::explain::detail
