// The elastic modulus tensor from a static snapshot (sec. 3.3 and 5.2.4), Voigt order 11,22,33,23,13,12 with
// tensor components (theory/CONVENTIONS.md).
//
//   canonical, eq. (74): C = (1/V) sum_{p in V} k sum_{c of p} (l_c^2 / 2) n n n n
//                      = (1/V) sum_c k l_c^2 n n n n, each contact once (whole periodic system);
//   TAV, eq. (147):      C* = (1/V) sum_{p in V} sum_{c of p} (l_c / 2)^2 n n n n  (no k; half branch),
//                      = (N/V)(l^2/4) sum_{c of a sphere} n n n n for identical spheres, i.e. C* = C / (2k).
// Over a selection each selected sphere brings its own contacts with weight 1/2 (eq. 74's l^2/2).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/analysis/contacts.hpp"
#include "lib/math/voigt.hpp"

namespace grainproof::analysis {

template <class T>
using Voigt = math::Voigt6<T>;

enum class EmtConvention {
  canonical,  // eq. (74): C in units of stress, k included, each contact once
  tav,        // eq. (147): the thesis' TAV file, C* = C / (2k)
};

template <class T>
struct StaticEmt {
  Voigt<T> C;                  // in the chosen convention
  T volume{0};                 // V of eq. (74)/(147)
  std::size_t n_spheres = 0;   // spheres whose contacts were summed
  double n_contacts = 0;       // contacts, each weighted by the share of its selected spheres (1, 1/2)
  Voigt<T> fabric_per_sphere;  // (1/N) sum_p sum_{c of p} n n n n: eq. (149)/(157) without the unit change
};

// eq. (74) / eq. (147) over the spheres with in[p] != 0 (empty `in`: all spheres), volume V.
template <class T>
StaticEmt<T> emt_static(const ContactNetwork<T>& net, const T& volume, EmtConvention conv, const std::vector<char>& in = {}) {
  if (!(volume > T(0))) throw std::invalid_argument("emt: volume V = " + std::to_string(as_double(volume)) + " must be > 0");
  if (!in.empty() && in.size() != net.of_sphere.size())
    throw std::invalid_argument("emt: selection mask has " + std::to_string(in.size()) + " entries for " +
                                std::to_string(net.of_sphere.size()) + " spheres");
  StaticEmt<T> out;
  out.volume = volume;
  for (std::size_t p = 0; p < net.of_sphere.size(); ++p)
    if (in.empty() || in[p]) ++out.n_spheres;
  for (const auto& c : net.contacts) {
    const int share = (in.empty() || in[c.i] ? 1 : 0) + (in.empty() || in[c.j] ? 1 : 0);  // selected ends
    if (share == 0) continue;
    out.n_contacts += share / 2.0;
    const Voigt<T> F = math::nnnn_voigt(c.normal);  // eq. (78)
    const T l2 = c.length * c.length;
    // canonical: share * k l^2 / 2 ; TAV: share * (l/2)^2
    const T w = conv == EmtConvention::canonical ? T(share) * net.stiffness * l2 / T(2) : T(share) * l2 / T(4);
    out.C += F * w;
    out.fabric_per_sphere += F * T(share);
  }
  out.C *= T(1) / volume;
  if (out.n_spheres > 0) out.fabric_per_sphere *= T(1) / T(static_cast<long>(out.n_spheres));
  return out;
}

// The thesis' density correction (sec. 5.2.4, ch. 7): C * phi_reference / phi_measured, e.g. 0.7405/0.6408
// for the 900-sphere wall packing, or (ch. 7) the center volume fraction of the moving-average method over the
// whole-packing one. Throws unless 0 < phi <= 1 for both.
template <class T>
Voigt<T> density_corrected(const Voigt<T>& C, const T& phi_measured, const T& phi_reference) {
  auto check = [](const T& phi, const char* name) {
    if (!(phi > T(0) && phi <= T(1)))
      throw std::invalid_argument(std::string("emt: ") + name + " = " + std::to_string(as_double(phi)) + " must lie in (0, 1]");
  };
  check(phi_measured, "phi_measured");
  check(phi_reference, "phi_reference");
  return C * (phi_reference / phi_measured);
}

// The largest deviation of `measured` from `theory` (Table 14's last column): over the entries where the
// theory is non-zero, the signed relative deviation (m - t)/t of largest magnitude; over the zero entries the
// largest |m|.
template <class T>
struct VoigtDeviation {
  T relative{0};
  std::size_t I = 0, J = 0;  // entry of the largest relative deviation
  T absolute_at_zeros{0};
};
template <class T>
VoigtDeviation<T> max_deviation(const Voigt<T>& measured, const Voigt<T>& theory) {
  VoigtDeviation<T> d;
  for (std::size_t I = 0; I < 6; ++I)
    for (std::size_t J = 0; J < 6; ++J) {
      if (theory(I, J) == T(0)) {
        d.absolute_at_zeros = std::max<T>(d.absolute_at_zeros, abs_of(measured(I, J)));
        continue;
      }
      const T r = (measured(I, J) - theory(I, J)) / theory(I, J);
      if (abs_of(r) > abs_of(d.relative)) {
        d.relative = r;
        d.I = I;
        d.J = J;
      }
    }
  return d;
}

}  // namespace grainproof::analysis
