// The DEM engine: equal frictionless spheres, a contact law evaluator (contact_law.hpp), velocity
// Verlet, periodic box / six walls / open space, Verlet-skin cell lists. One template on the scalar
// type T (scalar.hpp) and the contact law Law, instantiated for double, quad and mpfr50 with the linear
// spring-dashpot in engine_<type>.cpp. Its parts, one job each:
//   embedding.hpp      sites + displacements -> positions         contact_loops.hpp  the loops that run a Law
//   neighbor_list.hpp  Verlet list, skin, rebuild criterion       integrator.hpp     velocity Verlet
//   boundaries.hpp     periodic box, walls, eq. 119 loads         stability.hpp      eq. 117 dt, 2/omega_max, blow-up
//   checkpoint.hpp     save/load (serialize.hpp: scalars)         spec_check.hpp     refusing a scene
//
// Representation (why an overlap of 1e-12 a survives in double): sphere i is stored as its integer
// lattice site X_i (lib/packing/lattice_frame.hpp) plus a displacement d_i in T. A pair's branch
// vector is b = s + dd, with s = l w (X_j - X_i + M box) from the exact lattice (M the periodic image)
// and dd = d_j - d_i (+ M times the box change). With |s|^2 = q l^2, q an exact rational, the overlap is
//   delta = 2a - |b| = ((2a)^2 - |b|^2) / (2a + |b|) = (c0 - 2 s.dd - dd.dd) / (2a + |b|),
// where c0 = (2a)^2 - q l^2 is formed once per lattice vector, exactly delta0 (4a - delta0) for q = 1.
// No difference of two nearly equal numbers is ever formed: the overlap carries a relative error of a
// few eps of T when dd = 0, and an absolute error of about eps (|dd| l / a) otherwise.
// (Absolute positions would give an absolute error eps l: relative eps l / delta = 1e-4 at delta/a =
// 1e-12 in double; tests/dem/precision_test.cpp measures both.)
//
// A packing given sphere by sphere (SystemSpec::particles: a file, or the random generator) has no lattice,
// so there is no exact reference vector: sphere i is stored with site 0 and origin 0, so that its
// "displacement" d_i is its absolute position, and one radius r_i and mass m_i of its own. Its pairs take a
// separate pair path (particle_loops.hpp) with the contact distance r_i + r_j and b = (d_j - d_i) + M L; the
// lattice path (pair kinds, one radius, one mass) is untouched: a lattice scene runs the same instructions
// and gives bit-identical results, and the particles pay nothing for the kinds table. Why a separate path and
// not per-pair contact distances in the kinds: a kind's c0 = (2a)^2 - |s|^2 only helps when s is exact.
// What a particle packing guarantees instead of the lattice's relative 1e-12 a: the overlap has an absolute
// error of a few eps of T times (r_i + r_j) (plus eps |M L| across a periodic face), given the positions;
// at delta = 1e-12 r in double that is ~1e-4 relative, the accuracy of any DEM code with absolute positions.
// Walls lie at the box faces [box_low, box_high] and touch any sphere (overlap r_i - distance to the wall).
// The time step "auto" is t_c/50 of eq. 117 with the smallest reduced mass of eq. 118 (the two lightest
// spheres; the stiffness is the same for every pair).
//
// 2D (SystemSpec::dimension = 2): disks in the plane z = 0; z of positions, velocities and forces stays exactly
// 0 (the particle path does not compute it; the 2D lattices hex2d/square2d keep the lattice path with z sites
// 0, whose z components are exact zeros), four walls x-, x+, y-, y+, a box periodic in x and y only, the
// stress per unit area (sigma = (1/A) sum l F, z row and column 0), volume() the area, m = rho pi r^2.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "lib/dem/boundaries.hpp"
#include "lib/dem/contact.hpp"
#include "lib/dem/contact_law.hpp"
#include "lib/dem/embedding.hpp"
#include "lib/dem/neighbor_list.hpp"
#include "lib/math/scalar.hpp"
#include "lib/dem/state.hpp"
#include "lib/dem/system.hpp"
#include "lib/math/vec.hpp"

namespace grainproof::dem {

template <class T, class Law = LinearSpringDashpot<T>>
class Engine {
 public:
  using Vec = math::Vec3<T>;
  using ContactLaw = Law;

  // Validates the spec (throws std::invalid_argument naming the field, the value and the rule), builds
  // the neighbour list and the forces of the initial state.
  explicit Engine(SystemSpec spec);

  // One velocity Verlet step (kick, drift, boundary motion, forces, kick); see integrator.hpp.
  // Throws std::runtime_error naming the step and the time if the energy blows up or turns non-finite.
  void step();
  void advance(std::int64_t steps);
  // Replaces the loads (eq. 119 boundary motions) from the next step on, e.g. after a relaxation; the
  // boundaries keep their current positions until a load moves them. Validated as in the constructor.
  void set_loads(std::vector<Load> loads);

