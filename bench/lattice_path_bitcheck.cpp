// A hash of lattice-path trajectories (positions, velocities, energies, stress, walls, dt, rebuilds) of four scenes:
// HCP walls with gravity, dashpot, background damping and two loads; periodic HCP under compression; FCC and SC
// with initial velocities. bench/lattice_path_bench.sh builds it against a base commit and the work tree and
// compares the hashes (bit-identical trajectories). Not a CMake target.
#include <cstring>
#include <cstdint>
#include <cstdio>
#include "lib/dem/engine.hpp"
#include "lib/packing/hcp.hpp"
#include "lib/packing/cubic.hpp"
namespace dem = grainproof::dem;
namespace gp = grainproof::packing;
static std::uint64_t h = 1469598103934665603ULL;
static void mix(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, 8);
  for (int i = 0; i < 8; ++i) {
    h ^= (u >> (8 * i)) & 0xff;
    h *= 1099511628211ULL;
  }
}
static void run(dem::SystemSpec s, int steps) {
  dem::Engine<double> e(s);
  e.advance(steps);
  for (std::size_t i = 0; i < e.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      mix(e.position(i)[k]);
      mix(e.velocity(i)[k]);
    }
  mix(e.kinetic_energy());
  mix(e.potential_energy());
  auto st = e.stress();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) mix(st(i, j));
  for (auto w : e.wall_positions()) mix(w);
  mix(e.dt());
  mix(e.volume());
  mix((double)e.stats().rebuilds);
  printf("%016llx\n", (unsigned long long)h);
}
int main() {
  dem::SystemSpec s;
  s.radius = 1.07e-3;
  s.overlap = 1e-6;
  s.material = {2000.0, 1e5, 4e-2, 1e-3};
  s.packing = gp::hcp_walls(4, 2, 2);
  s.gravity = {0, 0, -9.81};
  s.loads.push_back({2, +1, 1e-5, 1e-2, 0.0});
  s.loads.push_back({0, -1, 5e-6, 2e-2, 1e-3});
  run(s, 3000);
  s.packing = gp::hcp_periodic(4, 2, 2);
  s.gravity = {0, 0, 0};
  s.loads = {{0, +1, 1e-5, 1e-2, 0.0}};
  run(s, 3000);
  s.packing = gp::fcc_periodic(3, 2, 2);
  s.material.dashpot = 0;
  s.material.background_damping = 0;
  s.loads.clear();
  s.initial_velocity.assign(s.packing.size(), {1e-3, -2e-3, 5e-4});
  s.initial_velocity[3] = {3e-2, 0, 0};
  run(s, 2000);
  s.packing = gp::sc_periodic(3, 3, 4);
  s.initial_velocity.assign(s.packing.size(), {0, 0, 0});
  s.initial_velocity[5] = {1e-2, 2e-2, 0};
  run(s, 2000);
}
