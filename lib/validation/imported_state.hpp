// A state of another engine's run (a LAMMPS dump snapshot, a MercuryDPM .data time step) seen through the read
// interface of dem::Engine<double> that the validation observables use (lib/validation/measurements.hpp):
// size, radius, branch, mass, dt, time, steps, spec, positions, velocities, box or walls, contacts, energies,
// stress, volume. The contacts, energies and stress are evaluated here with grainproof's own contact law
// (dem::LinearSpringDashpot, the same f = k delta + gamma0 d(delta)/dt as the engine) from the imported positions
// and velocities: what another engine is judged on is its trajectory, not its own force bookkeeping.
//
// Differences from the engine's own numbers, each a known cause where two engines part (engine_adapter.hpp):
//   - positions are absolute (17 significant digits in the file): an overlap 2a - |x_j - x_i| carries an absolute
//     error of about eps l (the engine's site + displacement representation avoids it): relative eps l / delta;
//   - the dashpot sees the file's velocities, v(t) at the step; the engine's dashpot sees its predicted v(t+dt) and
//     LAMMPS' the half-step velocity: an O(dt) difference in the damping force (not in the elastic one);
//   - periodic: positions are shifted so that the box starts at 0 (LAMMPS deforms the box about its center: a rigid
//     translation dL/2, which changes no stress and no strain), then wrapped into [0, L).
// Contacts are found over all pairs (minimum image when periodic): O(N^2), meant for the validation sizes.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/dem/boundaries.hpp"
#include "lib/dem/contact.hpp"
#include "lib/dem/contact_law.hpp"
#include "lib/dem/system.hpp"
#include "lib/math/vec.hpp"
#include "lib/physics/stress.hpp"

namespace grainproof::validation {

// What the engine derives from the scene before its first step (the same for every state of a run).
struct ImportedConstants {
  double radius = 0, branch = 0, mass = 0, dt = 0;
  std::array<double, 6> walls0{};  // the walls at rest (x-, x+, y-, y+, z-, z+): the engine's initial wall positions
};

class ImportedState {
 public:
  using Vec = math::Vec3<double>;

  // spec: the scene's system with the loads of the run phase already shifted to start after the relaxation (as
  // sim::Protocol does), so that the walls' eq. 119 positions at `time` are those of the engine. box: the file's
  // box (xlo xhi ylo yhi zlo zhi; periodic scenes). Positions and velocities in the file's order of ids.
  ImportedState(const dem::SystemSpec& spec, const ImportedConstants& k, std::int64_t step, double time, const std::array<double, 6>& box,
                std::vector<Vec> position, std::vector<Vec> velocity)
      : spec_(spec), k_(k), step_(step), time_(time), x_(std::move(position)), v_(std::move(velocity)) {
    const auto kind = spec_.packing.boundary;
    periodic_ = kind == packing::BoundaryKind::periodic;
    walls_ = kind == packing::BoundaryKind::walls;
    if (v_.empty()) v_.assign(x_.size(), Vec{});
    if (v_.size() != x_.size())
      throw std::invalid_argument("imported state: " + std::to_string(v_.size()) + " velocities for " + std::to_string(x_.size()) +
                                  " positions");
    if (periodic_) {
      for (std::size_t d = 0; d < 3; ++d) {
        L_[d] = box[2 * d + 1] - box[2 * d];
        if (!(L_[d] > 0)) throw std::invalid_argument("imported state: periodic box edge " + std::string(1, "xyz"[d]) + " is not > 0");
      }
      for (auto& x : x_)
        for (std::size_t d = 0; d < 3; ++d) {
          double y = x[d] - box[2 * d];
          y -= L_[d] * std::floor(y / L_[d]);
          if (y >= L_[d]) y -= L_[d];  // floor rounding at the upper edge
          x[d] = y;
        }
    }
    if (walls_) {
      wall_ = k_.walls0;
      wall_v_ = {};
      for (const auto& ld : spec_.loads) {  // eq. 119, as dem::Boundaries moves the engine's walls
        const auto w = static_cast<std::size_t>(2 * ld.axis + (ld.side > 0 ? 1 : 0));
        const double inward = ld.side > 0 ? -1.0 : 1.0;
        wall_[w] += inward * dem::load_displacement(ld, time_);
        wall_v_[w] += inward * dem::load_velocity(ld, time_);
      }
    }
    find_contacts();
  }

  const dem::SystemSpec& spec() const { return spec_; }
  std::size_t size() const { return x_.size(); }
  const double& dt() const { return k_.dt; }
  double time() const { return time_; }
  std::int64_t steps() const { return step_; }
  const double& mass() const { return k_.mass; }
  const double& radius() const { return k_.radius; }
  const double& branch() const { return k_.branch; }

