// Test fixture: the perfect periodic HCP of the thesis' runs (a = 1.07e-3, delta = 1e-6, k = 1e5), built from
// the exact lattice of theory/hcp/lattice.hpp and scaled to the branch length l = 2a - delta.
//
// Site (i, j, t): i = 0..nx-1 along a row, j = 0..ny-1 rows, t = 0..nz-1 layers (even t: A, odd t: B).
// Exact position in units of l: x = (i + j/2 + [t odd]/2) mod nx, y = j sqrt3/2 + [t odd]/(2 sqrt3),
// z = t sqrt(2/3); box [-1/4, nx - 1/4) x [-1/4, ny sqrt3/2 - 1/4) x [-1/4, nz sqrt(2/3) - 1/4) (times l).
#pragma once

#include <string>
#include <vector>

#include "lib/core/point_set.hpp"
#include "lib/analysis/scalar_ops.hpp"
#include "theory/hcp/lattice.hpp"

namespace grainproof::analysis::testing {

using exact::Q23;

struct ThesisParameters {
  // The values of the thesis' Table 15 as decimal strings, so each scalar type reads them correctly rounded.
  static constexpr const char* a = "1.07e-3";
  static constexpr const char* delta = "1e-6";
  static constexpr const char* k = "1e5";
};

template <class T>
T parse_scalar(const char* s) {
  if constexpr (std::is_same_v<T, double>) return std::stod(s);
  else return T(s);
}

struct ExactSite {
  math::Vec3<Q23> x;  // units of l
  theory::Layer layer;
};

inline std::vector<ExactSite> exact_hcp_sites(int nx, int ny, int nz) {
  std::vector<ExactSite> out;
  const Q23 half = Q23::rational(1, 2), r3 = Q23::sqrt3(), h = (Q23::rational(2, 3)).sqrt().value();
  for (int t = 0; t < nz; ++t)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const bool b = t % 2 == 1;
        // x = (i + j/2 + b/2) mod nx, a rational number
        mpq_class xq(2 * i + j + (b ? 1 : 0), 2);
        xq.canonicalize();
        while (xq >= nx) xq -= nx;
        Q23 y = Q23(j) * r3 * half;
        if (b) y += Q23(1) / (Q23(2) * r3);
        out.push_back({{Q23(xq), y, Q23(t) * h}, b ? theory::Layer::B : theory::Layer::A});
      }
  return out;
}

template <class T>
struct HcpSnapshot {
  core::PointSet<T> ps;
  std::vector<theory::Layer> layer;
  std::vector<math::Vec3<Q23>> exact;  // positions in units of l
  T a, delta, k, l;
  int nx = 0, ny = 0, nz = 0;
};

template <class T>
HcpSnapshot<T> perfect_hcp(int nx, int ny, int nz) {
  HcpSnapshot<T> s;
  s.nx = nx;
  s.ny = ny;
  s.nz = nz;
  s.a = parse_scalar<T>(ThesisParameters::a);
  s.delta = parse_scalar<T>(ThesisParameters::delta);
  s.k = parse_scalar<T>(ThesisParameters::k);
  s.l = T(2) * s.a - s.delta;
  const auto sites = exact_hcp_sites(nx, ny, nz);
  for (const auto& site : sites) {
    s.ps.position.push_back(from_exact<T>(site.x) * s.l);
    s.ps.radius.push_back(s.a);
    s.layer.push_back(site.layer);
    s.exact.push_back(site.x);
  }
  s.ps.boundary = core::Boundary::periodic;
  const T quarter = s.l / T(4);
  s.ps.box_low = {-quarter, -quarter, -quarter};
  const Q23 r3 = Q23::sqrt3(), h = (Q23::rational(2, 3)).sqrt().value();
  s.ps.box_length = {T(nx) * s.l, from_exact<T>(Q23(ny) * r3 / Q23(2)) * s.l, from_exact<T>(Q23(nz) * h) * s.l};
  return s;
}

}  // namespace grainproof::analysis::testing
