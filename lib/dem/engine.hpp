// The DEM engine: equal frictionless spheres, a contact law evaluator (contact_law.hpp), velocity
// Verlet, periodic box / six walls / open space, Verlet-skin cell lists. One template on the scalar
// type T (scalar.hpp), instantiated for double, quad and mpfr50 in engine_<type>.cpp.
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
// 1e-12 in double; tests/lib/dem_precision_test.cpp measures both.)
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "lib/dem/contact_law.hpp"
#include "lib/math/scalar.hpp"
#include "lib/dem/system.hpp"
#include "lib/math/vec.hpp"

namespace grainproof::dem {

// One active contact (overlap >= 0), for output and analysis.
template <class T>
struct Contact {
  std::size_t i = 0;
  long j = 0;                // j >= 0: sphere j; j = -w - 1: wall w (MercuryDPM's convention)
  math::Vec3<T> normal;      // unit normal from i towards j (for a wall: from the sphere centre into the wall)
  math::Vec3<T> point;       // contact point x_i + (a - delta/2) normal
  T overlap{0};              // delta, m
  T force{0};                // normal force magnitude, N (positive = repulsive; includes the dashpot)
  T branch_length{0};        // |x_j - x_i|, or the centre-to-wall distance for a wall
};

struct EngineStats {
  std::int64_t rebuilds = 0;      // neighbour-list builds, the first one included
  std::size_t pairs = 0;          // pairs in the Verlet list
  std::size_t wall_candidates = 0;
  std::size_t lattice_vectors = 0;  // distinct site differences (pair "kinds") in the list
};

template <class T>
class Engine {
 public:
  using Vec = math::Vec3<T>;

  // Validates the spec (throws std::invalid_argument naming the field, the value and the rule), builds
  // the neighbour list and the forces of the initial state.
  explicit Engine(SystemSpec spec);

  // One velocity Verlet step (kick, drift, boundary motion, forces, kick); see engine_impl.hpp.
  // Throws std::runtime_error naming the step and the time if the energy blows up or turns non-finite.
  void step();
  void advance(std::int64_t steps);
  // Replaces the loads (eq. 119 boundary motions) from the next step on, e.g. after a relaxation; the
  // boundaries keep their current positions until a load moves them. Validated as in the constructor.
  void set_loads(std::vector<Load> loads);

  const SystemSpec& spec() const { return spec_; }
  std::size_t size() const { return n_; }
  const T& dt() const { return dt_; }
  T time() const { return T(step_) * dt_; }
  std::int64_t steps() const { return step_; }
  const T& mass() const { return mass_; }
  const T& radius() const { return a_; }
  const T& branch() const { return l_; }  // l = 2a - delta of the packing

  // Eq. 117 for a sphere-sphere pair (m12 = m/2): omega = sqrt(k/m12 - eta0^2), t_c = pi/omega.
  static T contact_time(const SystemSpec& spec);
  // Velocity Verlet is stable for dt < 2/omega_max, omega_max the highest normal-mode frequency of the scene:
  // of its initial contact network (a crystal: omega_max = 2 omega0 for HCP and FCC, sqrt2 omega0 for simple
  // cubic) and at least that of a single sphere-sphere contact, omega0 = sqrt(k/m12), m12 = m/2 (a contact that
  // forms later). Built from a throw-away engine of the scene with dt = "auto".
  static T stability_limit(const SystemSpec& spec);
  // The highest normal-mode frequency of the linearised contact network of the current state (sphere pairs
  // and walls, springs only): power iteration on the mass-weighted stiffness matrix, rad/s. 0 without contacts.
  T highest_mode_frequency() const;

  T kinetic_energy() const;
  T potential_energy() const;  // sum of k delta^2 / 2 over sphere pairs and wall contacts (J)
  // Eq. 11, sigma_ij = (1/V) sum_c l_i F_j, read literally: l = x_2 - x_1 and F the force on sphere 1,
  // so tension is positive and a compressed packing has a negative diagonal. Wall contacts enter with
  // l = contact point - sphere centre and F the wall's force on the sphere. Pa.
  math::Mat3<T> stress() const;
  T volume() const;  // periodic box or the box between the six walls; open: 0
  std::vector<Contact<T>> contacts() const;
  std::size_t contact_count() const;

