#include "lib/io/scene.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "lib/io/packing_file.hpp"
#include "lib/io/scene_toml.hpp"
#include "lib/io/vtk_strain_names.hpp"
#include "lib/packing/cubic.hpp"
#include "lib/packing/hcp.hpp"
#include "lib/packing/lattice2d.hpp"
#include "lib/physics/contact_time.hpp"
#include "lib/physics/sphere.hpp"

namespace grainproof::io {

namespace {

using namespace scene_detail;  // NOLINT: the parser is written in its helpers

// [packing] file = "PATH": the packing read from a MercuryDPM .data or LAMMPS data file (lib/io/packing_file.hpp)
void parse_packing_file(const Ctx& cx, const toml::table& pk, Scene& sc, int dimension) {
  const toml::node& fn = *pk.get("file");
  if (!fn.as_string() || fn.as_string()->get().empty()) cx.fail("packing.file", fn, "must be a file path (relative to the scene file)");
  const std::string conflict = "conflicts with packing.file = " + show(fn) +
                               ": a packing from a file takes its spheres, radii and box from the file (remove this key)";
  refuse(cx, pk, {"lattice", "n", "p", "q", "radius", "overlap", "count", "radii", "fractions", "volume_fraction", "seed"}, conflict);
  const std::string format = get_string(cx, pk, "packing", "format", {"mercury-data", "lammps-data"}, "");
  sc.max_initial_overlap = positive(cx, pk, "packing", "max_initial_overlap", false, 0.1, true);
  if (!(sc.max_initial_overlap < 1))
    cx.fail("packing.max_initial_overlap", *pk.get("max_initial_overlap"), "must be < 1 (a fraction of the smaller radius)");
  namespace fs = std::filesystem;
  fs::path path(fn.as_string()->get());
  if (path.is_relative()) path = fs::path(cx.file).parent_path() / path;
  sc.packing_file = path.lexically_normal().string();
  PackingFile f;
  try {
    f = read_packing_file(sc.packing_file, format, dimension);
    if (f.particles.position.size() > kMaxSpheres)
      throw std::runtime_error(
          fmt::format("{}: {} particles: must be <= {:.0e} on one machine", sc.packing_file, f.particles.position.size(), kMaxSpheres));
    check_packing(f, sc.boundary == "periodic", sc.max_initial_overlap, "packing.max_initial_overlap");
  } catch (const std::exception& e) {
    cx.fail("packing.file", fn, e.what());
  }
  sc.lattice = "file";
  sc.packing_format = f.format;
  sc.system.dimension = f.dimension;
  sc.system.radius = *std::max_element(f.particles.radius.begin(), f.particles.radius.end());
  sc.system.overlap = 0.0;
  bool moving = false;
  for (const auto& v : f.velocity) moving = moving || v != std::array<double, 3>{0, 0, 0};
  if (moving) sc.system.initial_velocity = f.velocity;
  sc.system.particles = std::move(f.particles);
}

// lattice = "random": the generator's parameters (the generator itself: lib/sim/random_packing.hpp)
void parse_random(const Ctx& cx, const toml::table& pk, Scene& sc) {
  refuse(cx, pk, {"n", "p", "q", "overlap"},
         "not a key of lattice = \"random\" (count, radius = [min, max] | radii + fractions, volume_fraction, seed)");
  dem::RandomPacking rp;
  const long count = get_int(cx, pk, "packing", "count", true, 0);
  if (count < 1 || static_cast<double>(count) > kMaxSpheres)
    cx.fail("packing.count", *pk.get("count"), fmt::format("must be an integer in 1..{:.0e}", kMaxSpheres));
  rp.count = static_cast<std::size_t>(count);
  const bool range = pk.get("radius") != nullptr, discrete = pk.get("radii") != nullptr;
  if (range && discrete)
    cx.fail("packing.radii", *pk.get("radii"), "conflicts with packing.radius: give radius = [min, max] or radii + fractions");
  if (!range && !discrete)
    cx.fail("packing.radius", "", "missing: lattice = \"random\" needs radius = [min, max] or radii = [...] + fractions = [...]");
  auto positive_radius = [&](const char* key, double r) {
    if (!std::isfinite(r) || !(r > 0)) cx.fail(std::string("packing.") + key, *pk.get(key), "every radius must be finite and > 0");
  };
  if (range) {
    const toml::node& rn = *pk.get("radius");
    if (!rn.as_array()) cx.fail("packing.radius", rn, "lattice = \"random\" takes radius = [min, max] (uniform in [min, max])");
    const auto r = get_numbers(cx, pk, "packing", "radius");
    if (r.size() != 2) cx.fail("packing.radius", rn, "must be [min, max] (two numbers)");
    positive_radius("radius", r[0]);
    positive_radius("radius", r[1]);
    if (!(r[0] <= r[1])) cx.fail("packing.radius", rn, "must be [min, max] with min <= max");
    rp.radius_min = r[0], rp.radius_max = r[1];
    refuse(cx, pk, {"fractions"}, "belongs to radii = [...] (with radius = [min, max] the radii are uniform)");
  } else {
    rp.radii = get_numbers(cx, pk, "packing", "radii");
    for (double r : rp.radii) positive_radius("radii", r);
    if (!pk.get("fractions"))
      cx.fail("packing.fractions", "", "missing: radii = [...] needs fractions = [...] (number fractions, one per radius)");
    rp.fractions = get_numbers(cx, pk, "packing", "fractions");
    if (rp.fractions.size() != rp.radii.size())
      cx.fail("packing.fractions", *pk.get("fractions"), fmt::format("must have one entry per radius ({} radii)", rp.radii.size()));
    double sum = 0;
    for (double x : rp.fractions) {
      if (!std::isfinite(x) || !(x > 0)) cx.fail("packing.fractions", *pk.get("fractions"), "every fraction must be finite and > 0");
      sum += x;
    }
    // 1e-12: the sum of a few fractions written to 16 digits is 1 to a few ulp
    if (!(std::abs(sum - 1) <= 1e-12))
      cx.fail("packing.fractions", *pk.get("fractions"), fmt::format("must sum to 1 (within 1e-12; the sum is {:.17g})", sum));
    rp.radius_min = *std::min_element(rp.radii.begin(), rp.radii.end());
    rp.radius_max = *std::max_element(rp.radii.begin(), rp.radii.end());
  }
  rp.volume_fraction = positive(cx, pk, "packing", "volume_fraction", true, 0, false);
  if (!(rp.volume_fraction < 1))
    cx.fail("packing.volume_fraction", *pk.get("volume_fraction"),
            sc.system.dimension == 2 ? "must be in (0, 1) (an area fraction)" : "must be in (0, 1)");
  const long seed = get_int(cx, pk, "packing", "seed", false, 1);
  if (seed < 0) cx.fail("packing.seed", *pk.get("seed"), "must be an integer >= 0");
  rp.seed = static_cast<std::uint64_t>(seed);
  sc.system.radius = rp.radius_max;
  sc.system.overlap = 0.0;
  sc.system.random = std::move(rp);
}

// [packing]: dimension, then a file, lattice = "random", or a lattice (n p q bounded before the packing is allocated)
void parse_packing(const Ctx& cx, const toml::table& pk, Scene& sc) {
  const std::string& name = cx.file;
  int dimension = 0;  // 0: not given
  if (pk.get("dimension")) {
    const long d = get_int(cx, pk, "packing", "dimension", false, 3);
    if (d != 2 && d != 3) cx.fail("packing.dimension", *pk.get("dimension"), "must be 3 (spheres) or 2 (disks in the x-y plane)");
    dimension = static_cast<int>(d);
  }
  sc.system.dimension = dimension == 0 ? 3 : dimension;
  sc.boundary = get_string(cx, pk, "packing", "boundary", {"periodic", "walls"}, "periodic");
  sc.system.packing.boundary = sc.boundary == "periodic" ? packing::BoundaryKind::periodic : packing::BoundaryKind::walls;
  if (pk.get("file")) {
    parse_packing_file(cx, pk, sc, dimension);
    sc.system.packing.lattice = sc.lattice;
    return;
  }
  refuse(cx, pk, {"format", "max_initial_overlap"}, "needs packing.file (it describes the packing file)");
  sc.lattice = get_string(cx, pk, "packing", "lattice", {"hcp", "fcc", "sc", "hex2d", "square2d", "random"}, "hcp");
  if (sc.lattice == "random") {
    parse_random(cx, pk, sc);
    sc.system.packing.lattice = sc.lattice;
    return;
  }
  refuse(cx, pk, {"count", "radii", "fractions", "volume_fraction", "seed"}, "needs packing.lattice = \"random\"");
  const bool two_d = sc.lattice == "hex2d" || sc.lattice == "square2d";
  if (two_d && sc.system.dimension != 2) cx.fail("packing.lattice", *pk.get("lattice"), "a 2D lattice: needs packing.dimension = 2");
  if (!two_d && sc.system.dimension == 2)
    cx.fail("packing.dimension", *pk.get("dimension"), "2 needs a 2D packing: lattice = \"hex2d\", \"square2d\", \"random\" or a file");
  if (two_d) refuse(cx, pk, {"q"}, "a 2D lattice has n disks along x and p rows along y only (remove q)");
  const long n = get_int(cx, pk, "packing", "n", true, 0), p = get_int(cx, pk, "packing", "p", true, 0),
             q = two_d ? 1 : get_int(cx, pk, "packing", "q", true, 0);
  for (auto [key, val] : {std::pair{"n", n}, std::pair{"p", p}, std::pair{"q", q}})
    if (val < 1 || val > 100000) cx.fail(std::string("packing.") + key, *pk.get(key), "must be an integer in 1..100000");
  // 4 n p q spheres (periodic; walls fewer): bounded before the packing is allocated (found by tests/fuzz)
  if (4.0 * double(n) * double(p) * double(q) > kMaxSpheres)
    cx.fail("packing.n", *pk.get("n"),
            fmt::format("4 n p q = {:.3g} spheres (n = {}, p = {}, q = {}): must be <= {:.0e} on one machine", 4.0 * n * p * q, n, p, q,
                        kMaxSpheres));
  if (pk.get("radius") && pk.get("radius")->as_array())
    cx.fail("packing.radius", *pk.get("radius"), "a lattice has one radius (a number); radius = [min, max] is for lattice = \"random\"");
  sc.system.radius = positive(cx, pk, "packing", "radius", true, 0, false);
  sc.system.overlap = positive(cx, pk, "packing", "overlap", true, 0, true);
  if (!(sc.system.overlap < sc.system.radius)) cx.fail("packing.overlap", *pk.get("overlap"), "must be smaller than packing.radius");
  try {
    const bool walls = sc.boundary == "walls";
    if (sc.lattice == "hex2d")
      sc.system.packing = walls ? packing::hex2d_walls(int(n), int(p)) : packing::hex2d_periodic(int(n), int(p));
    else if (sc.lattice == "square2d")
      sc.system.packing = walls ? packing::square2d_walls(int(n), int(p)) : packing::square2d_periodic(int(n), int(p));
    else if (sc.lattice == "hcp" && sc.boundary == "periodic")
      sc.system.packing = packing::hcp_periodic(int(n), int(p), int(q));
    else if (sc.lattice == "hcp")
      sc.system.packing = packing::hcp_walls(int(n), int(p), int(q));
    else if (sc.boundary == "walls")
      cx.fail("packing.boundary", *pk.get("boundary"),
              "walls are implemented for lattice = \"hcp\", \"hex2d\" and \"square2d\" only (eqs. 131-141)");
    else if (sc.lattice == "fcc")
      sc.system.packing = packing::fcc_periodic(int(n), int(p), int(q));
    else
      sc.system.packing = packing::sc_periodic(int(n), int(p), int(q));
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (what.rfind(name + ": ", 0) == 0) throw;
    throw std::invalid_argument(name + ": " + what);
  }
}

// The mass of a sphere (disk) of radius r from [material] density. Mass convention: 3D m = rho 4/3 pi r^3, 2D
// m = rho pi r^2 (rho per unit area: a disk of unit thickness).
double mass_of_radius(const Scene& sc, double r) {
  const double rho = sc.system.material.density;
  return sc.system.dimension == 2 ? physics::disk_mass(rho, r) : physics::sphere_mass(rho, r);
}

// Radii whose mass is not a finite normal number (a radius of 1e308 or 1e-150 with any density) make every
// later number meaningless (t_c, the box, the energies): an error naming the radius key, the value and the rule.
void check_masses(const Ctx& cx, const toml::table& pk, const Scene& sc) {
  std::vector<double> radii;
  std::string key = "packing.radius";
  if (sc.system.particles) {
    if (!sc.system.particles->mass.empty()) return;  // the file's masses, checked with the file
    const auto& r = sc.system.particles->radius;
    radii = {*std::min_element(r.begin(), r.end()), *std::max_element(r.begin(), r.end())};
    key = "packing.file";
  } else if (sc.system.random) {
    radii = {sc.system.random->radius_min, sc.system.random->radius_max};
    if (!sc.system.random->radii.empty()) key = "packing.radii";
  } else {
    radii = {sc.system.radius};
  }
  for (double r : radii) {
    const double m = mass_of_radius(sc, r);
    if (!std::isfinite(m) || !(m >= std::numeric_limits<double>::min()))
      cx.fail(key, pk.get(key.substr(8)) ? show(*pk.get(key.substr(8))) : "",
              fmt::format("a radius of {:.17g} m with material.density = {:.17g} gives the mass {} = {:.6g} kg: the radius and the density "
                          "must give a finite, normal mass",
                          r, sc.system.material.density, sc.system.dimension == 2 ? "rho pi r^2" : "rho 4/3 pi r^3", m));
  }
}

void parse_material(const Ctx& cx, const toml::table& m, const toml::table& pk, Scene& sc) {
  sc.system.material.density = positive(cx, m, "material", "density", true, 0, false);
  sc.system.material.stiffness = positive(cx, m, "material", "stiffness", true, 0, false);
  sc.system.material.dashpot = positive(cx, m, "material", "dashpot", false, 0.0, true);
  sc.system.material.background_damping = positive(cx, m, "material", "background_damping", false, 0.0, true);
  check_masses(cx, pk, sc);
}

// The smallest sphere mass of the scene (kg), for the "auto" time step's estimate: a lattice's one mass, a file's
// smallest, the random generator's smallest radius. Mass convention: 3D m = rho 4/3 pi r^3, 2D m = rho pi r^2
// (rho per unit area: a disk of unit thickness).
double smallest_mass(const Scene& sc) {
  auto mass_of = [&](double r) { return mass_of_radius(sc, r); };
  if (sc.system.particles) {
    const auto& p = *sc.system.particles;
    if (!p.mass.empty()) return *std::min_element(p.mass.begin(), p.mass.end());
    return mass_of(*std::min_element(p.radius.begin(), p.radius.end()));
  }
  if (sc.system.random) return mass_of(sc.system.random->radius_min);
  return mass_of(sc.system.radius);
}

// A phase of `seconds` must be a whole number of steps that a 64-bit count and a double time both hold exactly:
// seconds / dt <= 2^53 (an explicit dt, or the "auto" dt = t_c / 50 of eq. 117 with the smallest sphere pair).
void check_step_count(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key, double seconds,
                      const Scene& sc) {
  if (!t.get(key) || !(seconds > 0)) return;
  double dt = sc.system.dt;
  std::string which = fmt::format("run.dt = {:.17g}", dt);
  if (sc.dt_auto) {
    try {
      const double m12 = physics::reduced_mass_of_equal(smallest_mass(sc));
      dt = physics::contact_time(sc.system.material.stiffness, sc.system.material.dashpot, m12) / 50;
    } catch (const std::invalid_argument&) {
      return;  // overdamped: the engine names material.dashpot
    }
    which = fmt::format("the \"auto\" run.dt = t_c/50 = {:.6g} s (eq. 117)", dt);
  }
  constexpr double kMaxSteps = 9007199254740992.0;  // 2^53
  const double steps = seconds / dt;
  if (!(steps <= kMaxSteps))
    cx.fail(table + "." + key, *t.get(key),
            fmt::format("{:.6g} steps of {}: must be <= 2^53 = 9.0072e15 steps (a step count a double holds exactly)", steps, which));
}

void parse_run(const Ctx& cx, const toml::table& run, Scene& sc) {
  sc.duration = positive(cx, run, "run", "duration", true, 0, true);
  if (const toml::node* dt = run.get("dt")) {
    if (auto s = dt->as_string()) {
      if (s->get() != "auto") cx.fail("run.dt", *dt, "must be \"auto\" (t_c/50, eq. 117) or a number of seconds");
    } else {
      sc.system.dt = positive(cx, run, "run", "dt", false, 0, false);
      sc.dt_auto = false;
    }
  }
  check_step_count(cx, run, "run", "duration", sc.duration, sc);
  const std::string prec = get_string(cx, run, "run", "precision", {"double", "quad", "mpfr50"}, "double");
  sc.precision = prec == "double" ? math::Precision::double_ : prec == "quad" ? math::Precision::quad : math::Precision::mpfr50;
  sc.system.skin = run.get("skin") ? positive(cx, run, "run", "skin", false, 0, false) : -1.0;
  sc.system.gravity = get_vec3(cx, run, "run", "gravity");
  for (double x : sc.system.gravity)
    if (!std::isfinite(x)) cx.fail("run.gravity", *run.get("gravity"), "must be finite");
  if (sc.system.dimension == 2 && sc.system.gravity[2] != 0)
    cx.fail("run.gravity", *run.get("gravity"), "a 2D scene (packing.dimension = 2) needs gravity z = 0");
  if (const toml::node* r = run.get("remap")) {
    if (!r->as_boolean()) cx.fail("run.remap", *r, "must be true or false");
    sc.system.remap = r->as_boolean()->get();
  }
}

// [initial]: a seeded random velocity without net momentum, plus a uniform one
void parse_initial(const Ctx& cx, const toml::table& in, Scene& sc) {
  const double vr = positive(cx, in, "initial", "random_velocity", false, 0.0, true);
  const long seed = get_int(cx, in, "initial", "seed", false, 1);
  const auto v = get_vec3(cx, in, "initial", "velocity");
  const bool two_d = sc.system.dimension == 2;
  if (two_d && v[2] != 0) cx.fail("initial.velocity", *in.get("velocity"), "a 2D scene (packing.dimension = 2) needs velocity z = 0");
  const std::size_t N = sc.system.particles ? sc.system.particles->position.size()
                        : sc.system.random  ? sc.system.random->count
                                            : sc.system.packing.size();
  if ((vr > 0 || v != std::array<double, 3>{0, 0, 0}) && !sc.system.initial_velocity.empty())
    cx.fail(in.get("random_velocity") ? "initial.random_velocity" : "initial.velocity",
            in.get("random_velocity") ? *in.get("random_velocity") : *in.get("velocity"),
            "conflicts with the velocities of packing.file = \"" + sc.packing_file + "\" (the file's velocities are the initial state)");
  if (vr > 0 || v != std::array<double, 3>{0, 0, 0}) {
    std::uint64_t state = static_cast<std::uint64_t>(seed);
    std::vector<std::array<double, 3>> vel(N);
    std::array<double, 3> mean{};
    for (auto& x : vel)
      for (std::size_t k = 0; k < 3; ++k) {
        x[k] = vr > 0 && !(two_d && k == 2) ? vr * uniform_pm1(state) : 0.0;
        mean[k] += x[k] / static_cast<double>(N);
      }
    for (auto& x : vel)
      for (std::size_t k = 0; k < 3; ++k) x[k] += v[k] - mean[k];  // random part without net momentum
    sc.system.initial_velocity = std::move(vel);
  }
}

void parse_relax(const Ctx& cx, const toml::table& rx, Scene& sc) {
  sc.relax.enabled = true;
  sc.relax.kinetic_energy_below = positive(cx, rx, "relax", "kinetic_energy_below", true, 0, false);
  sc.relax.time_limit = positive(cx, rx, "relax", "time_limit", true, 0, false);
  check_step_count(cx, rx, "relax", "time_limit", sc.relax.time_limit, sc);
  sc.relax.check_every = positive(cx, rx, "relax", "check_every", false, 0.0, false);
  check_step_count(cx, rx, "relax", "check_every", sc.relax.check_every, sc);
}

// [[load]]: one table per moved boundary
void parse_loads(const Ctx& cx, const toml::node& ln, Scene& sc) {
  auto arr = ln.as_array();
  if (!arr) cx.fail("load", ln, "must be an array of tables [[load]]");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    auto t = arr->get(i)->as_table();
    if (!t) cx.fail("load", *arr->get(i), "must be an array of tables [[load]]");
    check_keys(cx, *t, "load");
    const std::vector<std::string> names = sc.boundary == "periodic" ? std::vector<std::string>{"x+", "y+", "z+"}
                                                                     : std::vector<std::string>{"x-", "x+", "y-", "y+", "z-", "z+"};
    if (!t->get("boundary")) cx.fail("load.boundary", "", "missing (required)");
    if (sc.system.dimension == 2 && t->get("boundary")->as_string() && t->get("boundary")->as_string()->get()[0] == 'z')
      cx.fail("load.boundary", *t->get("boundary"), "a 2D scene (packing.dimension = 2) has no z boundary (x or y)");
    const std::string b = get_string(cx, *t, "load", "boundary", names, "");
    if (!seen.insert(b).second) cx.fail("load.boundary", *t->get("boundary"), "two loads move the same boundary");
    dem::Load ld;
    ld.axis = b[0] - 'x';
    ld.side = b[1] == '+' ? +1 : -1;
    ld.amplitude = get_number(cx, *t, "load", "amplitude", true, 0);
    ld.period = positive(cx, *t, "load", "period", true, 0, false);
    ld.start = positive(cx, *t, "load", "start", false, 0.0, true);
    sc.system.loads.push_back(ld);
  }
}

// [output]: after [relax] and [packing] (its rules refer to both)
void parse_output(const Ctx& cx, const toml::table& o, Scene& sc) {
  sc.output.every = positive(cx, o, "output", "every", false, 0.0, true);
  check_step_count(cx, o, "output", "every", sc.output.every, sc);
  sc.output.observables = get_list(cx, o, "output", "observables", kObservables);
  sc.output.files = get_list(cx, o, "output", "files", kFiles);
  sc.output.digits = static_cast<int>(get_int(cx, o, "output", "digits", false, 17));
  if (sc.output.digits < 6 || sc.output.digits > 40) cx.fail("output.digits", *o.get("digits"), "must be in 6..40");
  sc.output.name = get_string(cx, o, "output", "name", {}, "grainproof");
  if (sc.output.name.empty() || sc.output.name.find_first_of("/\\ ") != std::string::npos)
    cx.fail("output.name", *o.get("name"), "must be a plain file stem (no slash or space)");
  sc.output.vtk_strain = get_list(cx, o, "output", "vtk_strain", vtk_strain_names());
  if (!sc.output.vtk_strain.empty() && !sc.output.writes("vtk"))
    cx.fail("output.vtk_strain", *o.get("vtk_strain"), "needs \"vtk\" in output.files (the strains go into the .vtu files)");
  sc.output.vtk_strain_reference = get_string(cx, o, "output", "vtk_strain_reference", {"initial", "relaxed"}, "initial");
  if (o.get("vtk_strain_reference") && sc.output.vtk_strain.empty())
    cx.fail("output.vtk_strain_reference", *o.get("vtk_strain_reference"),
            "needs output.vtk_strain (it is the reference of those strains)");
  if (sc.output.vtk_strain_reference == "relaxed" && !sc.relax.enabled)
    cx.fail("output.vtk_strain_reference", *o.get("vtk_strain_reference"),
            "needs a [relax] table (the reference is the state at the end of the relaxation)");
  if (sc.output.wants("wall_forces") && sc.boundary != "walls")
    cx.fail("output.observables", "\"wall_forces\"", "needs packing.boundary = \"walls\"");
}

}  // namespace

