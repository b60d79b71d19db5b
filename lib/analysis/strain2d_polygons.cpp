// Kruyt & Rothenburg, Kuhn and Cambou & Dedecker in 2D (lib/analysis/strain2d_polygons.hpp), instantiated for
// double, quad and mpfr50.
#include "lib/analysis/strain2d_polygons.hpp"

#include <stdexcept>
#include <string>

#include "lib/analysis/contacts.hpp"
#include "lib/tessellation/selection_mask.hpp"

namespace grainproof::analysis {

template <class T>
ContactPolygons2d<T>::ContactPolygons2d(const core::PointSet<T>& reference, const core::Selection& selection, const char* name)
    : reference_(reference) {
  if (reference.dimension != 2)
    throw std::invalid_argument(std::string(name) + " (2D): the point set has dimension " + std::to_string(reference.dimension) +
                                " (needs 2: disks in the x-y plane)");
  for (const auto& x : reference.position)
    if (x[2] != T(0)) throw std::invalid_argument(std::string(name) + " (2D): a position has z != 0 (take the planar copy, planar.hpp)");
  frame_ = tessellation::make_frame(reference_);
  const auto net = find_contacts(reference_, T(1));  // the geometry only: k does not enter
  tessellation::ContactGraphInput2d in;
  in.boundary = reference_.boundary;
  in.position.resize(frame_.x.size());
  for (std::size_t i = 0; i < frame_.x.size(); ++i)
    for (std::size_t a = 0; a < 2; ++a) in.position[i][a] = static_cast<double>(frame_.x[i][a] - frame_.low[a]);
  if (reference_.boundary == core::Boundary::periodic)
    for (std::size_t a = 0; a < 2; ++a) in.box_length[a] = static_cast<double>(reference_.box_length[a]);
  for (const auto& c : net.contacts) {
    if (c.image[2] != 0) throw std::invalid_argument(std::string(name) + " (2D): a contact through a z image (planar copy expected)");
    tessellation::Edge e;
    e.m = static_cast<std::uint32_t>(c.i);
    e.n = static_cast<std::uint32_t>(c.j);
    e.r = tessellation::Image{std::int8_t(c.image[0]), std::int8_t(c.image[1]), 0};
    edges_.push_back(e);
  }
  in.edges = edges_;
  try {
    faces_ = tessellation::contact_faces2d(in);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(name) + ": " + e.what());
  }
  const auto selected = tessellation::selection_mask(reference_, frame_, planar_selection(selection));
  used_.assign(faces_.faces.size(), 0);
  face_area_.assign(faces_.faces.size(), T(0));
  tessellation::CascadeSum<T> area;
  for (std::size_t f = 0; f < faces_.faces.size(); ++f) {
    bool all = true;
    for (const auto& v : faces_.faces[f].vertices) all = all && selected[v.sphere];
    used_[f] = all;
    face_area_[f] = twice_polygon_area(vertices(faces_.faces[f])) / T(2);
    if (all) area.add(face_area_[f]), ++faces_used_;
  }
  if (faces_used_ == 0)
    throw std::invalid_argument(std::string(name) +
                                " (2D): the selection leaves no contact polygon (a polygon is used when all its disks are selected)");
  area_ = area.value();
}

template <class T>
std::vector<math::Vec3<T>> ContactPolygons2d<T>::vertices(const tessellation::ContactFace& f) const {
  std::vector<math::Vec3<T>> x;
  x.reserve(f.vertices.size());
  for (const auto& v : f.vertices) x.push_back(frame_.position(v));
  return x;
}

namespace {

template <class T>
void check_size(const tessellation::Displacement<T>& u, std::size_t n, const char* name) {
  if (u.u.size() != n)
    throw std::invalid_argument(std::string(name) + " (2D): " + std::to_string(u.u.size()) + " displacements for " + std::to_string(n) +
                                " disks");
}

}  // namespace

template <class T>
std::vector<math::Vec3<T>> kruyt_rothenburg_vectors(const ContactPolygons2d<T>& p) {
  std::vector<math::Vec3<T>> h(p.edges().size());
  const auto& faces = p.faces().faces;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!p.face_used()[f]) continue;
    const auto pieces = kruyt_rothenburg_pieces(p.vertices(faces[f]));  // eq. (23), cell by cell
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      const auto& s = faces[f].steps[k];
      if (s.sign > 0)
        h[s.edge] += pieces[k];
      else
        h[s.edge] -= pieces[k];
    }
  }
  return h;
}

