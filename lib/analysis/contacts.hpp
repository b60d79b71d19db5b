// The contact network of a snapshot (sec. 5.2.2): every pair of overlapping spheres, with its branch
// vector, normal, overlap and force, periodic images included.
//
// Conventions (one place):
//   branch l = x_j + h m - x_i, from sphere i to sphere j through image m of the cell (i < j);
//   normal n = l / |l|; overlap delta = r_i + r_j - |l| > 0 (overlap.hpp: no cancellation);
//   linear normal spring (frictionless): the force on j is +k delta n, the force on i is -k delta n.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/analysis/cell.hpp"
#include "lib/analysis/overlap.hpp"
#include "lib/core/point_set.hpp"

namespace grainproof::analysis {

template <class T>
struct Contact {
  std::size_t i = 0, j = 0;  // indices into the point set, i < j
  Image image{0, 0, 0};      // l = x_j + h image - x_i
  math::Vec3<T> branch;      // l, from i to j
  T length{0};               // |l|
  math::Vec3<T> normal;      // l / |l|
  T overlap{0};              // delta > 0
  T force{0};                // k delta: the force on j is force * normal
};

template <class T>
struct ContactNetwork {
  T stiffness{0};                                   // k of the linear normal spring
  std::vector<Contact<T>> contacts;                 // sorted by (i, j)
  std::vector<std::vector<std::size_t>> of_sphere;  // contact indices of each sphere, in contact order
};

namespace contacts_detail {

// A cell list: nb bins per axis over fractional coordinates frac of each sphere; the spheres of bin b are
// order[start[b] .. start[b + 1]).
struct Bins {
  std::array<long, 3> nb{1, 1, 1};
  std::vector<std::array<double, 3>> frac;
  std::vector<std::size_t> start, order;
  long coord(std::size_t p, std::size_t a) const {
    long b = static_cast<long>(frac[p][a] * static_cast<double>(nb[a]));
    return std::clamp<long>(b, 0, nb[a] - 1);
  }
  std::size_t index(const std::array<long, 3>& c) const { return static_cast<std::size_t>((c[0] * nb[1] + c[1]) * nb[2] + c[2]); }
};

// Bins in fractional coordinates of a periodic cell, each at least the contact distance wide; throws if the
// cell is too thin for one image per pair.
template <class T>
void periodic_bins(const core::PointSet<T>& ps, const Cell<T>& cell, double cutoff, Bins& bins) {
  const auto w = cell.widths();
  for (std::size_t a = 0; a < 3; ++a) {
    if (w[a] < 2.0 * cutoff)
      throw std::invalid_argument("contacts: periodic cell width " + std::to_string(w[a]) + " along axis " + std::to_string(a) +
                                  " must be at least twice the contact distance " + std::to_string(cutoff) + " (one image per pair)");
    bins.nb[a] = std::max<long>(1, static_cast<long>(std::floor(w[a] / cutoff)));
  }
  for (std::size_t p = 0; p < ps.size(); ++p) {
    const math::Vec3<T> s = cell.h_inv * (ps.position[p] - cell.origin);
    for (std::size_t a = 0; a < 3; ++a) {
      double f = as_double(s[a]);
      f -= std::floor(f);
      bins.frac[p][a] = f;
    }
  }
}

// Bins over the bounding box of the centres (walls/open), each at least the contact distance wide.
template <class T>
void bounding_box_bins(const core::PointSet<T>& ps, double cutoff, Bins& bins) {
  const std::size_t N = ps.size();
  std::array<double, 3> lo{0, 0, 0}, span{1, 1, 1};
  std::array<double, 3> hi{};
  for (std::size_t a = 0; a < 3; ++a) lo[a] = hi[a] = as_double(ps.position[0][a]);
  for (std::size_t p = 0; p < N; ++p)
    for (std::size_t a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], as_double(ps.position[p][a]));
      hi[a] = std::max(hi[a], as_double(ps.position[p][a]));
    }
  for (std::size_t a = 0; a < 3; ++a) {
    span[a] = std::max(hi[a] - lo[a], cutoff);
    bins.nb[a] = std::max<long>(1, std::min<long>(static_cast<long>(span[a] / cutoff), 1L << 20));
  }
  for (std::size_t p = 0; p < N; ++p)
    for (std::size_t a = 0; a < 3; ++a) bins.frac[p][a] = (as_double(ps.position[p][a]) - lo[a]) / span[a];
}

// The cell list of ps (N > 0): bin sizes, then the spheres sorted into their bins (counting sort).
template <class T>
Bins make_bins(const core::PointSet<T>& ps, const Cell<T>& cell, double cutoff) {
  const std::size_t N = ps.size();
  Bins bins;
  bins.frac.resize(N);
  if (cell.periodic)
    periodic_bins(ps, cell, cutoff, bins);
  else
    bounding_box_bins(ps, cutoff, bins);
  const std::size_t nbins = static_cast<std::size_t>(bins.nb[0] * bins.nb[1] * bins.nb[2]);
  bins.start.assign(nbins + 1, 0);
  bins.order.resize(N);
  std::vector<std::size_t> bin_of(N);
  for (std::size_t p = 0; p < N; ++p) {
    bin_of[p] = bins.index({bins.coord(p, 0), bins.coord(p, 1), bins.coord(p, 2)});
    ++bins.start[bin_of[p] + 1];
  }
  for (std::size_t b = 0; b < nbins; ++b) bins.start[b + 1] += bins.start[b];
  std::vector<std::size_t> fill(bins.start.begin(), bins.start.end() - 1);
  for (std::size_t p = 0; p < N; ++p) bins.order[fill[bin_of[p]]++] = p;
  return bins;
}

