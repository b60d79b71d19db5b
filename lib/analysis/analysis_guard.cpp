// The analysis-side guards of lib/analysis/pipeline.hpp: inputs of meaningless magnitude are refused before
// any computation, and no non-finite number leaves run_analysis.
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "lib/analysis/pipeline.hpp"

namespace grainproof::analysis {

namespace {

constexpr double max_magnitude = 1e75;          // 1e75^4 = 1e300: fourth powers stay finite
constexpr double min_radius = 1e-75;            // 1e-75^4 = 1e-300: fourth powers stay normal
constexpr double max_box_lengths = 67108864.0;  // 2^26 box lengths: 26 bits left below the box length

const char* axis(std::size_t a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

long file_id(const core::PointSet<double>& ps, std::size_t i) { return ps.id.empty() ? long(i + 1) : ps.id[i]; }

}  // namespace

void check_input_magnitudes(const core::PointSet<double>& ps, const std::string& snapshot) {
  const bool periodic = ps.boundary == core::Boundary::periodic;
  if (ps.boundary != core::Boundary::open)
    for (std::size_t a = 0; a < 3; ++a) {
      const double lo = ps.box_low[a], L = ps.box_length[a];
      if (!std::isfinite(lo) || !(std::abs(lo) <= max_magnitude))
        throw std::invalid_argument(
            fmt::format("{}: box low {} = {} must be finite with |value| <= {:g} (fourth powers of lengths must not "
                        "overflow)",
                        snapshot, axis(a), lo, max_magnitude));
      if (!std::isfinite(L) || !(L > 0) || !(L <= max_magnitude))
        throw std::invalid_argument(
            fmt::format("{}: box length {} = {} must be finite, > 0 and <= {:g} (fourth powers of lengths must not "
                        "overflow)",
                        snapshot, axis(a), L, max_magnitude));
    }
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const long id = file_id(ps, i);
    for (std::size_t a = 0; a < 3; ++a) {
      const double x = ps.position[i][a];
      if (!std::isfinite(x) || !(std::abs(x) <= max_magnitude))
        throw std::invalid_argument(
            fmt::format("{}: sphere {} (id {}): coordinate {} = {} must be finite with |{}| <= {:g} (the "
                        "tessellation forms fourth powers of coordinate differences, which overflow beyond)",
                        snapshot, i + 1, id, axis(a), x, axis(a), max_magnitude));
      if (periodic) {
        const double periods = std::abs(x - ps.box_low[a]) / ps.box_length[a];
        if (!(periods <= max_box_lengths))
          throw std::invalid_argument(
              fmt::format("{}: sphere {} (id {}): coordinate {} = {} lies {:g} box lengths from the periodic box "
                          "[{}, {}): at most 2^26 = {:g} (beyond, the wrapped position keeps fewer than 26 of "
                          "its 53 bits)",
                          snapshot, i + 1, id, axis(a), x, periods, ps.box_low[a], ps.box_low[a] + ps.box_length[a], max_box_lengths));
      }
    }
    if (i < ps.radius.size()) {
      const double r = ps.radius[i];
      if (!std::isfinite(r) || !(r >= min_radius && r <= max_magnitude))
        throw std::invalid_argument(
            fmt::format("{}: sphere {} (id {}): radius = {} must be finite and in [{:g}, {:g}] (its fourth power "
                        "must be a finite normal number)",
                        snapshot, i + 1, id, r, min_radius, max_magnitude));
    }
  }
}

namespace {

[[noreturn]] void non_finite(const std::string& stage, const std::string& what, double value) {
  throw std::runtime_error(
      fmt::format("analysis stage {}: {} = {} is not finite (no NaN or infinity is reported; the input or the "
                  "request makes this stage's arithmetic overflow)",
                  stage, what, value));
}
void finite(const std::string& stage, const std::string& what, double v) {
  if (!std::isfinite(v)) non_finite(stage, what, v);
}
void finite(const std::string& stage, const std::string& what, const math::Mat3<double>& m) {
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < 3; ++b) finite(stage, fmt::format("{}[{}][{}]", what, a, b), m(a, b));
}
void finite(const std::string& stage, const std::string& what, const math::Voigt6<double>& m) {
  for (std::size_t a = 0; a < 6; ++a)
    for (std::size_t b = 0; b < 6; ++b) finite(stage, fmt::format("{}[{}][{}]", what, a, b), m(a, b));
}
void finite(const std::string& stage, const StrainResult<double>& s) {
  finite(stage, "strain." + s.name + ".gradient", s.gradient);
  finite(stage, "strain." + s.name + ".symmetric", s.symmetric);
  if (s.volume) finite(stage, "strain." + s.name + ".volume", *s.volume);
}
void finite(const std::string& stage, const std::string& what, const ParticleStrains<double>& p) {
  for (std::size_t i = 0; i < p.gradient.size(); ++i)
    if (p.valid[i]) {
      finite(stage, fmt::format("{} of sphere {}", what, i + 1), p.gradient[i]);
      finite(stage, fmt::format("{} of sphere {}", what, i + 1), p.symmetric[i]);
    }
}

}  // namespace

void check_finite(const AnalysisResult& r) {
  for (const auto& s : r.strains) finite(s.name == "liao" || s.name == "cambou" ? "liao_cambou" : s.name, s);
  if (r.rotations && r.rotations->present) finite("liao_cambou", r.rotations->rotational);
  if (r.particles) {
    for (std::size_t i = 0; i < r.particles->displacement.size(); ++i)
      for (std::size_t a = 0; a < 3; ++a)
        finite("particle_strain", fmt::format("displacement {} of sphere {}", axis(a), i + 1), r.particles->displacement[i][a]);
    finite("particle_strain", "bagi particle strain", r.particles->bagi);
    finite("particle_strain", "bestfit particle strain", r.particles->bestfit);
  }
  if (r.current_volume) finite("contacts_cur", "volume", *r.current_volume);
  if (r.stress) finite("stress", "stress", *r.stress);
  if (r.emt) {
    finite("emt", "emt.C", r.emt->emt.C);
    finite("emt", "emt.fabric_per_sphere", r.emt->emt.fabric_per_sphere);
    if (r.emt->density_corrected) {
      finite("emt", "emt.phi_measured", r.emt->density_corrected->phi_measured);
      finite("emt", "emt.density_corrected.C", r.emt->density_corrected->C);
    }
  }
  if (r.contacts) {
    finite("contact_check", "contacts.largest_deviation", r.contacts->check.largest_deviation);
    finite("contact_check", "contacts.overlap_max", r.contacts->check.overlap_max);
    finite("contact_check", "contacts.overlap_mean", r.contacts->check.overlap_mean);
  }
  if (r.volume_fraction) {
    finite("volume_fraction", "volume_fraction.fraction", r.volume_fraction->fraction);
    finite("volume_fraction", "volume_fraction.solid_volume", r.volume_fraction->solid_volume);
    finite("volume_fraction", "volume_fraction.error_bound", r.volume_fraction->error_bound);
  }
  if (r.moving_average) {
    finite("moving_average", "moving_average.average", r.moving_average->average);
    finite("moving_average", "moving_average.error_bound", r.moving_average->error_bound);
  }
}

}  // namespace grainproof::analysis
