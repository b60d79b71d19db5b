// A user's program on the installed package: the exact relaxed C11 of the HCP, a scene run through the one
// simulation protocol (an observer keeps the first and the last state), and the Bagi strain of that run.
#include <cmath>
#include <cstdio>
#include <optional>

#include "lib/analysis/bagi.hpp"
#include "lib/io/scene.hpp"
#include "lib/sim/engine_points.hpp"
#include "lib/sim/protocol.hpp"
#include "theory/hcp/emt.hpp"

namespace gp = grainproof;

namespace {

// Keeps the state before the first step and the final state as point sets.
struct KeepEnds : gp::sim::Observer<double> {
  std::optional<gp::core::PointSet<double>> first, last;
  void on_start(const gp::dem::Engine<double>& e) override { first = gp::sim::engine_points(e); }
  void on_end(const gp::dem::Engine<double>& e, const gp::sim::Phase&) override { last = gp::sim::engine_points(e); }
};

constexpr const char* kScene = R"(
[packing]
lattice = "hcp"
boundary = "periodic"
n = 3
p = 2
q = 2
radius = 1.07e-3
overlap = 1e-6
[material]
density = 2000.0
stiffness = 1e5
dashpot = 4e-2
[run]
duration = 0.01
[[load]]
boundary = "x+"
amplitude = 1e-6
period = 0.02
)";

}  // namespace

int main() {
  const auto el = gp::theory::hcp_elasticity();
  const bool exact_ok = el.relaxed(0, 0) == gp::exact::Q23::sqrt2() * gp::exact::Q23::rational(29, 24);
  std::printf("relaxed C11 / (k/l) = %s\n", el.relaxed(0, 0).str().c_str());  // 29 sqrt2 / 24

  const auto scene = gp::io::parse_scene(kScene, "consumer.toml");
  gp::sim::Protocol<double> protocol(scene);
  KeepEnds ends;
  protocol.run({&ends});
  // The run ends at the half period: the box is shorter along x by the amplitude. Over a periodic box Bagi's
  // strain (eq. 21) is the box's displacement gradient to round-off, whatever the spheres did inside.
  const double L0 = ends.first->box_length[0], L = ends.last->box_length[0];
  const auto bagi = gp::analysis::bagi_strain(*ends.first, *ends.last);
  const double imposed = (L - L0) / L0, e11 = bagi.gradient(0, 0);
  std::printf("imposed strain %.17g, Bagi e11 %.17g\n", imposed, e11);
  // 1e-12 relative: the strain is ~1.6e-4, the displacements are summed over ~300 cells in double
  const bool strain_ok = std::abs(e11 - imposed) <= 1e-12 * std::abs(imposed) + 1e-18 && std::abs(bagi.gradient(1, 1)) < 1e-15 &&
                         std::abs(bagi.gradient(2, 2)) < 1e-15 && imposed < -1e-4;
  return exact_ok && strain_ok ? 0 : 1;
}
