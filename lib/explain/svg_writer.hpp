// The pieces of the SVG renderer (svg.cpp: options, document, legend; svg_layers.cpp: the geometry layers).
// Internal to lib/explain (not installed).
#pragma once

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/analysis/pipeline.hpp"
#include "lib/analysis/strain2d_cells.hpp"
#include "lib/analysis/strain2d_polygons.hpp"
#include "lib/core/point_set.hpp"
#include "lib/explain/svg.hpp"
#include "lib/math/vec.hpp"

namespace grainproof::explain::svg_detail {

using V = math::Vec3<double>;

// A coordinate or length of the SVG in user units (100 to 1000 across the picture): three decimals, never
// "-0.000". Throws std::runtime_error for a non-finite number (no NaN reaches the file).
inline std::string num(double v) {
  if (!std::isfinite(v)) throw std::runtime_error(fmt::format("--svg: a coordinate of the picture is not finite ({})", v));
  std::string s = fmt::format("{:.3f}", v);
  if (s == "-0.000") s = "0.000";
  return s;
}

// A value printed for a reader (labels, legend): 4 significant digits.
inline std::string value_text(double v) {
  if (!std::isfinite(v)) throw std::runtime_error(fmt::format("--svg: a labelled value is not finite ({})", v));
  return fmt::format("{:.4g}", v == 0 ? 0.0 : v);
}

// A value kept exactly in a data- attribute (shortest round-trip decimal).
inline std::string exact_text(double v) {
  if (!std::isfinite(v)) throw std::runtime_error(fmt::format("--svg: a value is not finite ({})", v));
  return fmt::format("{}", v == 0 ? 0.0 : v);
}

// Text content or attribute value with &, <, >, " escaped.
inline std::string escape(const std::string& s) {
  std::string o;
  for (const char c : s) {
    if (c == '&')
      o += "&amp;";
    else if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

// The drawn snapshot and the map from its coordinates to the SVG's.
struct Scene {
  core::PointSet<double> points;         // planar copy (analysis/planar.hpp) of the drawn snapshot
  std::vector<V> x;                      // positions, wrapped into the periodic box (as the tessellation's frame)
  bool periodic = false, boxed = false;  // boxed: periodic or walls (a box to draw and clip to)
  std::array<double, 2> low{}, length{};
  double x0 = 0, y1 = 0, scale = 1;        // X = (x - x0) scale, Y = (y1 - y) scale
  double width = 0, height = 0, unit = 1;  // the picture region in user units; unit = max(width, height) / 100
  std::map<long, std::size_t> index_of;    // disk id -> index

  double X(double x) const { return (x - x0) * scale; }
  double Y(double y) const { return (y1 - y) * scale; }
  std::string pt(const V& p) const { return num(X(p[0])) + "," + num(Y(p[1])); }
  long id(std::size_t i) const { return points.id.empty() ? long(i) + 1 : points.id[i]; }
  // The index of disk `id`; throws std::invalid_argument naming `what` (the option and value) and the ids.
  std::size_t index(long id, const std::string& what) const;
  const char* clip() const { return boxed ? "clip-box" : "clip-view"; }
};

// Periodic: the shifts (in box lengths) at which the points' bounding box grown by `pad` meets the box; else {0, 0}.
std::vector<std::array<int, 2>> image_shifts(const Scene& s, const std::vector<V>& p, double pad);
// Path data "M x,y L x,y ... [Z]" of the polyline `p` and, periodic, of each image that meets the box.
std::string path_data(const Scene& s, const std::vector<V>& p, bool closed, double pad = 0);
// The positions of a cell's vertices (disk ids): the first wrapped, each next at the minimum image of the one before.
std::vector<V> cell_polygon(const Scene& s, const analysis::CellResult& c, const std::string& what);

struct LegendItem {
  std::string swatch;  // line | dashed | disk | fill | none
  std::string color;
  std::string text;
};

struct LayerOut {
  std::string svg;  // the layer's elements
  std::vector<LegendItem> legend;
};

// An arrow from `from` along `v` (snapshot units) with a label "main^sup" at its tip; class "vector", data-name
// "main^sup", data-vector the components (exact). Width and head in the scene's units; the label at the tip
// (label_side 0) or beside the arrow, on its left (1) or right (-1).
std::string arrow(const Scene& s, const V& from, const V& v, const std::string& color, const std::string& main, const std::string& sup,
                  double width_units, int label_side = 0);

LayerOut particles_layer(const Scene& s);
LayerOut ids_layer(const Scene& s);
LayerOut contacts_layer(const Scene& s);
LayerOut box_layer(const Scene& s);
LayerOut delaunay_layer(const Scene& s, const analysis::Bagi2dSystem<double>& bagi);
LayerOut power_layer(const Scene& s, const analysis::Satake2dSystem<double>& satake);
LayerOut cells_layer(const Scene& s, const analysis::CellSet& cells);
// One cell with its vectors (svg_polygons.cpp); `layer` is "NAME:N" (the N-th used cell, the order of
// cells.<name>) or "NAME" (the cell on the left of --svg-edge M -> N). Throws std::invalid_argument naming the layer.
LayerOut polygon_layer(const Scene& s, const analysis::ContactPolygons2d<double>& p, const std::string& layer,
                       const std::optional<SvgEdge>& edge);  // Kruyt & Rothenburg's g^c, h^c
LayerOut voidcell_layer(const Scene& s, const analysis::ContactPolygons2d<double>& p, const std::string& layer,
                        const std::optional<SvgEdge>& edge);  // Kuhn's b^{i,j}
LayerOut triangle_layer(const Scene& s, const analysis::Bagi2dSystem<double>& bagi, const std::string& layer,
                        const std::optional<SvgEdge>& edge);  // Cambou & Dedecker's triangle
// The vectors of edge M-N; bagi or satake may be null (not an edge there). Throws std::invalid_argument if the
// edge is in neither.
LayerOut vectors_layer(const Scene& s, const analysis::Bagi2dSystem<double>& bagi, const analysis::Satake2dSystem<double>& satake,
                       const SvgEdge& edge);

}  // namespace grainproof::explain::svg_detail
