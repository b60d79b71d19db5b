// The SVG picture of a 2D snapshot (svg.hpp): the options, the document (view, clip paths, layers in order) and
// the legend with the colour bar. The geometry layers are in svg_layers.cpp.
#include "lib/explain/svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "lib/analysis/planar.hpp"
#include "lib/explain/svg_writer.hpp"

namespace grainproof::explain {

namespace {

using svg_detail::escape;
using svg_detail::LayerOut;
using svg_detail::LegendItem;
using svg_detail::num;
using svg_detail::Scene;
using svg_detail::V;
using svg_detail::value_text;

const std::vector<std::string> kComponents = {"e11", "e12", "e21", "e22", "s11", "s12", "s22"};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string layer_base(const std::string& layer) { return layer.substr(0, layer.find(':')); }

// The definition a "cells:NAME" layer names ("" for plain "cells").
std::string cells_name(const std::vector<std::string>& layers) {
  for (const auto& l : layers)
    if (l.rfind("cells:", 0) == 0) return l.substr(6);
  return "";
}

// The layers of one cell (svg_polygons.cpp): triangle, polygon, voidcell, each NAME or NAME:N.
bool is_cell_layer(const std::string& layer) {
  const std::string b = layer_base(layer);
  return b == "triangle" || b == "polygon" || b == "voidcell";
}

bool positive_number(const std::string& t) {
  if (t.empty() || t.size() > 9) return false;
  for (const char c : t)
    if (c < '0' || c > '9') return false;
  return std::stol(t) > 0;
}

bool has_layer(const std::vector<std::string>& layers, const std::string& name) {
  return std::any_of(layers.begin(), layers.end(), [&](const std::string& l) { return layer_base(l) == name; });
}

// The component's value of a cell's gradient e_ij = du_i/dx_j (s: the symmetric part).
double component_value(const math::Mat3<double>& g, const std::string& c) {
  const int i = c[1] - '1', j = c[2] - '1';
  return c[0] == 'e' ? g(i, j) : 0.5 * (g(i, j) + g(j, i));
}

std::string component_text(const std::string& c) {
  const char i = c[1], j = c[2];
  if (c[0] == 'e') return fmt::format("e{}{} = du{}/dx{}", i, j, i, j);
  if (i == j) return fmt::format("s{}{} = e{}{}", i, j, i, j);  // the diagonal of the symmetric part is the gradient's
  return fmt::format("s{}{} = (e{}{} + e{}{}) / 2", i, j, i, j, j, i);
}

const analysis::CellSet* find_cells(const analysis::AnalysisResult& r, const std::string& name) {
  for (const auto& c : r.cells)
    if (c.name == name) return &c;
  return nullptr;
}

std::string cell_set_names(const analysis::AnalysisResult& r) {
  std::vector<std::string> n;
  for (const auto& c : r.cells) n.push_back(c.name);
  return n.empty() ? "none" : join(n, ", ");
}

// The definition whose cells the cells layer draws.
const analysis::CellSet& chosen_cells(const analysis::AnalysisResult& r, const SvgOptions& o, const std::vector<std::string>& layers) {
  std::string name = cells_name(layers);
  if (name.empty() && o.color) name = o.color->definition;
  if (!name.empty()) {
    if (const auto* c = find_cells(r, name)) return *c;
    throw std::invalid_argument(
        fmt::format("--svg-layers cells:{}: the analysis gave no cells of {} (cells computed: {})", name, name, cell_set_names(r)));
  }
  for (const char* pref : {"kruyt_rothenburg", "kuhn"})
    if (const auto* c = find_cells(r, pref)) return *c;
  if (!r.cells.empty()) return r.cells.front();
  throw std::invalid_argument(
      "--svg-layers cells: the analysis gave no cells (ask a definition with cells in --strain, e.g. kruyt_rothenburg, kuhn, bagi, "
      "or name one: cells:NAME)");
}

// The legend: the lines of the title and of every layer, the colour bar, the scale bar. x, y: its top left.
struct Legend {
  const Scene& s;
  double x, y, f;  // f: the font size
  std::string svg;
  double x_left = x;

