// Shared pieces of the explanations (explain_*.cpp): number and vector formatting, the match of a double
// value to an exact one, the nearest HCP site, nodes of a periodic tessellation. Internal to lib/explain.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "lib/core/point_set.hpp"
#include "lib/math/vec.hpp"
#include "lib/tessellation/frame.hpp"
#include "theory/hcp/lattice.hpp"

namespace grainproof::explain::detail {

using theory::Q23;
using theory::V3;
using D3 = math::Vec3<double>;

inline std::string num(double x) { return fmt::format("{:.12g}", x == 0 ? 0.0 : x); }
inline std::string vec(const D3& v) { return "(" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + ")"; }
inline std::string vec(const V3& v) { return "(" + v[0].str() + ", " + v[1].str() + ", " + v[2].str() + ")"; }
inline D3 to_d(const V3& v) { return {v[0].to_double(), v[1].to_double(), v[2].to_double()}; }
inline double norm(const D3& v) { return std::sqrt(math::dot(v, v)); }

// The double value agrees with the exact one (times l^power) within 1e-12 relative to the scale l^power.
inline bool matches(const D3& d, const V3& exact, double scale) {
  const D3 e = to_d(exact) * scale;
  return norm(d - e) <= 1e-12 * scale;
}

inline std::string matrix(const math::Mat3<double>& m) {
  std::string s = "| | 1 | 2 | 3 |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < 3; ++i) s += fmt::format("| {} | {} | {} | {} |\n", i + 1, num(m(i, 0)), num(m(i, 1)), num(m(i, 2)));
  return s;
}

// Nearest HCP site (A sublattice through the origin) to r (units of l), if within tol.
inline std::optional<V3> snap(const D3& r, double tol) {
  const double s23 = std::sqrt(2.0 / 3.0), s32 = std::sqrt(3.0) / 2;
  const long nz = std::lround(r[2] / s23);
  const long s = ((nz % 2) + 2) % 2, k = (nz - s) / 2;
  const D3 b = to_d(theory::hcp_b_offset()), c = to_d(theory::hcp_c());
  const D3 rem = r - b * double(s) - c * double(k);
  const long j = std::lround(rem[1] / s32);
  const long i = std::lround(rem[0] - 0.5 * double(j));
  V3 e = theory::hcp_a1() * Q23(i) + theory::hcp_a2() * Q23(j) + theory::hcp_c() * Q23(k);
  if (s) e += theory::hcp_b_offset();
  if (norm(to_d(e) - r) > tol * std::max(1.0, norm(r))) return std::nullopt;
  return e;
}

struct NodeRef {  // a node of the periodic system: snapshot sphere and image
  std::size_t sphere = 0;
  tessellation::Image image{0, 0, 0};
};

inline std::string node_name(const core::PointSet<double>& ps, const NodeRef& n) {
  std::string s = std::to_string(ps.id.empty() ? long(n.sphere + 1) : ps.id[n.sphere]);
  if (n.image != tessellation::Image{0, 0, 0}) s += fmt::format("[{},{},{}]", int(n.image[0]), int(n.image[1]), int(n.image[2]));
  return s;
}

inline D3 node_pos(const tessellation::Frame<double>& f, const NodeRef& n) {
  return f.position(tessellation::Node{static_cast<std::uint32_t>(n.sphere), n.image});
}

// The index of edge m-n of a tessellation-based system (the shortest periodic image if there are several),
// or -1 if m and n are not joined.
template <class System>
long shortest_edge(const System& sys, std::size_t m, std::size_t n) {
  const auto& edges = sys.edges();
  long best = -1;
  double best_len = INFINITY;
  for (std::size_t e = 0; e < edges.edges.size(); ++e) {
    const auto& ed = edges.edges[e];
    if ((ed.m == m && ed.n == n) || (ed.m == n && ed.n == m)) {
      const double len = norm(sys.branch()[e]);
      if (len < best_len) best_len = len, best = static_cast<long>(e);
    }
  }
  return best;
}

}  // namespace grainproof::explain::detail