  Vec position(std::size_t i) const;  // unwrapped: origin + l w X_i + d_i
  Vec wrapped_position(std::size_t i) const;  // periodic: mapped into [0, L)
  Vec velocity(std::size_t i) const;
  Vec displacement(std::size_t i) const;
  Vec centre_of_mass() const;
  std::array<T, 3> box_low() const;   // periodic: 0; walls: the low walls
  std::array<T, 3> box_high() const;  // periodic: L(t); walls: the high walls
  std::array<T, 6> wall_positions() const;    // walls x-, x+, y-, y+, z-, z+
  std::array<Vec, 6> wall_forces() const;     // force the spheres exert on each wall (N)
  EngineStats stats() const { return stats_; }

  // Checkpoint: the complete dynamic state including the neighbour list, bit-exact, so that a run
  // restarted from it continues bit-for-bit as the uninterrupted one (same binary, same spec).
  void save(std::ostream& os) const;
  void load(std::istream& is);

 private:
  struct Pair {
    std::uint32_t i, j;
    std::uint32_t kind;  // index into kinds_: the lattice vector X_j - X_i + M box
    std::int8_t image[3];  // M
    std::uint8_t pad;
  };
  // A pair kind: one lattice vector X_j - X_i + M box together with its image M. The base values are
  // those of the box at rest; kinds_ holds them for the current box (refresh_kinds), so the hot loop
  // reads s, c0, |s|^2 of the deformed box from a table of a few dozen entries instead of adding
  // M (L - L0) to every pair every step.
  struct Kind {
    Vec s;   // l w (X_j - X_i + M box) + M (L - L0)
    T c0;    // (2a)^2 - |s|^2
    T l2q;   // |s|^2 (= q l^2 exactly at rest)
    std::int32_t image[3];  // M
  };
  struct WallCandidate {
    std::uint32_t i;
    std::uint32_t wall;
    T c0;  // reference overlap delta - |X_i - W| w l (sphere at its site, wall at rest)
  };
  struct PairGeometry {
    T overlap;
    T length;
    Vec normal;
  };

  // The overlap formula of the header comment, the only place it is written.
  bool pair_geometry(const Pair& p, PairGeometry& g) const;
  template <bool Damped, bool Kick>
  void pair_forces(double* v2);
  void wall_forces_into();
  void external_forces();
  void compute_forces();
  void refresh_kinds();
  void index_rows();
  void rebuild();
  T load_displacement(const Load& ld, const T& t) const;
  T load_velocity(const Load& ld, const T& t) const;
  template <class F>
  void for_each_contact(F&& f) const;
  T wall_reference(std::size_t w) const;
  void check_energy() const;
  void validate_loads() const;

  SystemSpec spec_;
  LinearSpringDashpot<T> law_;
  std::size_t n_ = 0;
  T a_, delta_, l_, two_a_, mass_, inv_mass_, dt_, gamma_b_, skin_;
  T c0_nn_;  // delta (4a - delta): c0 of a lattice vector with q = 1
  std::array<T, 3> wl_;      // w_k l
  std::array<T, 3> origin_;  // position of site (0,0,0)
  std::array<T, 3> gravity_;
  bool periodic_ = false, walls_ = false, damped_ = false, deforming_ = false;
  std::vector<std::int32_t> site_;  // 3N
  std::vector<T> d_, v_, f_, vp_;   // 3N: displacement, velocity, force, predicted velocity
  std::vector<double> d_build_;     // 3N: displacement at the last neighbour build
  std::array<T, 3> L0_, dL_;        // periodic box at rest and its change (eq. 119 loads)
  std::array<double, 3> dL_build_{};
  std::array<T, 6> wall_u_, wall_v_;  // wall displacement and velocity (eq. 119)
  std::array<double, 6> wall_u_build_{};
  std::array<Vec, 6> wall_force_;
  std::vector<Pair> pairs_;          // sorted by (i, j), i < j
  std::vector<std::uint32_t> row_;   // N + 1: pairs of sphere i are pairs_[row_[i] .. row_[i+1])
  std::vector<Kind> kinds_base_;     // kinds of the box at rest (checkpointed)
  std::vector<Kind> kinds_;          // kinds of the current box (derived: refresh_kinds)
  std::vector<WallCandidate> wall_candidates_;
  std::int64_t step_ = 0;
  double max_disp_ = 0.0;  // since the last build (double: the skin is far above round-off)
  double energy_bound_ = 0.0;
  EngineStats stats_;
};

extern template class Engine<double>;
extern template class Engine<math::quad>;
extern template class Engine<math::mpfr50>;

}  // namespace grainproof::dem
