#include "lib/sim/lammps_export.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "lib/dem/engine.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/math/scalar.hpp"
#include "lib/physics/contact_time.hpp"
#include "lib/physics/sphere.hpp"
#include "lib/sim/protocol.hpp"
#include "lib/sim/schedule.hpp"

namespace grainproof::sim {

using io::Scene;

namespace {

const char* const wall_names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
constexpr const char* kWallsHeader = "# grainproof walls: step time xlo xhi ylo yhi zlo zhi F_xlo F_xhi F_ylo F_yhi F_zlo F_zhi";

// The shortest decimal that reads back as the same double (std::to_chars): exact, and readable (1e-05, not
// 1.0000000000000001e-05).
std::string exact_decimal(double x) {
  char b[64];
  const auto r = std::to_chars(b, b + sizeof b, x);
  return std::string(b, r.ptr);
}

// eq. 119 as an equal-style LAMMPS variable: s(t) = A sin^2(omega tau / 2) for 0 < omega tau < pi, A after,
// 0 before, tau = time - t0 - start (t0 = the end of the relaxation); and its rate A/2 omega sin(omega tau).
struct Eq119 {
  std::string displacement, rate;
};
Eq119 eq119(const dem::Load& ld, const std::string& t0) {
  const std::string tau = fmt::format("(time-{}-{})", t0, exact_decimal(ld.start));
  const std::string omega = fmt::format("(2*PI/{})", exact_decimal(ld.period));
  const std::string in = fmt::format("({0}>0)*({0}<{1})", tau, exact_decimal(ld.period / 2));
  const std::string after = fmt::format("({}>={})", tau, exact_decimal(ld.period / 2));
  return {fmt::format("({0}*{1}*sin({2}*{3}/2)^2+{0}*{4})", exact_decimal(ld.amplitude), in, omega, tau, after),
          fmt::format("({0}/2*{1}*sin({1}*{2})*{3})", exact_decimal(ld.amplitude), omega, tau, in)};
}

// The initial state the deck starts from: the engine's for a lattice packing (sites + initial displacement, as
// `grainproof run` builds it), SystemSpec::particles for a packing read from a file or generated.
struct Initial {
  std::vector<long long> id;
  std::vector<std::array<double, 3>> x, v;  // v empty: at rest
  std::vector<double> radius, mass;
  std::vector<double> density;   // the data file's density column (LAMMPS: m = 4/3 pi r^3 density)
  std::array<double, 6> box{};   // xlo xhi ylo yhi zlo zhi of the data file (2D: the z slab)
  std::array<double, 6> wall{};  // the walls x-, x+, y-, y+, z-, z+ (wall scenes)
  double dt = 0, skin = 0, mass_min = 0;
  bool equal_masses = true;
};

// The density column of atom_style sphere: LAMMPS sets m = 4/3 pi r^3 density from it in 3D and in 2D alike
// (AtomVecSphere::data_atom_post, LAMMPS 2022: no dimension test), so the column is m / (4/3 pi r^3): the given
// density in 3D; 3 rho / (4 r) for grainproof's 2D disk m = rho pi r^2.
double density_column(double m, double r) { return m / physics::sphere_mass(1.0, r); }

// LAMMPS 2D: z must be periodic, so the data file's z is a slab about z = 0, as thick as the largest disk.
void z_slab(Initial& in, double r_max) { in.box[4] = -r_max, in.box[5] = r_max; }

// The engine's state: the lattice packings (what `grainproof run` builds: positions, dt, walls exactly). 2D
// (hex2d, square2d): the engine's z components are exact zeros, four walls, the disk mass m = rho pi a^2.
Initial initial_of_engine(const Scene& sc) {
  const auto& spec = sc.system;
  dem::SystemSpec s0 = spec;
  s0.loads.clear();
  const dem::Engine<double> e(s0);
  Initial in;
  const auto kind = spec.packing.boundary;
  const bool periodic = kind == packing::BoundaryKind::periodic, walls = kind == packing::BoundaryKind::walls;
  const bool d2 = e.dimension() == 2;
  const std::size_t axes = d2 ? 2 : 3;
  const double a = e.radius();
  for (std::size_t i = 0; i < e.size(); ++i) {
    const auto x = periodic ? e.wrapped_position(i) : e.position(i);
    in.id.push_back(static_cast<long long>(i + 1));
    in.x.push_back({x[0], x[1], x[2]});
    if (!spec.initial_velocity.empty()) {
      const auto v = e.velocity(i);
      in.v.push_back({v[0], v[1], v[2]});
    }
  }
  in.radius.assign(e.size(), a);
  in.mass.assign(e.size(), e.mass());
  // 3D: the density as given (LAMMPS forms 4/3 pi a^3 rho, the engine's mass); 2D: the column of the disk mass
  in.density.assign(e.size(), d2 ? density_column(e.mass(), a) : spec.material.density);
  in.mass_min = e.mass();
  in.dt = e.dt();
  in.skin = spec.skin < 0 ? 0.2 * a : spec.skin;
  // the box: periodic: the engine's; walls: the walls (boundary f: the sphere centers lie inside; `grainproof import
  // lammps` reads the box of a non-periodic dump as the walls); open: the spheres' extent plus 2a
  if (walls) in.wall = e.wall_positions();
  if (periodic) {
    const auto hi = e.box_high();
    for (std::size_t k = 0; k < axes; ++k) in.box[2 * k + 1] = hi[k];
  } else {
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const auto& x : in.x)
      for (std::size_t k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
    for (std::size_t k = 0; k < axes; ++k) {
      in.box[2 * k] = walls ? in.wall[2 * k] : lo[k] - 2 * a;
      in.box[2 * k + 1] = walls ? in.wall[2 * k + 1] : hi[k] + 2 * a;
    }
  }
  if (d2) {
    z_slab(in, a);
    if (walls) in.wall[4] = in.box[4], in.wall[5] = in.box[5];  // the wall file's z columns: the slab, as the particles'
  }
  return in;
}

// SystemSpec::particles: positions, radii, masses (given, or from [material] density: 3D rho 4/3 pi r^3, 2D rho pi r^2),
// the box or the walls at its faces; dt "auto" is t_c / 50 of eq. 117 for the lightest pair (m12 = m_min / 2: the
// shortest contact), the skin 0.2 r_max by default.
Initial initial_of_particles(const Scene& sc) {
  const auto& spec = sc.system;
  const auto& P = *spec.particles;
  const std::size_t n = P.position.size();
  const bool d2 = spec.dimension == 2;
  if (n == 0) throw std::invalid_argument(sc.path + ": packing: no particles to export");
  if (P.radius.size() != n)
    throw std::invalid_argument(fmt::format("{}: packing: {} radii for {} particles (one per particle)", sc.path, P.radius.size(), n));
  if (!P.mass.empty() && P.mass.size() != n)
    throw std::invalid_argument(
        fmt::format("{}: packing: {} masses for {} particles (one per particle, or none)", sc.path, P.mass.size(), n));
  if (!P.id.empty() && P.id.size() != n)
    throw std::invalid_argument(fmt::format("{}: packing: {} ids for {} particles", sc.path, P.id.size(), n));
  if (!spec.initial_velocity.empty() && spec.initial_velocity.size() != n)
    throw std::invalid_argument(
        fmt::format("{}: initial.velocity: {} velocities for {} particles", sc.path, spec.initial_velocity.size(), n));
  Initial in;
  double r_max = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = P.radius[i];
    if (!(r > 0)) throw std::invalid_argument(fmt::format("{}: packing: radius of particle {} = {}: must be > 0", sc.path, i + 1, r));
    const double m =
        P.mass.empty() ? (d2 ? physics::disk_mass(spec.material.density, r) : physics::sphere_mass(spec.material.density, r)) : P.mass[i];
    if (!(m > 0)) throw std::invalid_argument(fmt::format("{}: packing: mass of particle {} = {}: must be > 0", sc.path, i + 1, m));
    in.id.push_back(P.id.empty() ? static_cast<long long>(i + 1) : static_cast<long long>(P.id[i]));
    in.x.push_back({P.position[i][0], P.position[i][1], d2 ? 0.0 : P.position[i][2]});
    if (!spec.initial_velocity.empty())
      in.v.push_back({spec.initial_velocity[i][0], spec.initial_velocity[i][1], d2 ? 0.0 : spec.initial_velocity[i][2]});
    in.radius.push_back(r);
    in.mass.push_back(m);
    // 3D from [material] density: the density as given (LAMMPS forms grainproof's 4/3 pi r^3 rho); else m / (4/3 pi r^3)
    in.density.push_back(P.mass.empty() && !d2 ? spec.material.density : density_column(m, r));
    r_max = std::max(r_max, r);
  }
  in.mass_min = *std::min_element(in.mass.begin(), in.mass.end());
  for (const double m : in.mass) in.equal_masses = in.equal_masses && m == in.mass.front();
  const auto kind = spec.packing.boundary;
  if (kind == packing::BoundaryKind::open)
    throw std::invalid_argument(sc.path + ": packing.boundary: a particle packing needs \"periodic\" or \"walls\"");
  for (std::size_t k = 0; k < 3; ++k) in.box[2 * k] = P.box_low[k], in.box[2 * k + 1] = P.box_high[k];
  if (d2) z_slab(in, r_max);
  for (std::size_t k = 0; k < (d2 ? 2u : 3u); ++k)
    if (!(in.box[2 * k + 1] > in.box[2 * k]))
      throw std::invalid_argument(
          fmt::format("{}: packing: box {} from {} to {}: must have high > low", sc.path, "xyz"[k], in.box[2 * k], in.box[2 * k + 1]));
  if (kind == packing::BoundaryKind::walls) in.wall = in.box;
  in.dt = spec.dt > 0 ? spec.dt : physics::contact_time(spec.material.stiffness, spec.material.dashpot, in.mass_min / 2) / 50;
  in.skin = spec.skin < 0 ? 0.2 * r_max : spec.skin;
  return in;
}

// The numbers of the deck; the step counts are the protocol's schedule (schedule.hpp), as `grainproof run` has them.
LammpsMapping mapping_of(const Scene& sc, const Initial& st) {
  const auto& mat = sc.system.material;
  LammpsMapping m;
  if (!st.equal_masses && mat.dashpot != 0)
    throw std::invalid_argument(fmt::format(
        "{}: material.dashpot = {}: unequal masses are not mapped with a dashpot (gran/hooke damps with m_eff gamma_n, one gamma_n for "
        "every pair: gamma0 = m_eff gamma_n holds for one m_eff only); use equal masses or dashpot = 0",
        sc.path, mat.dashpot));
  m.mass = st.mass_min;
  m.dt = st.dt;
  m.kn = mat.stiffness;
  m.gamma_n_pair = mat.dashpot / (m.mass / 2);  // LAMMPS: m_eff gamma_n v_n, m_eff = m/2 for equal spheres
  m.gamma_n_wall = mat.dashpot / m.mass;        // sphere-wall: m_eff = m
  m.skin = st.skin;
  const Schedule s = schedule(sc, m.dt);
  m.dump_every = static_cast<long>(s.output_every);
  m.run_steps = static_cast<long>(s.run_steps);
  if (s.relax) {
    m.relax_steps = static_cast<long>(s.relax_limit);
    m.relax_check = static_cast<long>(s.relax_check);
  }
  return m;
}

// The data file: the initial state, 17 significant digits.
std::string data_file(const Scene& sc, const Initial& st) {
  const std::size_t n = st.x.size();
  std::string data = fmt::format("LAMMPS data file written by grainproof export lammps from {} ({})\n\n{} atoms\n1 atom types\n\n", sc.path,
                                 sc.description, n);
  for (std::size_t k = 0; k < 3; ++k)
    data += fmt::format("{1} {2} {0}lo {0}hi\n", "xyz"[k], exact_decimal(st.box[2 * k]), exact_decimal(st.box[2 * k + 1]));
  data += "\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < n; ++i) {
    const double rho = st.density[i];
    data += fmt::format("{} 1 {} {} {} {} {}\n", st.id[i], exact_decimal(2 * st.radius[i]), exact_decimal(rho), exact_decimal(st.x[i][0]),
                        exact_decimal(st.x[i][1]), exact_decimal(st.x[i][2]));
  }
  if (!st.v.empty()) {
    data += "\nVelocities\n\n";
    for (std::size_t i = 0; i < n; ++i)
      data += fmt::format("{} {} {} {} 0 0 0\n", st.id[i], exact_decimal(st.v[i][0]), exact_decimal(st.v[i][1]), exact_decimal(st.v[i][2]));
  }
  return data;
}

