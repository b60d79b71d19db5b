// The contact network of one sphere in the layout of the thesis' Tables 9-12 (sec. 5.2.2; printed by
// lib/explain/contact_listing_markdown.hpp), and the check of
// a snapshot against the exact HCP network (theory/hcp/contacts.hpp), with the largest deviation reported.
//
// Row order is the thesis' numbering rule (theory/CONVENTIONS.md): the in-plane contacts (|n_3| < 1/2)
// counter-clockwise from +x, then the contacts above (n_3 >= 1/2) with n_1 > 0, n_1 < 0, n_1 ~ 0, then those
// below in the same order. A row "446 445" is the contact of sphere 445 with 446, n from 445 to 446.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <numbers>
#include <string>
#include <vector>

#include "lib/analysis/contacts.hpp"
#include "theory/hcp/contacts.hpp"

namespace grainproof::analysis {

template <class T>
struct ContactRow {
  long other_id = 0, this_id = 0;
  math::Vec3<T> normal;  // from this sphere to the other
  T overlap{0}, force{0};
};

// The file id of sphere p: ps.id[p], or p + 1 when the point set has no ids.
template <class T>
long sphere_id(const core::PointSet<T>& ps, std::size_t p) {
  return ps.id.empty() ? static_cast<long>(p + 1) : ps.id[p];
}

// The index of the sphere with file id `id` (ids empty: id = index + 1); throws std::invalid_argument
// naming the id.
template <class T>
std::size_t sphere_index(const core::PointSet<T>& ps, long id) {
  if (ps.id.empty()) {
    if (id < 1 || static_cast<std::size_t>(id) > ps.size())
      throw std::invalid_argument("explain: sphere id " + std::to_string(id) + " is not in 1.." + std::to_string(ps.size()));
    return static_cast<std::size_t>(id - 1);
  }
  const auto it = std::find(ps.id.begin(), ps.id.end(), id);
  if (it == ps.id.end()) throw std::invalid_argument("explain: sphere id " + std::to_string(id) + " is not in the snapshot");
  return static_cast<std::size_t>(it - ps.id.begin());
}

namespace detail {
// Sort key of the thesis' numbering rule.
// The HCP normals have n_x in {0, +-1/2, +-1} and in-plane angles at multiples of 30 deg, so a tolerance of
// 1e-3 separates the classes while a relaxed snapshot's normals (off by ~delta/l ~ 1e-6..1e-4) stay in theirs.
inline constexpr double order_tolerance = 1e-3;
inline std::array<double, 3> thesis_order_key(const math::Vec3<double>& n) {
  const double group = n[2] >= 0.5 ? 1 : n[2] <= -0.5 ? 2 : 0;  // in-plane, above, below
  double angle = std::atan2(n[1], n[0]);
  if (angle < -order_tolerance) angle += 2 * std::numbers::pi;
  if (group == 0) return {group, 0, angle};
  const double side = n[0] > order_tolerance ? 0 : n[0] < -order_tolerance ? 1 : 2;  // x > 0, x < 0, x ~ 0
  return {group, side, angle};
}
}  // namespace detail

template <class T>
std::vector<ContactRow<T>> contact_listing(const core::PointSet<T>& ps, const ContactNetwork<T>& net, std::size_t p) {
  if (p >= net.of_sphere.size())
    throw std::invalid_argument("contact listing: sphere index " + std::to_string(p) + " beyond the " +
                                std::to_string(net.of_sphere.size()) + " spheres");
  std::vector<ContactRow<T>> rows;
  for (const std::size_t ci : net.of_sphere[p]) {
    const auto& c = net.contacts[ci];
    ContactRow<T> r;
    r.this_id = sphere_id(ps, p);
    r.other_id = sphere_id(ps, p == c.i ? c.j : c.i);
    r.normal = p == c.i ? c.normal : -c.normal;
    r.overlap = c.overlap;
    r.force = c.force;
    rows.push_back(r);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const ContactRow<T>& a, const ContactRow<T>& b) {
    const math::Vec3<double> na{as_double(a.normal[0]), as_double(a.normal[1]), as_double(a.normal[2])};
    const math::Vec3<double> nb{as_double(b.normal[0]), as_double(b.normal[1]), as_double(b.normal[2])};
    return detail::thesis_order_key(na) < detail::thesis_order_key(nb);
  });
  return rows;
}

// The check of a snapshot against the exact HCP contact network (eqs. 66, 67) in the thesis frame.
template <class T>
struct HcpNetworkCheck {
  std::size_t spheres = 0, spheres_with_12 = 0;
  std::vector<std::size_t> wrong_count;  // spheres without exactly 12 contacts (wall spheres, defects)
  std::vector<theory::Layer> layer;      // per sphere: the layer whose normals fit best
  T largest_deviation{0};                // max over spheres with 12 contacts of |n - n_exact|
  std::size_t worst_sphere = 0;          // where it occurs ...
  long worst_other_id = 0;               // ... and with which neighbour
  T overlap_min{0}, overlap_max{0}, overlap_mean{0};
};

template <class T>
HcpNetworkCheck<T> check_hcp_network(const core::PointSet<T>& ps, const ContactNetwork<T>& net) {
  HcpNetworkCheck<T> out;
  out.spheres = net.of_sphere.size();
  out.layer.assign(out.spheres, theory::Layer::A);
  std::array<std::array<math::Vec3<T>, 12>, 2> exact;
  for (int L = 0; L < 2; ++L) {
    const auto ns = theory::contact_normals(L == 0 ? theory::Layer::A : theory::Layer::B);
    for (std::size_t c = 0; c < 12; ++c) exact[L][c] = from_exact<T>(ns[c]);
  }
  bool first_overlap = true;
  T sum(0);
  for (const auto& c : net.contacts) {
    if (first_overlap || c.overlap < out.overlap_min) out.overlap_min = c.overlap;
    if (first_overlap || c.overlap > out.overlap_max) out.overlap_max = c.overlap;
    first_overlap = false;
    sum += c.overlap;
  }
  if (!net.contacts.empty()) out.overlap_mean = sum / T(static_cast<long>(net.contacts.size()));
  for (std::size_t p = 0; p < out.spheres; ++p) {
    if (net.of_sphere[p].size() != 12) {
      out.wrong_count.push_back(p);
      continue;
    }
    ++out.spheres_with_12;
    T best_dev(0);
    long best_other = 0;
    int best_layer = -1;
    for (int L = 0; L < 2; ++L) {
      T dev(-1);  // the largest distance of a contact normal from its nearest exact normal
      long other = 0;
      for (const std::size_t ci : net.of_sphere[p]) {
        const auto& c = net.contacts[ci];
        const math::Vec3<T> n = p == c.i ? c.normal : -c.normal;
        T d_near = norm_of(n - exact[L][0]);
        for (const auto& e : exact[L]) d_near = std::min<T>(d_near, norm_of(n - e));
        if (d_near > dev) {
          dev = d_near;
          other = sphere_id(ps, p == c.i ? c.j : c.i);
        }
      }
      if (best_layer < 0 || dev < best_dev) {
        best_dev = dev;
        best_other = other;
        best_layer = L;
      }
    }
    out.layer[p] = best_layer == 0 ? theory::Layer::A : theory::Layer::B;
    if (best_dev > out.largest_deviation || out.spheres_with_12 == 1) {
      out.largest_deviation = best_dev;
      out.worst_sphere = p;
      out.worst_other_id = best_other;
    }
  }
  return out;
}

}  // namespace grainproof::analysis