bool OutputSpec::wants(std::string_view o) const { return std::find(observables.begin(), observables.end(), o) != observables.end(); }
bool OutputSpec::writes(std::string_view f) const { return std::find(files.begin(), files.end(), f) != files.end(); }

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

const std::vector<std::string>& scene_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& [table, names] : schema())
      if (!table.empty())
        for (const auto& n : names) k.push_back(table + "." + n);
    return k;
  }();
  return keys;
}

Scene parse_scene(std::string_view text, const std::string& name) {
  Ctx cx{name};
  const toml::table root = parse_toml(text, name);
  check_keys(cx, root, "");
  Scene sc;
  sc.path = name;
  if (const toml::node* d = root.get("description")) {
    if (!d->as_string()) cx.fail("description", *d, "must be a string");
    sc.description = d->as_string()->get();
  }
  const toml::table* pk = sub(cx, root, "packing", true);
  parse_packing(cx, *pk, sc);
  if (const toml::table* m = sub(cx, root, "material", true)) parse_material(cx, *m, *pk, sc);
  parse_run(cx, *sub(cx, root, "run", true), sc);
  if (const toml::table* in = sub(cx, root, "initial", false)) parse_initial(cx, *in, sc);
  if (const toml::table* rx = sub(cx, root, "relax", false)) parse_relax(cx, *rx, sc);
  if (const toml::node* ln = root.get("load")) parse_loads(cx, *ln, sc);
  if (const toml::table* o = sub(cx, root, "output", false)) parse_output(cx, *o, sc);
  return sc;
}

Scene parse_scene_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the scene file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path);
}

}  // namespace grainproof::io