// The distinct bins next to sphere p's bin (itself included), sorted; wrapped when periodic.
inline void neighbour_bins_of(const Bins& bins, std::size_t p, bool periodic, std::vector<std::size_t>& out) {
  const long b0 = bins.coord(p, 0), b1 = bins.coord(p, 1), b2 = bins.coord(p, 2);
  const auto& nb = bins.nb;
  out.clear();
  for (long d0 = -1; d0 <= 1; ++d0)
    for (long d1 = -1; d1 <= 1; ++d1)
      for (long d2 = -1; d2 <= 1; ++d2) {
        std::array<long, 3> c{b0 + d0, b1 + d1, b2 + d2};
        bool inside = true;
        for (std::size_t a = 0; a < 3; ++a) {
          if (periodic) {
            c[a] = ((c[a] % nb[a]) + nb[a]) % nb[a];
          } else if (c[a] < 0 || c[a] >= nb[a]) {
            inside = false;
          }
        }
        if (inside) out.push_back(bins.index(c));
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

// Appends the contacts (p, q > p) of sphere p with the spheres of the given bins, ordered by q.
template <class T>
void append_contacts_of(const core::PointSet<T>& ps, const std::vector<math::Vec3<T>>& pos, const T& k, const Cell<T>& cell,
                        const Bins& bins, std::size_t p, const std::vector<std::size_t>& neighbour_bins, ContactNetwork<T>& net) {
  const std::size_t first_of_p = net.contacts.size();
  for (const std::size_t b : neighbour_bins)
    for (std::size_t s = bins.start[b]; s < bins.start[b + 1]; ++s) {
      const std::size_t q = bins.order[s];
      if (q <= p) continue;
      Image m{0, 0, 0};
      const math::Vec3<T> l = cell.minimum_image(pos[q] - pos[p], &m);
      const T delta = overlap(ps.radius[p], ps.radius[q], l);
      if (!(delta > T(0))) continue;
      Contact<T> c;
      c.i = p;
      c.j = q;
      c.image = m;
      c.branch = l;
      c.length = norm_of(l);
      c.normal = l / c.length;
      c.overlap = delta;
      c.force = k * delta;
      net.contacts.push_back(std::move(c));
    }
  // contacts come out grouped by i (the outer loop); order each group by j
  std::sort(net.contacts.begin() + static_cast<std::ptrdiff_t>(first_of_p), net.contacts.end(),
            [](const Contact<T>& a, const Contact<T>& b) { return a.j < b.j; });
}

}  // namespace contacts_detail

// The contact network of `ps` in the periodic cell `cell` (Cell::of(ps) unless the cell is strained).
// Uses a cell list of bin size >= the largest contact distance 2 r_max, so the cost is O(N).
// Throws std::invalid_argument if k <= 0, or if a periodic cell is too thin for one image per pair
// (a width below 2 * 2 r_max would let a sphere touch another one twice, sec. 4.2.1).
template <class T>
ContactNetwork<T> find_contacts(const core::PointSet<T>& ps, const T& k, const Cell<T>& cell) {
  ps.validate();
  if (!(k > T(0))) throw std::invalid_argument("contacts: stiffness k = " + std::to_string(as_double(k)) + " must be > 0");
  ContactNetwork<T> net;
  net.stiffness = k;
  const std::size_t N = ps.size();
  net.of_sphere.assign(N, {});
  if (N == 0) return net;
  double rmax = 0;
  for (const auto& r : ps.radius) rmax = std::max(rmax, as_double(r));
  const double cutoff = 2.0 * rmax * (1.0 + 1e-12);
  const contacts_detail::Bins bins = contacts_detail::make_bins(ps, cell, cutoff);
  // Branches from the positions wrapped into the cell (as is when inside): a sphere stored any number of
  // periods away gives the same contact, bit for bit, as the one stored inside.
  std::vector<math::Vec3<T>> pos;
  pos.reserve(N);
  for (const auto& x : ps.position) pos.push_back(cell.wrapped(x));
  std::vector<std::size_t> neighbour_bins;
  for (std::size_t p = 0; p < N; ++p) {
    contacts_detail::neighbour_bins_of(bins, p, cell.periodic, neighbour_bins);
    contacts_detail::append_contacts_of(ps, pos, k, cell, bins, p, neighbour_bins, net);
  }
  for (auto& v : net.of_sphere) v.reserve(16);
  for (std::size_t c = 0; c < net.contacts.size(); ++c) {
    net.of_sphere[net.contacts[c].i].push_back(c);
    net.of_sphere[net.contacts[c].j].push_back(c);
  }
  return net;
}

template <class T>
ContactNetwork<T> find_contacts(const core::PointSet<T>& ps, const T& k) {
  return find_contacts(ps, k, Cell<T>::of(ps));
}

// The branch vector of contact c seen from sphere p (p is c.i or c.j): from p to the other sphere.
template <class T>
math::Vec3<T> branch_from(const Contact<T>& c, std::size_t p) {
  return p == c.i ? c.branch : -c.branch;
}

}  // namespace grainproof::analysis