// The deck up to the integrator: units, boundary, the contact law, neighbour list, time step, damping, gravity.
std::string deck_setup(const Scene& sc, const LammpsMapping& m, const LammpsExportOptions& opt) {
  const auto& spec = sc.system;
  const auto& pk = spec.packing;
  std::string in;
  in += fmt::format("# LAMMPS input written by grainproof export lammps (lib/sim/lammps_export.hpp documents the mapping)\n");
  in += fmt::format("# scene: {}\n# {}\n", sc.path, sc.description);
  if (sc.precision != math::Precision::double_)
    in += fmt::format("# note: the scene asks for precision {}; LAMMPS runs in double\n", math::precision_name(sc.precision));
  const bool d2 = spec.dimension == 2;
  in += "units si\n";
  if (d2) in += "# 2D: disks in the x-y plane; LAMMPS needs a periodic z (a slab about z = 0) and fix enforce2d\ndimension 2\n";
  in += "atom_style sphere\natom_modify map array\n";
  in += pk.boundary == packing::BoundaryKind::periodic ? "boundary p p p\n"
        : pk.boundary == packing::BoundaryKind::walls  ? (d2 ? "boundary f f p\n" : "boundary f f f\n")
                                                       : (d2 ? "boundary s s p\n" : "boundary s s s\n");
  in += "comm_modify vel yes\n";
  in += fmt::format("read_data {}\n", opt.data_name);
  in += fmt::format(
      "# contact law f = k delta + gamma0 d(delta)/dt, frictionless: kn = k = {} N/m, gamma_n = gamma0/(m/2) = {} 1/s "
      "(m = {} kg), xmu = 0\n",
      exact_decimal(m.kn), exact_decimal(m.gamma_n_pair), exact_decimal(m.mass));
  in += fmt::format("pair_style gran/hooke {} NULL {} NULL 0.0 0\npair_coeff * *\n", exact_decimal(m.kn), exact_decimal(m.gamma_n_pair));
  in += fmt::format("neighbor {} bin\nneigh_modify delay 0 every 1 check yes\n", exact_decimal(m.skin));
  in += fmt::format("timestep {}\n", exact_decimal(m.dt));
  in += d2 ? "fix integrate all nve/sphere disc\nfix plane all enforce2d\n" : "fix integrate all nve/sphere\n";
  if (spec.material.background_damping != 0)
    in += fmt::format("fix background all viscous {}\n", exact_decimal(spec.material.background_damping));
  const auto& g = spec.gravity;
  const double gm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (gm > 0)
    in += fmt::format("fix gravity all gravity {} vector {} {} {}\n", exact_decimal(gm), exact_decimal(g[0] / gm), exact_decimal(g[1] / gm),
                      exact_decimal(g[2] / gm));
  return in;
}