  std::size_t widest = 0;  // the longest line, in characters (the column's width)
  // A line of text; "^{...}" is a superscript.
  void text(const std::string& t, double size, const std::string& color = "#000000", const std::string& cls = "legend") {
    std::string body;
    std::size_t chars = 0;
    for (std::size_t i = 0; i < t.size();) {
      if (t.compare(i, 2, "^{") == 0 && t.find('}', i) != std::string::npos) {
        const std::size_t e = t.find('}', i);
        const std::string sup = t.substr(i + 2, e - i - 2);
        body += R"(<tspan dy="-0.45em" font-size="70%">)" + escape(sup) + R"(</tspan><tspan dy="0.45em"> </tspan>)";
        chars += sup.size();
        i = e + 1;
      } else {
        body += escape(std::string(1, t[i]));
        ++chars, ++i;
      }
    }
    widest = std::max(widest, std::size_t(std::lround(chars * size / f + (x - x_left) / (0.55 * f))));
    svg += fmt::format(R"(<text class="{}" x="{}" y="{}" font-size="{}" fill="{}">{}</text>)", cls, num(x), num(y + 0.8 * size), num(size),
                       color, body) +
           "\n";
    y += 1.35 * size;
  }
  void item(const LegendItem& it) {
    const auto lines = split(it.text, '\n');
    const double sw = 4 * s.unit, cy = y + 0.5 * f;
    if (it.swatch == "line" || it.swatch == "dashed")
      svg +=
          fmt::format(R"(<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="{}" stroke-width="{}"{}/>)", num(x), num(cy), num(x + sw), num(cy),
                      it.color, num(0.5 * s.unit), it.swatch == "dashed" ? fmt::format(R"( stroke-dasharray="{}")", num(s.unit)) : "") +
          "\n";
    else if (it.swatch == "disk")
      svg += fmt::format(R"(<circle cx="{}" cy="{}" r="{}" fill="{}" stroke="#555555" stroke-width="{}"/>)", num(x + 0.5 * sw), num(cy),
                         num(0.45 * f), it.color, num(0.15 * s.unit)) +
             "\n";
    const double x0 = x;
    x += sw + 1.2 * s.unit;
    for (const auto& l : lines) text(l, f, it.swatch == "none" ? it.color : "#000000");
    x = x0;
    y += 0.25 * f;
  }
};

}  // namespace

const std::vector<std::string>& svg_layer_names() {
  static const std::vector<std::string> names = {"color", "particles", "power",    "delaunay", "cells",    "contacts",
                                                 "box",   "ids",       "triangle", "polygon",  "voidcell", "vectors"};
  return names;
}

const std::vector<std::string>& default_svg_layers() {
  static const std::vector<std::string> names = {"box", "particles", "contacts"};
  return names;
}

std::vector<std::string> parse_svg_layers(const std::string& text) {
  if (text == "all") {  // every layer that needs nothing more: not color, cells, vectors (--svg-color, a definition, --svg-edge)
    std::vector<std::string> all;
    for (const auto& l : svg_layer_names())
      if (l != "color" && l != "vectors" && l != "cells" && !is_cell_layer(l)) all.push_back(l);
    return all;
  }
  std::vector<std::string> out;
  for (const auto& l : split(text, ',')) {
    const std::string base = layer_base(l);
    const bool known = std::find(svg_layer_names().begin(), svg_layer_names().end(), base) != svg_layer_names().end();
    if (!known || (l != base && (base != "cells" || l.size() == 6) && !(is_cell_layer(base) && positive_number(l.substr(base.size() + 1)))))
      throw std::invalid_argument(
          fmt::format("--svg-layers {}: \"{}\" is not a layer; the layers are {} (cells:NAME: the cells of "
                      "definition NAME; triangle, polygon, voidcell: one cell, NAME:N the N-th or NAME with --svg-edge M-N the "
                      "one on the left of M -> N), comma separated, or all",
                      text, l, join(svg_layer_names(), ", ")));
    if (has_layer(out, base)) throw std::invalid_argument(fmt::format("--svg-layers {}: layer {} is named twice", text, base));
    out.push_back(l);
  }
  if (out.empty()) throw std::invalid_argument("--svg-layers \"" + text + "\": names no layer (e.g. particles,contacts,delaunay)");
  return out;
}

SvgColor parse_svg_color(const std::string& text) {
  const auto colon = text.find(':');
  SvgColor c;
  if (colon != std::string::npos) c.definition = text.substr(0, colon), c.component = text.substr(colon + 1);
  if (colon == std::string::npos || c.definition.empty() ||
      std::find(kComponents.begin(), kComponents.end(), c.component) == kComponents.end())
    throw std::invalid_argument(
        fmt::format("--svg-color {}: must be NAME:COMPONENT, NAME a 2D strain definition with cells (e.g. bagi, "
                    "satake, kuhn) and COMPONENT one of e11, e12, e21, e22 (the gradient e_ij = du_i/dx_j) or "
                    "s11, s12, s22 (its symmetric part)",
                    text));
  return c;
}

SvgEdge parse_svg_edge(const std::string& text) {
  const auto v = split(text, '-');
  SvgEdge e;
  char* e1 = nullptr;
  char* e2 = nullptr;
  if (v.size() == 2 && !v[0].empty() && !v[1].empty()) e.m = std::strtol(v[0].c_str(), &e1, 10), e.n = std::strtol(v[1].c_str(), &e2, 10);
  if (v.size() != 2 || !e1 || !e2 || *e1 != '\0' || *e2 != '\0' || e.m <= 0 || e.n <= 0 || e.m == e.n)
    throw std::invalid_argument("--svg-edge " + text + ": must be M-N, two different disk ids (1-based), e.g. 12-13");
  return e;
}

std::vector<std::string> svg_layers(const SvgOptions& o) {
  auto layers = o.layers.empty() ? default_svg_layers() : o.layers;
  if (has_layer(layers, "color") && !o.color)
    throw std::invalid_argument("--svg-layers color: needs --svg-color NAME:COMPONENT (which definition's cells, which component)");
  if (has_layer(layers, "vectors") && !o.edge) throw std::invalid_argument("--svg-layers vectors: needs --svg-edge M-N (which edge)");
  if (o.color && !has_layer(layers, "color")) layers.push_back("color");
  // --svg-edge adds the edge's vectors, unless it chooses the cell of a cell layer named without a number
  const bool edge_for_cell = std::any_of(layers.begin(), layers.end(), [](const std::string& l) { return is_cell_layer(l); });
  if (o.edge && !has_layer(layers, "vectors") && !edge_for_cell) layers.push_back("vectors");
  // drawing order: svg_layer_names()
  std::vector<std::string> ordered;
  for (const auto& name : svg_layer_names())
    for (const auto& l : layers)
      if (layer_base(l) == name) ordered.push_back(l);
  return ordered;
}

void prepare_svg_request(analysis::AnalysisRequest& q, const SvgOptions& o, int dimension) {
  if (dimension != 2)
    throw std::invalid_argument(
        fmt::format("--svg: draws a 2D snapshot (disks in the x-y plane), and this analysis is {}D; for 3D write the cells to VTK for "
                    "ParaView (--cells-vtk FILE)",
                    dimension));
  const auto layers = svg_layers(o);
  const auto check = [&](const std::string& option, const std::string& name) {
    const auto& d2 = analysis::strain_definitions_2d();
    if (std::find(d2.begin(), d2.end(), name) == d2.end())
      throw std::invalid_argument(
          fmt::format("{}: \"{}\" is not a 2D strain definition (the 2D definitions: {})", option, name, join(d2, ", ")));
    if (!analysis::strain_asked(q, name, 2))
      throw std::invalid_argument(
          fmt::format("{}: the definition {} is not computed; add it to --strain (e.g. --strain {})", option, name, name));
    q.cells = true;
  };
  if (o.color) check("--svg-color " + o.color->definition + ":" + o.color->component, o.color->definition);
  if (has_layer(layers, "cells")) {
    const std::string name = cells_name(layers);
    if (!name.empty()) check("--svg-layers cells:" + name, name);
    q.cells = true;
  }
}

std::string diverging_color(double t) {
  // ColorBrewer RdBu, 5 classes, from t = -1 (blue) to t = 1 (red)
  static constexpr int stops[5][3] = {{5, 113, 176}, {146, 197, 222}, {247, 247, 247}, {244, 165, 130}, {202, 0, 32}};
  if (!(t >= -1)) t = -1;  // also NaN: the caller never passes one (values are checked finite)
  if (t > 1) t = 1;
  // 101 levels (t in steps of 0.02), so that rounding each channel cannot undo the order: per level R - B grows by
  // at least 0.04 * 56 = 2.24 (the flattest stop pair), more than the 1 that rounding can take away
  const double u = std::round((t + 1) * 50) / 25;  // 0..4
  const int k = std::min(3, int(std::floor(u)));
  const double w = u - k;
  int c[3];
  for (int a = 0; a < 3; ++a) c[a] = int(std::lround(stops[k][a] + w * (stops[k + 1][a] - stops[k][a])));
  return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
}

std::string render_svg(const analysis::AnalysisRequest& q, const analysis::AnalysisResult& r, const SvgOptions& o) {
  const int dim = r.dimension;
  if (dim != 2)
    throw std::invalid_argument(
        "--svg: draws a 2D snapshot (disks in the x-y plane), and this analysis is 3D; for 3D write the cells to VTK "
        "for ParaView (--cells-vtk FILE)");
  const auto layers = svg_layers(o);
  const auto& R0 = q.reference.points;
  const auto& C0 = q.current.points;
  const auto& drawn0 = o.current ? C0 : R0;
  const double Lz = analysis::planar_z_length(R0, C0);

  Scene s;
  s.points = analysis::planar(drawn0, Lz);
  analysis::check_input_magnitudes(s.points, o.current ? "current snapshot" : "reference snapshot");
  s.x = core::wrapped_positions(s.points);
  s.periodic = s.points.boundary == core::Boundary::periodic;
  s.boxed = s.points.boundary != core::Boundary::open;
  for (int a = 0; a < 2; ++a) s.low[a] = s.points.box_low[a], s.length[a] = s.points.box_length[a];
  for (std::size_t i = 0; i < s.x.size(); ++i) s.index_of[s.id(i)] = i;
  if (s.x.empty()) throw std::invalid_argument("--svg: the snapshot holds no disk");

  // the view: the box (periodic, walls) and every disk, plus a margin of 4 %
  double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}, hi[2] = {-lo[0], -lo[1]};
  if (s.periodic)
    for (int a = 0; a < 2; ++a) lo[a] = s.low[a], hi[a] = s.low[a] + s.length[a];
  else {
    for (std::size_t i = 0; i < s.x.size(); ++i)
      for (int a = 0; a < 2; ++a)
        lo[a] = std::min(lo[a], s.x[i][a] - s.points.radius[i]), hi[a] = std::max(hi[a], s.x[i][a] + s.points.radius[i]);
    if (s.boxed)
      for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], s.low[a]), hi[a] = std::max(hi[a], s.low[a] + s.length[a]);
  }
  const double ext = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  if (!(ext > 0) || !std::isfinite(ext))
    throw std::runtime_error(fmt::format("--svg: the snapshot's extent {} is not a positive number", ext));
  const double margin = 0.04 * ext;
  const int k = int(std::floor(std::log10(ext)));
  s.scale = std::pow(10.0, 2 - k);  // ext * scale in [100, 1000)
  s.x0 = lo[0] - margin;
  s.y1 = hi[1] + margin;
  s.width = (hi[0] - lo[0] + 2 * margin) * s.scale;
  s.height = (hi[1] - lo[1] + 2 * margin) * s.scale;
  s.unit = std::max(s.width, s.height) / 100;

  // the layers, in drawing order
  std::unique_ptr<analysis::Bagi2dSystem<double>> bagi;
  std::unique_ptr<analysis::Satake2dSystem<double>> satake;
  const auto need_bagi = has_layer(layers, "delaunay") || has_layer(layers, "vectors") || has_layer(layers, "triangle");
  const auto need_satake = has_layer(layers, "power") || has_layer(layers, "vectors");
  if (need_bagi) bagi = std::make_unique<analysis::Bagi2dSystem<double>>(s.points);
  if (need_satake) satake = std::make_unique<analysis::Satake2dSystem<double>>(s.points);
  std::unique_ptr<analysis::ContactPolygons2d<double>> polygons;  // the faces of the drawn snapshot's contact graph, all disks
  if (has_layer(layers, "polygon") || has_layer(layers, "voidcell"))
    polygons = std::make_unique<analysis::ContactPolygons2d<double>>(s.points, core::Selection{}, "--svg-layers polygon/voidcell");

  struct Drawn {
    std::string name, attrs;
    LayerOut out;
  };
  std::vector<Drawn> drawn;
  std::optional<std::array<double, 2>> range;  // the colour layer's min and max
  for (const auto& l : layers) {
    const std::string base = layer_base(l);
    Drawn d{base, "", {}};
    const std::string clip = fmt::format(R"x( clip-path="url(#{})")x", s.clip());
    if (base == "color") {
      const auto& c = o.color->component;
      const auto* set = find_cells(r, o.color->definition);
      if (!set)
        throw std::invalid_argument(fmt::format("--svg-color {}:{}: the analysis gave no cells of {} (cells computed: {})",
                                                o.color->definition, c, o.color->definition, cell_set_names(r)));
      if (set->cells.empty())
        throw std::invalid_argument(fmt::format("--svg-color {}:{}: {} has no cells in this snapshot", o.color->definition, c, set->name));
      double vmin = std::numeric_limits<double>::max(), vmax = -vmin;
      for (const auto& cell : set->cells) {
        const double v = component_value(cell.gradient, c);
        if (!std::isfinite(v))
          throw std::runtime_error(fmt::format("--svg-color {}:{}: a cell's value is not finite ({})", set->name, c, v));
        vmin = std::min(vmin, v), vmax = std::max(vmax, v);
      }
      range = std::array<double, 2>{vmin, vmax};
      const double M = std::max(std::abs(vmin), std::abs(vmax));
      for (const auto& cell : set->cells) {
        const double v = component_value(cell.gradient, c);
        std::string ids;
        for (const long id : cell.vertices) ids += (ids.empty() ? "" : " ") + std::to_string(id);
        d.out.svg += fmt::format(R"(<path class="cell-color" data-vertices="{}" data-value="{}" fill="{}" d="{}"/>)", ids,
                                 svg_detail::exact_text(v), diverging_color(M > 0 ? v / M : 0.0),
                                 svg_detail::path_data(s, svg_detail::cell_polygon(s, cell, "--svg-color " + set->name), true)) +
                     "\n";
      }
      d.attrs = clip + R"( stroke="none")";
    } else if (base == "particles") {
      d.out = svg_detail::particles_layer(s);
      d.attrs = clip + fmt::format(R"( fill="#c8c8c8" fill-opacity="{}" stroke="#555555" stroke-width="{}")", o.color ? "0.35" : "0.6",
                                   num(0.15 * s.unit));
    } else if (base == "power") {
      d.out = svg_detail::power_layer(s, *satake);
      d.attrs = clip + fmt::format(R"( fill="none" stroke="#7b3294" stroke-width="{}")", num(0.22 * s.unit));
    } else if (base == "delaunay") {
      d.out = svg_detail::delaunay_layer(s, *bagi);
      d.attrs = clip + fmt::format(R"( fill="none" stroke="#1f77b4" stroke-width="{}" stroke-linejoin="round")", num(0.2 * s.unit));
    } else if (base == "cells") {
      d.out = svg_detail::cells_layer(s, chosen_cells(r, o, layers));
      d.attrs = clip + fmt::format(R"( fill="none" stroke="#e66101" stroke-width="{}" stroke-linejoin="round")", num(0.4 * s.unit));
    } else if (base == "contacts") {
      d.out = svg_detail::contacts_layer(s);
      d.attrs = clip + fmt::format(R"( fill="none" stroke="#111111" stroke-width="{}" stroke-linecap="round")", num(0.3 * s.unit));
    } else if (base == "box") {
      d.out = svg_detail::box_layer(s);
      d.attrs = fmt::format(R"( fill="none" stroke="#000000" stroke-width="{}")", num(0.35 * s.unit));
    } else if (base == "ids") {
      d.out = svg_detail::ids_layer(s);
      d.attrs = clip + R"( fill="#000000" text-anchor="middle")";
    } else if (base == "polygon") {
      d.out = svg_detail::polygon_layer(s, *polygons, l, o.edge);
      d.attrs = R"x( clip-path="url(#clip-view)")x";
    } else if (base == "voidcell") {
      d.out = svg_detail::voidcell_layer(s, *polygons, l, o.edge);
      d.attrs = R"x( clip-path="url(#clip-view)")x";
    } else if (base == "triangle") {
      d.out = svg_detail::triangle_layer(s, *bagi, l, o.edge);
      d.attrs = R"x( clip-path="url(#clip-view)")x";
    } else if (base == "vectors") {
      d.out = svg_detail::vectors_layer(s, *bagi, *satake, *o.edge);
      d.attrs = fmt::format(R"x( clip-path="url(#clip-view)" fill="none" stroke="#000000" stroke-width="{}")x", num(0.3 * s.unit));
    }
    drawn.push_back(std::move(d));
  }

  // the legend column
  const double f = 2.3 * s.unit;
  Legend lg{s, s.width + 2 * s.unit, 2 * s.unit, f, ""};
  if (!o.title.empty()) lg.text(o.title, 1.15 * f);
  lg.text(fmt::format("{} snapshot, {} disks, {}", o.current ? "current" : "reference", s.x.size(),
                      s.periodic ? fmt::format("periodic box {} x {}", value_text(s.length[0]), value_text(s.length[1]))
                      : s.boxed  ? fmt::format("walls {} x {}", value_text(s.length[0]), value_text(s.length[1]))
                                 : "open"),
          f);
  lg.y += 0.5 * f;
  for (const auto& d : drawn)
    for (const auto& it : d.out.legend) lg.item(it);
  if (range) {
    // the colour bar: 64 steps from min (bottom) to max (top), each the colour of its middle value
    const auto& c = o.color->component;
    lg.y += 0.5 * f;
    lg.text(fmt::format("{}: {}", o.color->definition, component_text(c)), f);
    lg.text("per cell (dimensionless)", f);
    const double bw = 3.5 * s.unit, bh = 28 * s.unit, bx = lg.x, by = lg.y + 0.6 * f;
    const double vmin = (*range)[0], vmax = (*range)[1], M = std::max(std::abs(vmin), std::abs(vmax));
    std::string bar =
        fmt::format(R"(<g id="colorbar" data-min="{}" data-max="{}">)", svg_detail::exact_text(vmin), svg_detail::exact_text(vmax)) + "\n";
    const int steps = vmax > vmin ? 64 : 1;
    for (int i = 0; i < steps; ++i) {
      const double v = vmin + (vmax - vmin) * (i + 0.5) / steps;
      const double y0 = by + bh * (steps - 1 - i) / steps;
      bar += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="{}"/>)", num(bx), num(y0), num(bw),
                         num(bh / steps + 0.05 * s.unit), diverging_color(M > 0 ? v / M : 0.0)) +
             "\n";
    }
    bar += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#000000" stroke-width="{}"/>)", num(bx), num(by),
                       num(bw), num(bh), num(0.15 * s.unit)) +
           "\n";
    const auto tick = [&](double v, const std::string& cls, const std::string& prefix) {
      const double yv = vmax > vmin ? by + bh * (vmax - v) / (vmax - vmin) : by + 0.5 * bh;
      bar += fmt::format(R"(<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#000000" stroke-width="{}"/>)", num(bx + bw), num(yv),
                         num(bx + bw + 0.8 * s.unit), num(yv), num(0.15 * s.unit));
      bar += fmt::format(R"(<text class="{}" x="{}" y="{}" font-size="{}">{}{}</text>)", cls, num(bx + bw + 1.3 * s.unit),
                         num(yv + 0.35 * f), num(f), prefix, value_text(v)) +
             "\n";
    };
    if (vmax > vmin) {
      tick(vmax, "colorbar-max", "max ");
      tick(vmin, "colorbar-min", "min ");
      if (vmin < 0 && vmax > 0 && std::min(vmax, -vmin) > 0.12 * (vmax - vmin)) tick(0.0, "colorbar-zero", "");
    } else {
      tick(vmax, "colorbar-max", "min = max = ");
    }
    bar += "</g>\n";
    lg.svg += bar;
    lg.y = by + bh + 1.5 * f;
  }
  // the scale bar: the longest 1, 2 or 5 x 10^j length units within 24 units of the picture
  {
    double len = std::pow(10.0, std::floor(std::log10(24 * s.unit / s.scale)));
    for (const double m : {5.0, 2.0})
      if (len * m * s.scale <= 24 * s.unit) {
        len *= m;
        break;
      }
    lg.y += 0.5 * f;
    const double y = lg.y + 0.5 * f;
    lg.svg += fmt::format(R"(<g id="scalebar" data-length="{}"><line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#000000" stroke-width="{}"/>)",
                          svg_detail::exact_text(len), num(lg.x), num(y), num(lg.x + len * s.scale), num(y), num(0.4 * s.unit));
    for (const double xe : {lg.x, lg.x + len * s.scale})
      lg.svg += fmt::format(R"(<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#000000" stroke-width="{}"/>)", num(xe), num(y - 0.8 * s.unit),
                            num(xe), num(y + 0.8 * s.unit), num(0.3 * s.unit));
    lg.svg += "</g>\n";
    lg.y += 1.5 * f;
    lg.text(fmt::format("{} length units (the snapshot's)", value_text(len)), f);
  }

  const double legend_width = 4 * s.unit + 0.56 * f * double(lg.widest);
  const double W = s.width + legend_width, H = std::max(s.height, lg.y + 2 * s.unit);
  const double px = 1400.0 / W;  // the picture 1400 px wide
  std::string svg;
  svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="{}" height="{}" viewBox="0 0 {} {}" font-family="DejaVu Sans, Arial, Helvetica, sans-serif" data-scale="{}" data-x0="{}" data-y1="{}">)",
      num(W * px), num(H * px), num(W), num(H), svg_detail::exact_text(s.scale), svg_detail::exact_text(s.x0),
      svg_detail::exact_text(s.y1));
  svg += "\n<title>grainproof analyze --svg</title>\n";
  svg += fmt::format(
      "<desc>{} snapshot of a 2D packing (disks in the x-y plane); layers: {}. Coordinates: SVG x = (x - {}) * {}, "
      "y = ({} - y) * {}, x and y in the snapshot's length units.</desc>\n",
      o.current ? "current" : "reference", escape(join(layers, ", ")), svg_detail::exact_text(s.x0), svg_detail::exact_text(s.scale),
      svg_detail::exact_text(s.y1), svg_detail::exact_text(s.scale));
  svg += "<defs>\n";
  svg +=
      fmt::format(R"(<clipPath id="clip-view"><rect x="0" y="0" width="{}" height="{}"/></clipPath>)", num(s.width), num(s.height)) + "\n";
  if (s.boxed)
    svg += fmt::format(R"(<clipPath id="clip-box"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>)", num(s.X(s.low[0])),
                       num(s.Y(s.low[1] + s.length[1])), num(s.length[0] * s.scale), num(s.length[1] * s.scale)) +
           "\n";
  svg += "</defs>\n";
  svg += fmt::format(R"(<rect id="background" x="0" y="0" width="{}" height="{}" fill="#ffffff"/>)", num(W), num(H)) + "\n";
  for (const auto& d : drawn) {
    svg += fmt::format(R"(<g id="layer-{}" class="layer"{}>)", d.name, d.attrs) + "\n";
    svg += d.out.svg;
    svg += "</g>\n";
  }
  svg += R"(<g id="legend" fill="#000000">)"
         "\n" +
         lg.svg + "</g>\n";
  svg += "</svg>\n";
  return svg;
}

}  // namespace grainproof::explain