template <class T>
PolygonStrain<T> kruyt_rothenburg_strain(const ContactPolygons2d<T>& p, const tessellation::Displacement<T>& u) {
  check_size(u, p.frame().x.size(), "kruyt_rothenburg");
  const auto h = kruyt_rothenburg_vectors(p);
  std::vector<char> entered(h.size(), 0);
  PolygonStrain<T> out;
  const auto& faces = p.faces().faces;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!p.face_used()[f]) continue;
    const auto x = p.vertices(faces[f]);
    const auto d = planar_node_displacements(p.frame(), u, faces[f].vertices);
    const auto pieces = kruyt_rothenburg_pieces(x);
    math::Mat3<T> s;
    for (std::size_t k = 0; k < x.size(); ++k) {
      s += math::outer(math::Vec3<T>(d[(k + 1) % x.size()] - d[k]), pieces[k]);
      entered[faces[f].steps[k].edge] = 1;
    }
    out.cells.push_back(PolygonCell<T>{faces[f].vertices, p.face_area()[f], s * (T(1) / p.face_area()[f])});
  }
  tessellation::CascadeSum<math::Mat3<T>> sum;  // eq. (22): sum over the contacts
  std::size_t n = 0;
  for (std::size_t e = 0; e < h.size(); ++e) {
    if (!entered[e]) continue;
    ++n;
    const auto& ed = p.edges()[e];
    math::Vec3<T> du = u.of(p.frame(), tessellation::Node{ed.n, ed.r}) - u.u[ed.m];
    du[2] = T(0);
    sum.add(math::outer(du, h[e]));
  }
  out.strain = tessellation::make_strain(sum.value(), p.area(), n);
  return out;
}

template <class T>
PolygonStrain<T> kuhn_strain(const ContactPolygons2d<T>& p, const tessellation::Displacement<T>& u) {
  check_size(u, p.frame().x.size(), "kuhn");
  PolygonStrain<T> out;
  tessellation::CascadeSum<math::Mat3<T>> sum;
  const auto& faces = p.faces().faces;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!p.face_used()[f]) continue;
    const auto c = kuhn_cell_gradient(p.vertices(faces[f]), planar_node_displacements(p.frame(), u, faces[f].vertices));  // eq. (25)
    sum.add(c.gradient * c.area);                                                                                         // eq. (24)
    out.cells.push_back(PolygonCell<T>{faces[f].vertices, c.area, c.gradient});
  }
  out.strain = tessellation::make_strain(sum.value(), p.area(), out.cells.size());
  return out;
}

template <class T>
PolygonStrain<T> cambou_dedecker_strain(const Triangles2d<T>& t, const tessellation::Displacement<T>& u) {
  check_size(u, t.frame().x.size(), "cambou_dedecker");
  PolygonStrain<T> out;
  tessellation::CascadeSum<math::Mat3<T>> sum;
  tessellation::CascadeSum<T> area;
  const auto& ts = t.tessellation().triangles;
  for (std::size_t c = 0; c < ts.size(); ++c) {
    if (!t.triangle_used()[c]) continue;
    const auto x = t.nodes(ts[c]);
    const std::vector<tessellation::Node> nodes{ts[c][0], ts[c][1], ts[c][2]};
    const auto d = planar_node_displacements(t.frame(), u, nodes);
    const auto g = cambou_dedecker_triangle_gradient(x, std::array<math::Vec3<T>, 3>{d[0], d[1], d[2]});  // eq. (28)
    sum.add(g.gradient * g.area);  // eq. (27): the area-weighted mean of a^e (eq. 29: its symmetric / antisymmetric parts)
    area.add(g.area);
    out.cells.push_back(PolygonCell<T>{nodes, g.area, g.gradient});
  }
  out.strain = tessellation::make_strain(sum.value(), area.value(), out.cells.size());
  return out;
}

#define GRAINPROOF_POLYGONS_2D(T)                                                                                       \
  template class ContactPolygons2d<T>;                                                                                  \
  template std::vector<math::Vec3<T>> kruyt_rothenburg_vectors(const ContactPolygons2d<T>&);                            \
  template PolygonStrain<T> kruyt_rothenburg_strain(const ContactPolygons2d<T>&, const tessellation::Displacement<T>&); \
  template PolygonStrain<T> kuhn_strain(const ContactPolygons2d<T>&, const tessellation::Displacement<T>&);             \
  template PolygonStrain<T> cambou_dedecker_strain(const Triangles2d<T>&, const tessellation::Displacement<T>&);
GRAINPROOF_POLYGONS_2D(double)
GRAINPROOF_POLYGONS_2D(math::quad)
GRAINPROOF_POLYGONS_2D(math::mpfr50)
#undef GRAINPROOF_POLYGONS_2D

}  // namespace grainproof::analysis