// Walls: one fix per wall (its `contacts` array gives the force of that wall alone). The fixed ones are
// fix wall/gran on a plane; a moved one is fix wall/gran/region on a plane region whose `move` variable is
// eq. 119 from t0 on, defined before the relaxation (the wall is there while the packing relaxes, as ours)
// with t0 past the relaxation's last step, so that it stands still until t0 is set to the relaxation's end.
// wall_at: each wall's position as a LAMMPS immediate expression (for the wall file).
std::string deck_walls(const Scene& sc, const LammpsMapping& m, const std::array<double, 6>& wall, std::array<std::string, 6>& wall_at) {
  const auto& spec = sc.system;
  std::string in;
  std::array<bool, 6> moved{};
  for (const auto& ld : spec.loads) moved[static_cast<std::size_t>(2 * ld.axis + (ld.side > 0 ? 1 : 0))] = true;
  const std::string wall_law = fmt::format("hooke {} 0.0 {} 0.0 0.0 0", exact_decimal(m.kn), exact_decimal(m.gamma_n_wall));
  std::array<std::string, 6> wall_fix;                 // fix id
  const std::size_t nw = spec.dimension == 2 ? 4 : 6;  // 2D: no z walls (the z slab is periodic)
  for (std::size_t w = 0; w < 6; ++w) {
    if (w >= nw) wall_at[w] = exact_decimal(wall[w]);  // the slab, for the wall file
    if (moved[w] || w >= nw) continue;
    const std::size_t k = w / 2;
    wall_fix[w] = fmt::format("wall_{}{}", "xyz"[k], w % 2 ? "hi" : "lo");
    wall_at[w] = exact_decimal(wall[w]);
    in += fmt::format("fix {} all wall/gran {} {}plane {} {} contacts\n", wall_fix[w], wall_law, "xyz"[k], w % 2 ? "NULL" : wall_at[w],
                      w % 2 ? wall_at[w] : "NULL");
  }
  // the end of the relaxation (0 without one): an internal variable (read exactly; an equal-style one would be
  // read back through 15 digits), past the last relaxation step until the relaxation ends
  in += fmt::format("variable t0 internal {}\n", sc.relax.enabled ? exact_decimal(static_cast<double>(m.relax_steps + 1) * m.dt) : "0");
  int k_load = 0;
  for (const auto& ld : spec.loads) {
    const auto f = eq119(ld, "v_t0");
    const auto ax = static_cast<std::size_t>(ld.axis);
    const auto w = static_cast<std::size_t>(2 * ld.axis + (ld.side > 0 ? 1 : 0));
    const double inward = ld.side > 0 ? -1.0 : 1.0;
    const std::string name = fmt::format("load{}", k_load++);
    in += fmt::format("variable {} equal {}*{}\n", name, inward, f.displacement);
    std::string mv[3] = {"NULL", "NULL", "NULL"};
    mv[ax] = "v_" + name;
    std::string p[3] = {"0", "0", "0"}, nrm[3] = {"0", "0", "0"};
    p[ax] = exact_decimal(wall[w]);
    nrm[ax] = ld.side > 0 ? "-1" : "1";  // the half-space of the spheres
    in += fmt::format("region {0} plane {1} {2} {3} {4} {5} {6} side in move {7} {8} {9} units box\n", name, p[0], p[1], p[2], nrm[0],
                      nrm[1], nrm[2], mv[0], mv[1], mv[2]);
    in += fmt::format("fix wall_{0} all wall/gran/region {1} region {0} contacts\n", name, wall_law);
    wall_fix[w] = "wall_" + name;
    wall_at[w] = p[ax] + "+v_" + name;  // the region's plane point plus its displacement
  }
  // the force the spheres exert on each wall, along its axis: minus the sum of the wall's contact forces on
  // the spheres (columns 2-4 of the fix's per-atom `contacts` array)
  for (std::size_t w = 0; w < nw; ++w) in += fmt::format("compute wf_{} all reduce sum f_{}[{}]\n", wall_names[w], wall_fix[w], 2 + w / 2);
  return in;
}

