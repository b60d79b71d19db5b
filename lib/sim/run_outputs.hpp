// The records `grainproof run` writes of one engine state: JSON values of the series and the summary, the
// MercuryDPM .ene/.data/.fstat records (lib/io/mercury.hpp) and the VTK particles and contacts (lib/io/vtk.hpp).
// Each turns the state into doubles as the files hold them; none writes a file.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstddef>

#include <nlohmann/json.hpp>

#include "lib/dem/engine.hpp"
#include "lib/io/mercury.hpp"
#include "lib/io/vtk.hpp"
#include "lib/physics/sphere.hpp"

namespace grainproof::sim::outputs {

using math::to_double;

// dim components: a 2D scene's vectors are (x, y)
template <class T>
nlohmann::json vec(const math::Vec3<T>& v, int dim = 3) {
  if (dim == 2) return nlohmann::json::array({to_double(v[0]), to_double(v[1])});
  return nlohmann::json::array({to_double(v[0]), to_double(v[1]), to_double(v[2])});
}

// dim x dim: a 2D scene's stress is 2x2 (its z row and column are 0 and left out)
template <class T>
nlohmann::json mat(const math::Mat3<T>& m, int dim = 3) {
  nlohmann::json a = nlohmann::json::array();
  for (std::size_t i = 0; i < std::size_t(dim); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (std::size_t j = 0; j < std::size_t(dim); ++j) row.push_back(to_double(m(i, j)));
    a.push_back(row);
  }
  return a;
}

// The sum of the sphere volumes (2D: disk areas) over the box volume (area), overlaps not subtracted (eqs. 131/142);
// the lattice's equal spheres in the order summary.json has always printed.
template <class T>
T solid_fraction(const dem::Engine<T>& e) {
  const T V = e.volume();
  if (!e.sphere_by_sphere() && e.dimension() == 3) return physics::solid_fraction_of_equal_spheres(e.size(), e.radius(), V);
  T solid(0);
  for (std::size_t i = 0; i < e.size(); ++i)
    solid += e.dimension() == 2 ? physics::disk_area(e.radius(i)) : physics::sphere_volume(e.radius(i));
  return solid / V;
}

template <class T>
nlohmann::json box_json(const dem::Engine<T>& e) {
  const auto lo = e.box_low(), hi = e.box_high();
  if (e.dimension() == 2) return {{"low", {to_double(lo[0]), to_double(lo[1])}}, {"high", {to_double(hi[0]), to_double(hi[1])}}};
  return {{"low", {to_double(lo[0]), to_double(lo[1]), to_double(lo[2])}},
          {"high", {to_double(hi[0]), to_double(hi[1]), to_double(hi[2])}}};
}

template <class T>
std::array<double, 6> box6(const dem::Engine<T>& e) {
  const auto lo = e.box_low(), hi = e.box_high();
  return {to_double(lo[0]), to_double(lo[1]), to_double(lo[2]), to_double(hi[0]), to_double(hi[1]), to_double(hi[2])};
}

// .ene: the energies (the potential energy given, it is not free) and the center of mass
template <class T>
io::EneRecord ene_record(const dem::Engine<T>& e, const T& potential, const std::array<double, 3>& gravity) {
  io::EneRecord r;
  r.time = to_double(e.time());
  r.kinetic = to_double(e.kinetic_energy());
  r.elastic = to_double(potential);
  const auto com = e.center_of_mass();
  T grav(0);
  const T M = e.total_mass();  // m N for a lattice
  for (std::size_t k = 0; k < 3; ++k) grav -= M * T(gravity[k]) * com[k];
  r.gravitational = to_double(grav);
  r.center_of_mass = {to_double(com[0]), to_double(com[1]), to_double(com[2])};
  return r;
}

template <class T>
io::DataSnapshot data_snapshot(const dem::Engine<T>& e) {
  io::DataSnapshot s;
  s.time = to_double(e.time());
  s.box = box6(e);
  s.format = e.dimension() == 2 ? 8 : 14;  // 2D: "x y vx vy r angleZ omegaZ info"
  s.particles.resize(e.size());
  for (std::size_t i = 0; i < e.size(); ++i) {
    const auto x = e.wrapped_position(i), v = e.velocity(i);
    s.particles[i] = {to_double(x[0]),
                      to_double(x[1]),
                      to_double(x[2]),
                      to_double(v[0]),
                      to_double(v[1]),
                      to_double(v[2]),
                      to_double(e.radius(i)),
                      0,
                      0,
                      0,
                      0,
                      0,
                      0,
                      0};
  }
  return s;
}

template <class T>
io::FstatSnapshot fstat_snapshot(const dem::Engine<T>& e) {
  io::FstatSnapshot s;
  s.time = to_double(e.time());
  s.box = box6(e);
  s.rmin = s.rmax = to_double(e.radius(0));
  for (std::size_t i = 1; i < e.size(); ++i)
    s.rmin = std::min(s.rmin, to_double(e.radius(i))), s.rmax = std::max(s.rmax, to_double(e.radius(i)));
  // 0-based indices as MercuryDPM writes them: the sphere's id - 1 (the lattice's index; a file's own ids kept)
  auto index = [&](long k) { return k >= 0 ? static_cast<long>(e.id(static_cast<std::size_t>(k)) - 1) : k; };
  for (const auto& c : e.contacts()) {
    // one line per side; the normal points from j to i (MercuryDPM)
    io::FstatContact fc;
    fc.time = s.time;
    fc.i = index(static_cast<long>(c.i));
    fc.j = index(c.j);
    fc.point = {to_double(c.point[0]), to_double(c.point[1]), to_double(c.point[2])};
    fc.delta = to_double(c.overlap);
    fc.fn = to_double(c.force);
    fc.normal = {-to_double(c.normal[0]), -to_double(c.normal[1]), -to_double(c.normal[2])};
    s.contacts.push_back(fc);
    if (c.j >= 0) {
      fc.i = index(c.j);
      fc.j = index(static_cast<long>(c.i));
      fc.normal = {to_double(c.normal[0]), to_double(c.normal[1]), to_double(c.normal[2])};
      s.contacts.push_back(fc);
    }
  }
  return s;
}

// The .vtu particles: radius, velocity, displacement, id (1-based, the thesis' sphere numbers, as every id a user
// sees; the strain arrays are added by the caller)
template <class T>
io::VtkParticles vtk_particles(const dem::Engine<T>& e) {
  io::VtkParticles p;
  io::VtkField radius{"radius", 1, {}, false}, velocity{"velocity", 3, {}, false}, disp{"displacement", 3, {}, false},
      id{"id", 1, {}, true};
  for (std::size_t i = 0; i < e.size(); ++i) {
    const auto x = e.wrapped_position(i), v = e.velocity(i), d = e.displacement(i);
    p.points.push_back({to_double(x[0]), to_double(x[1]), to_double(x[2])});
    radius.values.push_back(to_double(e.radius(i)));
    id.values.push_back(static_cast<double>(e.id(i)));
    for (std::size_t c = 0; c < 3; ++c) velocity.values.push_back(to_double(v[c])), disp.values.push_back(to_double(d[c]));
  }
  p.point_data = {radius, velocity, disp, id};
  return p;
}

// The .vtp contacts: one line per contact from the center of i along the normal by the branch length (the
// partner's image across a periodic face), with overlap, normal force, normal, i and j (1-based sphere ids; a wall's
// j stays negative, -1 - its index x-, x+, y-, y+, z-, z+)
template <class T>
io::VtkLines vtk_contacts(const dem::Engine<T>& e) {
  io::VtkLines l;
  io::VtkField overlap{"overlap", 1, {}, false}, force{"normal_force", 1, {}, false}, normal{"normal", 3, {}, false}, ci{"i", 1, {}, true},
      cj{"j", 1, {}, true};
  for (const auto& c : e.contacts()) {
    const auto x = e.wrapped_position(c.i);
    const auto k = l.points.size();
    l.points.push_back({to_double(x[0]), to_double(x[1]), to_double(x[2])});
    l.points.push_back({to_double(x[0] + c.branch_length * c.normal[0]), to_double(x[1] + c.branch_length * c.normal[1]),
                        to_double(x[2] + c.branch_length * c.normal[2])});
    l.lines.push_back({static_cast<std::int64_t>(k), static_cast<std::int64_t>(k + 1)});
    overlap.values.push_back(to_double(c.overlap));
    force.values.push_back(to_double(c.force));
    for (std::size_t q = 0; q < 3; ++q) normal.values.push_back(to_double(c.normal[q]));
    ci.values.push_back(static_cast<double>(e.id(c.i)));
    cj.values.push_back(static_cast<double>(c.j >= 0 ? e.id(static_cast<std::size_t>(c.j)) : c.j));
  }
  l.cell_data = {overlap, force, normal, ci, cj};
  return l;
}

}  // namespace grainproof::sim::outputs
