// Pictures of a 2D snapshot (disks in the x-y plane) as one standalone SVG file: `grainproof analyze --svg FILE`.
// Drawing only: the cells and their gradients come from the analysis (AnalysisResult::cells, filled by the
// definitions); the geometry layers (contacts, Delaunay triangles, power cells, the vectors of one edge) are the
// analysis' own constructions (find_contacts, Bagi2dSystem, Satake2dSystem, triangle_geometry), drawn as they are.
//
// Layers (each a <g id="layer-NAME">, drawn bottom to top in this order; --svg-layers chooses):
//   color     the cells of one definition filled by one strain component (--svg-color NAME:COMP), a diverging
//             colour map (blue < 0 < red, white at zero) and a colour bar labelled with the component's min and max
//   particles the disks (periodic: the images of a disk crossing the box, clipped to it)
//   power     the power cells (Voronoi cells for equal radii): the dual of the regular triangulation, each side
//             between the power (Dirichlet) centers of its two triangles (eq. 48); a side of the hull a ray
//   delaunay  the Delaunay triangles of the centers (Bagi's space cells, eqs. 12-21; Cambou & Dedecker, Fig. 9)
//   cells     the polygons of one definition's CellSet (cells:NAME; cells: the colour's definition, else the
//             first of kruyt_rothenburg, kuhn, then any): contact polygons (Fig. 6), void cells (Fig. 7)
//   contacts  the contact graph of the drawn snapshot (overlap > 0)
//   box       the periodic box or the walls
//   ids       each disk's id (1-based, as every grainproof output)
//   triangle, polygon, voidcell (svg_polygons.cpp) one cell, NAME:N (the N-th used cell, as cells.<name>) or NAME
//             with --svg-edge M-N (the cell on the left of M -> N; then no vectors layer is added): Cambou &
//             Dedecker's Delaunay triangle with x1 - x0, x2 - x0 (eq. 28); Kruyt & Rothenburg's contact polygon, its
//             center P and per contact g^c, h^c (eq. 23); Kuhn's void cell with b^{i,j} (eq. 25)
//   vectors   the vectors of one edge M-N (--svg-edge): l^MN = x^N - x^M, Bagi's d^MN (eq. 20), Satake's h^MN
//             (eq. 50) with its power-diagram side, and the side vectors b^k, a^k = -b^k/2 (eqs. 15-16) of the faces
//             opposite M and N in each Delaunay triangle around the edge
// Coordinates: the snapshot's, times a power of ten (`data-scale`) so the picture is 100 to 1000 units wide,
// y upwards (SVG y = (y_top - y) scale); a scale bar says how long one length unit is. Periodic cells and
// contacts are drawn by minimum image from their first vertex, with their images that meet the box, clipped.
// Output bytes are deterministic (fixed decimals, no locale, elements in the order of the analysis' lists).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/analysis/pipeline.hpp"

namespace grainproof::explain {

struct SvgColor {
  std::string definition;  // a 2D strain definition with cells (bagi, satake, kruyt_rothenburg, kuhn, ...)
  std::string component;   // e11 e12 e21 e22 (gradient e_ij = du_i/dx_j) or s11 s12 s22 (its symmetric part)
};

struct SvgEdge {
  long m = 0, n = 0;  // disk ids
};

struct SvgOptions {
  std::vector<std::string> layers;  // empty: default_svg_layers() (+ color, vectors when asked)
  std::optional<SvgColor> color;
  std::optional<SvgEdge> edge;
  bool current = false;  // draw the current snapshot (default: the reference)
  std::string title;     // first legend line (e.g. the snapshot's file name); may be empty
};

// Every layer name, in drawing order (bottom to top).
const std::vector<std::string>& svg_layer_names();
// box, particles, contacts.
const std::vector<std::string>& default_svg_layers();

// --svg-layers LIST: comma separated names of svg_layer_names() (cells or cells:NAME), each once, or "all" (every
// layer that needs nothing more: not color, vectors, cells, which need --svg-color, --svg-edge, a definition's cells);
// throws std::invalid_argument naming the option, the value and the rule.
std::vector<std::string> parse_svg_layers(const std::string& text);
// --svg-color NAME:COMP.
SvgColor parse_svg_color(const std::string& text);
// --svg-edge M-N.
SvgEdge parse_svg_edge(const std::string& text);

// The layers drawn: options.layers (or the defaults), with color and vectors added when --svg-color and
// --svg-edge are given; throws std::invalid_argument for color / vectors without their option.
std::vector<std::string> svg_layers(const SvgOptions& options);

// Before the analysis runs: throws std::invalid_argument (naming the option, the value and the rule) for a 3D
// analysis, a colour or cells definition that is not a 2D definition or not asked (--strain); sets
// request.cells when a layer needs the definition's cells.
void prepare_svg_request(analysis::AnalysisRequest& request, const SvgOptions& options, int dimension);

// The SVG document. Throws std::invalid_argument for a definition without cells in `result`, an edge that is
// not an edge of the Delaunay or the regular triangulation, an unknown disk id; std::runtime_error for a
// non-finite coordinate.
std::string render_svg(const analysis::AnalysisRequest& request, const analysis::AnalysisResult& result, const SvgOptions& options);

// The diverging colour map: t in [-1, 1] (clamped) -> "#rrggbb", blue (t = -1) through white (0) to red (1),
// ColorBrewer RdBu's five stops interpolated linearly at 101 levels (t in steps of 0.02); red minus blue
// increases strictly from level to level.
std::string diverging_color(double t);

}  // namespace grainproof::explain