// The outputs: thermo, dump custom at the output steps and (walls) the wall file's fix print; returns the wall
// file's line (empty without walls).
std::string deck_outputs(bool walls, std::size_t nw, const LammpsMapping& m, const LammpsExportOptions& opt,
                         const std::array<std::string, 6>& wall_at, const std::string& cols, std::string& in) {
  in += "compute ke all ke\nthermo_style custom step time c_ke pe press lx ly lz";
  // walls: the wall forces in the thermo output too, so that LAMMPS has them current at the last step of a run,
  // where the final line of the wall file is printed
  if (walls)
    for (std::size_t w = 0; w < nw; ++w) in += " c_wf_" + std::string(wall_names[w]);
  in += "\n";
  in += fmt::format("thermo {}\n", m.dump_every > 0 ? m.dump_every : std::max<long>(1, m.run_steps / 10));
  if (m.dump_every > 0) {
    in += fmt::format("dump out all custom {} {} {}\n", m.dump_every, opt.dump_name, cols);
    in += "dump_modify out sort id format float %.17g\n";
  }
  // walls: the wall file, one line per dump snapshot (fix print runs at the dump's steps: multiples of N from
  // step 0, across the relaxation and the run; the final state's line is printed after the run)
  std::string wall_line;
  if (walls) {
    wall_line = "$(step) $(time:%.17g)";
    for (std::size_t w = 0; w < 6; ++w) wall_line += fmt::format(" $({}:%.17g)", wall_at[w]);
    for (std::size_t w = 0; w < 6; ++w)
      wall_line += w < nw ? fmt::format(" $(-c_wf_{}:%.17g)", wall_names[w]) : std::string(" 0");  // 2D: no z wall
    if (m.dump_every > 0)
      in += fmt::format("fix walls all print {} \"{}\" file {} screen no title \"{}\"\n", m.dump_every, wall_line, opt.walls_name,
                        kWallsHeader);
    else
      in += fmt::format("print \"{}\" file {} screen no\n", kWallsHeader, opt.walls_name);
  }
  return wall_line;
}

