// explain_bestfit_sphere (explain.hpp): the worked best-fit of eqs. (30)-(33) at one sphere.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "lib/explain/explain.hpp"
#include "lib/explain/explain_format.hpp"
#include "lib/analysis/contact_listing.hpp"
#include "lib/analysis/strain_bestfit.hpp"

namespace grainproof::explain {

using namespace detail;
using analysis::sphere_index;

std::string explain_bestfit_sphere(const core::PointSet<double>& ps, const std::vector<D3>& u, const std::vector<char>& in, long id) {
  const std::size_t p = sphere_index(ps, id);
  const auto r = analysis::bestfit_translations(ps, u, in);
  D3 xm{}, um{};
  std::size_t n = 0;
  for (std::size_t q = 0; q < ps.size(); ++q)
    if (in.empty() || in[q]) xm += ps.position[q], um += u[q], ++n;
  xm = xm / double(n);
  um = um / double(n);
  const D3 x = ps.position[p] - xm, v = u[p] - um, fit = r.gradient * x, res = v - fit;
  std::string out = fmt::format("## Best-fit on particle translations: sphere {} (thesis eqs. 30-33)\n\n", id);
  out += fmt::format(
      "Spheres in the fit: {}{}. The fit minimises sum_p |u^p - e x^p|^2 with x and u relative to their means "
      "(e = B A^-1, A = sum x x^T, B = sum u x^T).\n\n",
      n, (in.empty() || in[p]) ? "" : fmt::format(" (sphere {} is not one of them)", id));
  out += fmt::format("x^p - x_mean = {}\n\nu^p - u_mean = {}\n\nfitted e (x^p - x_mean) = {}\n\nresidual = {} (|residual| = {})\n", vec(x),
                     vec(v), vec(fit), vec(res), num(norm(res)));
  // Exact column: when the reference is an exact HCP lattice, the geometry of the fit is exact -- x^p - x_mean
  // and the normal matrix A = sum (x - x_mean)(x - x_mean)^T in units of l (the displacements are data).
  // The exact sums cost ~10 field operations a sphere: skipped for big snapshots.
  constexpr std::size_t exact_limit = 20000;
  if (ps.size() <= exact_limit) {
    tessellation::Frame<double> as_stored;
    as_stored.x = ps.position;
    as_stored.low = ps.box_low;
    as_stored.length = ps.box_length;
    if (const auto lat = exact_hcp_lattice(as_stored, ps, p)) {
      V3 mean{};
      for (std::size_t q = 0; q < ps.size(); ++q)
        if (in.empty() || in[q]) mean += lat->site[q];
      mean = mean / Q23(long(n));
      math::Mat3<Q23> A;
      for (std::size_t q = 0; q < ps.size(); ++q)
        if (in.empty() || in[q]) A += math::outer(lat->site[q] - mean, lat->site[q] - mean);
      const V3 xe = lat->site[p] - mean;
      const bool ok = matches(x, xe, lat->l);
      if (ok) {
        out += fmt::format(
            "\nThe positions are an exact HCP lattice (within 1e-12 l), l = {}. Exact, in units of l:\n\n"
            "x^p - x_mean = {}\n\nA / l^2 = sum_p (x^p - x_mean) (x^p - x_mean)^T =\n\n",
            num(lat->l), vec(xe));
        std::string t = "| | 1 | 2 | 3 |\n|---|---|---|---|\n";
        for (std::size_t i = 0; i < 3; ++i) t += fmt::format("| {} | {} | {} | {} |\n", i + 1, A(i, 0).str(), A(i, 1).str(), A(i, 2).str());
        out += t;
      } else {
        out += "\n(exact values not printed: the double ones differ from the lattice's by more than 1e-12 relative)\n";
      }
    } else {
      out += "\nThe positions are not an exact HCP lattice (within 1e-12 l): double values only.\n";
    }
  } else {
    out += fmt::format("\n(exact column skipped: more than {} spheres)\n", exact_limit);
  }
  return out;
}

}  // namespace grainproof::explain
