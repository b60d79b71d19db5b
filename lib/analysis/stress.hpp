// The average stress of a contact network, eq. (11), tension positive.
//
//   sigma = (1/V) sum_p sum_{c of p} (x_c - x_p) (x) f_p^c,
// with f_p^c the force on sphere p at contact c and x_c the contact point, x_c - x_p = (r_p - delta/2) n_{p->q}.
// Summed over both spheres of a contact this is -(1/V) |l| k delta n (x) n = -(1/V) l (x) f_tip, with f_tip the
// force on the sphere at the tip of l: a compressed packing has a negative stress. Over a whole periodic
// system every contact counts fully; over a selection each selected sphere brings its own share (the
// branch to the contact point), so a contact with one sphere outside counts (r_p - delta/2)/|l| of it.
#pragma once

#include <vector>

#include "lib/analysis/contacts.hpp"
#include "lib/physics/stress.hpp"

namespace grainproof::analysis {

// eq. (11) over all contacts of the network (the whole system), volume V.
template <class T>
math::Mat3<T> stress(const ContactNetwork<T>& net, const T& volume) {
  math::Mat3<T> s;
  for (const auto& c : net.contacts) physics::add_branch_contact_stress(s, c.branch, c.normal, c.force);
  return physics::stress_from_sum(s, volume);
}

// eq. (11) over the spheres with in[p] != 0, volume V of the selection.
template <class T>
math::Mat3<T> stress(const core::PointSet<T>& ps, const ContactNetwork<T>& net, const std::vector<char>& in, const T& volume) {
  math::Mat3<T> s;
  for (const auto& c : net.contacts) {
    T w(0);  // sum over the selected spheres of c of their branch to the contact point, r_p - delta/2
    if (in[c.i]) w += ps.radius[c.i] - c.overlap / T(2);
    if (in[c.j]) w += ps.radius[c.j] - c.overlap / T(2);
    if (w == T(0)) continue;
    physics::add_normal_contact_stress(s, w, c.normal, c.force);
  }
  return physics::stress_from_sum(s, volume);
}

}  // namespace grainproof::analysis