// The protocol (protocol.hpp) in LAMMPS: [relax] as a first run with fix halt, then the loads from its end.
std::string deck_relaxation(const Scene& sc, bool walls, const LammpsMapping& m, const LammpsExportOptions& opt, const std::string& cols,
                            const std::string& wall_line) {
  std::string in;
  if (sc.relax.enabled) {
    in += "# [relax]: ends at a check when E_kin < kinetic_energy_below, or after time_limit\n";
    in += "variable ke equal c_ke\n";
    in += fmt::format("fix relax all halt {} v_ke < {} error continue\n", m.relax_check, exact_decimal(sc.relax.kinetic_energy_below));
    if (opt.samples > 0)  // the validation: the state at every check (the protocol checks at multiples of relax_check)
      in += fmt::format("dump relax all custom {} {} {}\ndump_modify relax sort id format float %.17g\n", m.relax_check,
                        opt.relax_dump_name, cols);
    in += fmt::format("run {}\nunfix relax\n", m.relax_steps);
    if (opt.samples > 0) in += "undump relax\n";
  }
  if (!walls) {
    in += "variable t0 equal $(time:%.17g)\n";  // the end of the relaxation (0 without one), frozen now
  } else if (sc.relax.enabled) {
    in += "variable t0 delete\nvariable t0 internal $(time:%.17g)\n";  // the moved walls start now
    // fix print prints in its setup when the step is one of its steps, and the relaxation may have ended on
    // one (printed already, as the dump, which LAMMPS does not write twice): from here on the wall file's
    // steps come from a variable, the next multiple of N after the current step
    if (m.dump_every > 0)
      in += fmt::format(
          "unfix walls\nvariable walls_next equal (floor(step/{0})+1)*{0}\n"
          "fix walls all print v_walls_next \"{1}\" append {2} screen no title \"# the loading, from the end of the relaxation\"\n",
          m.dump_every, wall_line, opt.walls_name);
  }
  return in;
}