  Vec position(std::size_t i) const { return x_[i]; }  // periodic: wrapped (the file does not keep the image)
  Vec wrapped_position(std::size_t i) const { return x_[i]; }
  Vec velocity(std::size_t i) const { return v_[i]; }

  std::array<double, 3> box_low() const {
    if (walls_) return {wall_[0], wall_[2], wall_[4]};
    if (periodic_) return {0, 0, 0};
    return extent(-1);
  }
  std::array<double, 3> box_high() const {
    if (walls_) return {wall_[1], wall_[3], wall_[5]};
    if (periodic_) return L_;
    return extent(1);
  }
  std::array<double, 6> wall_positions() const { return walls_ ? wall_ : std::array<double, 6>{}; }
  double volume() const {
    if (!periodic_ && !walls_) return 0;
    const auto lo = box_low(), hi = box_high();
    return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  }

  double kinetic_energy() const {
    double s = 0;
    for (const auto& v : v_) s += math::dot(v, v);
    return k_.mass * s / 2;
  }
  double potential_energy() const {
    const auto law = dem::LinearSpringDashpot<double>::from_material(spec_.material);
    double s = 0;
    for (const auto& c : contacts_) s += law.energy(c.overlap);
    return s;
  }
  // eq. (11) as Engine::stress: pairs with l = |x_j - x_i| n, walls with l = (a - delta/2) n, F = -force n on sphere i
  math::Mat3<double> stress() const {
    math::Mat3<double> sum;
    for (const auto& c : contacts_) {
      const double arm = c.j >= 0 ? c.branch_length : k_.radius - c.overlap / 2;
      physics::add_normal_contact_stress(sum, arm, c.normal, c.force);
    }
    const double V = volume();
    return V > 0 ? physics::stress_from_sum(sum, V) : sum;
  }
  const std::vector<dem::Contact<double>>& contacts() const { return contacts_; }
  std::size_t contact_count() const { return contacts_.size(); }

 private:
  std::array<double, 3> extent(int side) const {
    std::array<double, 3> e{};
    for (std::size_t d = 0; d < 3; ++d) {
      e[d] = x_.empty() ? 0 : x_[0][d] + side * k_.radius;
      for (const auto& x : x_) e[d] = side < 0 ? std::min(e[d], x[d] - k_.radius) : std::max(e[d], x[d] + k_.radius);
    }
    return e;
  }

  // Every touching pair (overlap >= 0) and wall contact, sphere pairs first, as dem::for_each_contact.
  void find_contacts() {
    const auto law = dem::LinearSpringDashpot<double>::from_material(spec_.material);
    const double a = k_.radius, two_a = 2 * a;
    const std::size_t n = x_.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        Vec b = x_[j] - x_[i];
        if (periodic_)
          for (std::size_t d = 0; d < 3; ++d) b[d] -= L_[d] * std::round(b[d] / L_[d]);
        const double r = std::sqrt(math::dot(b, b));
        const double overlap = two_a - r;
        if (!(overlap >= 0) || !(r > 0)) continue;
        dem::Contact<double> c;
        c.i = i, c.j = static_cast<long>(j);
        c.normal = b / r;
        c.overlap = overlap;
        const double rate = -math::dot(Vec(v_[j] - v_[i]), c.normal);
        c.force = law.force(overlap, rate);
        c.branch_length = r;
        c.point = x_[i] + c.normal * (a - overlap / 2);
        contacts_.push_back(c);
      }
    if (!walls_) return;
    for (std::size_t w = 0; w < 6; ++w)
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t ax = w / 2;
        const double sigma = (w % 2) ? 1.0 : -1.0;
        const double dist = sigma * (wall_[w] - x_[i][ax]);  // center to the wall plane, positive inside
        const double overlap = a - dist;
        if (overlap < 0) continue;
        dem::Contact<double> c;
        c.i = i, c.j = -static_cast<long>(w) - 1;
        c.normal = Vec{};
        c.normal[ax] = sigma;
        c.overlap = overlap;
        c.force = law.force(overlap, sigma * (v_[i][ax] - wall_v_[w]));
        c.branch_length = dist;
        c.point = x_[i] + c.normal * (a - overlap / 2);
        contacts_.push_back(c);
      }
  }

  dem::SystemSpec spec_;
  ImportedConstants k_;
  std::int64_t step_ = 0;
  double time_ = 0;
  bool periodic_ = false, walls_ = false;
  std::array<double, 3> L_{};
  std::array<double, 6> wall_{}, wall_v_{};
  std::vector<Vec> x_, v_;
  std::vector<dem::Contact<double>> contacts_;
};

}  // namespace grainproof::validation