  const SystemSpec& spec() const { return spec_; }
  std::size_t size() const { return emb_.n; }
  const T& dt() const { return dt_; }
  T time() const { return T(s_.step) * dt_; }
  std::int64_t steps() const { return s_.step; }
  // The lattice's sphere mass m and radius a; with particles the smallest mass and the largest radius.
  const T& mass() const { return mass_; }
  const T& radius() const { return emb_.a; }
  int dimension() const { return dim_; }                                                      // 3, or 2: disks in the plane z = 0
  bool sphere_by_sphere() const { return particles_; }                                        // SystemSpec::particles: own radii and masses
  const T& radius(std::size_t i) const { return particles_ ? radius_[i] : emb_.a; }           // r_i, m
  const T& mass(std::size_t i) const { return particles_ ? pmass_[i] : mass_; }               // m_i, kg
  std::int64_t id(std::size_t i) const { return particles_ ? id_[i] : std::int64_t(i) + 1; }  // the file's id; lattice: i + 1
  T total_mass() const;
  const T& branch() const { return emb_.l; }  // l = 2a - delta of the packing
  const Law& law() const { return law_; }

  // Eq. 117 for a sphere-sphere pair (m12 = m/2; particles: the smallest reduced mass of eq. 118):
  // omega = sqrt(k/m12 - eta0^2), t_c = pi/omega.
  static T contact_time(const SystemSpec& spec);
  // Velocity Verlet is stable for dt < 2/omega_max, omega_max the highest normal-mode frequency of the scene:
  // of its initial contact network (a crystal: omega_max = 2 omega0 for HCP and FCC, sqrt2 omega0 for simple
  // cubic) and at least that of a single sphere-sphere contact, omega0 = sqrt(k/m12), m12 = m/2 (a contact that
  // forms later). Built from a throw-away engine of the scene with dt = "auto" (stability.hpp).
  static T stability_limit(const SystemSpec& spec);
  // The highest normal-mode frequency of the linearised contact network of the current state (sphere pairs
  // and walls, springs only): power iteration on the mass-weighted stiffness matrix, rad/s. 0 without contacts.
  T highest_mode_frequency() const;

  T kinetic_energy() const;
  T potential_energy() const;  // sum of the law's elastic energies (k delta^2 / 2) over sphere pairs and wall contacts (J)
  // Eq. 11, sigma_ij = (1/V) sum_c l_i F_j, read literally: l = x_2 - x_1 and F the force on sphere 1,
  // so tension is positive and a compressed packing has a negative diagonal. Wall contacts enter with
  // l = contact point - sphere center and F the wall's force on the sphere. Pa (2D: N/m, per unit area).
  math::Mat3<T> stress() const;
  T volume() const;  // periodic box or the box between the six walls; open: 0. 2D: the area
  std::vector<Contact<T>> contacts() const;
  std::size_t contact_count() const;

  Vec position(std::size_t i) const;          // unwrapped: origin + l w X_i + d_i (particles: d_i)
  Vec wrapped_position(std::size_t i) const;  // periodic: mapped into [0, L) (particles: [box_low, box_low + L))
  Vec velocity(std::size_t i) const;
  Vec displacement(std::size_t i) const;    // from the site (particles: from the initial position)
  Vec center_of_mass() const;               // mass-weighted
  std::array<T, 3> box_low() const;         // periodic: 0; walls: the low walls
  std::array<T, 3> box_high() const;        // periodic: L(t); walls: the high walls
  std::array<T, 6> wall_positions() const;  // walls x-, x+, y-, y+, z-, z+
  std::array<Vec, 6> wall_forces() const;   // force the spheres exert on each wall (N); 2D: z walls 0
  EngineStats stats() const { return nl_.stats; }

  // Checkpoint: the complete dynamic state including the neighbour list, bit-exact, so that a run
  // restarted from it continues bit-for-bit as the uninterrupted one (same binary, same spec).
  void save(std::ostream& os) const;
  void load(std::istream& is);

 private:
  void external_forces();
  void compute_forces();
  void rebuild();
  template <class F>
  void for_each_contact(F&& f) const;
  void init_particles();
  template <int Dim>
  void particle_step();
  std::array<T, 3> box_edges() const;  // the periodic box edges L0 + dL (0 along a non-periodic axis)

  SystemSpec spec_;
  Law law_;
  Embedding<T> emb_;  // sites, l w, origin
  Boundaries<T> bd_;  // box, walls, their motion
  NeighborList<T> nl_;
  DynamicState<T> s_;  // d, v, f, vp, step, energy bound
  T mass_, inv_mass_, dt_, gamma_b_, skin_;
  std::array<T, 3> gravity_;
  bool damped_ = false;  // velocity-dependent forces: the dashpot or background damping
  int dim_ = 3;
  // A packing given sphere by sphere: r_i, m_i, dt/2 / m_i, the ids, the largest mass (the blow-up check) and
  // the smallest reduced mass (eq. 118, the time step); empty for a lattice.
  bool particles_ = false;
  std::vector<T> radius_, pmass_, half_inv_mass_;
  std::vector<std::int64_t> id_;
  T mass_max_, m12_min_;
};

extern template class Engine<double>;
extern template class Engine<math::quad>;
extern template class Engine<math::mpfr50>;

}  // namespace grainproof::dem