// The validation's sample dump of the run phase (LammpsExportOptions::samples): the recorder's sample steps
// rs + floor(R i / M), R = run_steps, M = samples - 1, rs = the step the run phase starts at. The next one after
// step s is rs + floor(R ceil((s - rs + 1) M / R) / M): i = ceil((s' + 1) M / R) is the least i with
// floor(R i / M) > s'. Exact in double: the quotients are of integers below 2^53, and a non-integer one lies at
// least 1/R from an integer, far above its rounding.
std::string sample_dump(const LammpsMapping& m, const LammpsExportOptions& opt, const std::string& cols) {
  const long R = m.run_steps, M = opt.samples - 1;
  std::string in = "variable rs equal $(step)\n";  // immediate: the step the run phase starts at, frozen
  if (R > 0 && M == 0) in += fmt::format("variable samples_next equal v_rs+{}\n", R);
  if (R > 0 && M > 0) in += fmt::format("variable samples_next equal v_rs+floor({0}*ceil((step-v_rs+1)*{1}/{0})/{1})\n", R, M);
  in += fmt::format("dump samples all custom 1 {} {}\ndump_modify samples sort id format float %.17g first yes", opt.samples_name, cols);
  if (R == 0) return in + "\n";  // run 0: the state at rs only (written by `first yes`)
  return in + " every v_samples_next\n";
}

// The run phase: periodic loads as fix deform (the walls' are in deck_walls), the run, the final state.
std::string deck_run(const Scene& sc, bool walls, const LammpsMapping& m, const LammpsExportOptions& opt, const std::string& cols,
                     const std::string& wall_line) {
  const auto& spec = sc.system;
  const bool periodic = spec.packing.boundary == packing::BoundaryKind::periodic;
  std::string in;
  std::array<std::string, 3> dl{"0", "0", "0"}, rate{"0", "0", "0"};
  for (const auto& ld : spec.loads) {
    if (!periodic) break;
    const auto f = eq119(ld, "${t0}");
    const auto ax = static_cast<std::size_t>(ld.axis);
    dl[ax] += "-" + f.displacement;
    rate[ax] += "-" + f.rate;
  }
  if (periodic && !spec.loads.empty()) {
    std::string args;
    for (std::size_t k = 0; k < 3; ++k) {
      if (dl[k] == "0") continue;
      in += fmt::format("variable dL{0} equal {1}\nvariable rate{0} equal {2}\n", "xyz"[k], dl[k], rate[k]);
      args += fmt::format(" {0} variable v_dL{0} v_rate{0}", "xyz"[k]);
    }
    in += fmt::format("# eq. 119: the box edge shortens by A sin^2(omega t/2) (LAMMPS: symmetric about the center)\n");
    in += fmt::format("fix load all deform 1{} remap {}\n", args, spec.remap ? "x" : "none");
  }
  if (opt.samples > 0) in += sample_dump(m, opt, cols);
  in += fmt::format("run {}\n", m.run_steps);
  if (m.dump_every > 0)
    in += fmt::format("if \"$(step%{}) != 0\" then \"write_dump all custom {} {} modify sort id format float %.17g append yes\"\n",
                      m.dump_every, opt.dump_name, cols);
  else
    in += fmt::format("write_dump all custom {} {} modify sort id format float %.17g\n", opt.dump_name, cols);
  if (walls) {
    if (m.dump_every > 0)
      in += fmt::format("if \"$(step%{}) != 0\" then \"print '{}' append {} screen no\"\n", m.dump_every, wall_line, opt.walls_name);
    else
      in += fmt::format("print \"{}\" append {} screen no\n", wall_line, opt.walls_name);
  }
  return in;
}

}  // namespace

LammpsDeck lammps_deck(const Scene& scene, const LammpsExportOptions& opt) {
  Scene sc = scene;
  sc.system = resolved_system(scene.system);  // lattice = "random": the packing `grainproof run` generates
  const auto& spec = sc.system;
  if (spec.packing.boundary == packing::BoundaryKind::open && !spec.loads.empty())
    throw std::invalid_argument(sc.path + ": load: an open packing has no boundary to move");
  if (spec.dimension != 2 && spec.dimension != 3)
    throw std::invalid_argument(fmt::format("{}: packing.dimension = {}: must be 3 or 2", sc.path, spec.dimension));
  // the initial state and dt exactly as `grainproof run` builds them
  const Initial st = spec.particles ? initial_of_particles(sc) : initial_of_engine(sc);
  LammpsDeck d;
  d.mapping = mapping_of(sc, st);
  d.data = data_file(sc, st);
  const bool walls = spec.packing.boundary == packing::BoundaryKind::walls;
  std::string in = deck_setup(sc, d.mapping, opt);
  std::array<std::string, 6> wall_at;
  if (walls) in += deck_walls(sc, d.mapping, st.wall, wall_at);
  std::string cols = "id type radius x y z vx vy vz";
  if (opt.forces) cols += " fx fy fz";
  const std::string wall_line = deck_outputs(walls, spec.dimension == 2 ? 4 : 6, d.mapping, opt, wall_at, cols, in);
  in += deck_relaxation(sc, walls, d.mapping, opt, cols, wall_line);
  in += deck_run(sc, walls, d.mapping, opt, cols, wall_line);
  d.input = std::move(in);
  return d;
}

LammpsDeck export_lammps(const Scene& scene, const std::string& dir, const LammpsExportOptions& options) {
  auto d = lammps_deck(scene, options);
  std::filesystem::create_directories(dir);
  io::write_file_atomically((std::filesystem::path(dir) / options.data_name).string(), d.data);
  io::write_file_atomically((std::filesystem::path(dir) / options.input_name).string(), d.input);
  return d;
}

}  // namespace grainproof::sim
