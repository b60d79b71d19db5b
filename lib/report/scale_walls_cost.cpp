// reports/scale-walls, last section: how far grainproof's own engine goes on one machine, and when to switch to LAMMPS.
#include <algorithm>
#include <cmath>

#include "lib/report/number_format.hpp"
#include "lib/report/scale_walls_sections.hpp"

namespace grainproof::report::scale {

namespace {
void measured(ReportBuilder& r, const Data& d) {
  const Row& big = d.big;
  std::vector<const Row*> cpus;
  for (const auto& w : d.all)
    if (w.N == big.N) cpus.push_back(&w);
  std::vector<std::string> each;
  double lo = INFINITY, hi = -INFINITY, wlo = INFINITY, whi = -INFINITY;
  for (const Row* w : cpus) {
    each.push_back(w->axis + " " + fmt("%.0f", w->cpu_s) + " s CPU / " + fmt("%.0f", w->wall_s) + " s wall at load " +
                   fmt("%.1f", w->load) + "-" + fmt("%.1f", w->load_after));
    lo = std::min(lo, w->pss_cpu), hi = std::max(hi, w->pss_cpu), wlo = std::min(wlo, w->pss), whi = std::max(whi, w->pss);
  }
  r.paragraph("Measured here (the biggest packing, N = " + std::to_string(big.N) + ", " + std::to_string(cpus.size()) +
              " runs: " + join(each, ", ") + "): " + fmt("%.2e", lo) + "-" + fmt("%.2e", hi) +
              " particle-steps per CPU second on one core (wall-clock rates " + fmt("%.2e", wlo) + "-" + fmt("%.2e", whi) +
              ": the load from other work on this 2-core machine gave the process a fraction of a core), " +
              fmt("%.0f", big.bytes_per_sphere) + " bytes per sphere at peak (RSS " + fmt("%.0f", big.rss_mb) +
              " MB, with the series of the summary). The bench (bench/README.md) gives 11-17e6 "
              "particle-steps/s for N = 1e3 ... 6.4e4 on a quieter machine, 322 MB for N = 1e6.");
  std::vector<const StaticRow*> timed;
  for (const auto& [k, v] : d.statics)
    if (std::get<2>(k) == 1.0 && v.j.contains("size_cpu_s") && std::get<0>(k) == "x") timed.push_back(&v);
  std::stable_sort(timed.begin(), timed.end(),
                   [](const StaticRow* a, const StaticRow* b) { return a->j["N"].get<long long>() < b->j["N"].get<long long>(); });
  if (timed.empty()) return;
  const StaticRow& t = *timed.back();
  std::vector<std::string> smaller;
  for (std::size_t i = 0; i + 1 < timed.size(); ++i)
    smaller.push_back("N = " + std::to_string(timed[i]->j["N"].get<long long>()) + ": " +
                      fmt("%.1f", timed[i]->j["size_cpu_s"].get<double>()) + " s");
  r.paragraph(
      "The quasi-static modulus alone needs no time steps: the static solve of the same network (SciPy, "
      "conjugate gradients, one core) took " +
      fmt("%.0f", t.j["size_cpu_s"].get<double>()) + " s CPU for N = " + std::to_string(t.j["N"].get<long long>()) +
      " and all three axes (" + join(smaller, ", ") + "), where the DEM study would take ~" +
      fmt("%.1f", dem_hours(t.j["N"].get<double>(), big)) +
      " h of one core per axis. It is what to run when only C_aa of a packing is "
      "wanted; the DEM is needed for everything the static solve assumes away (inertia, damping, opening "
      "contacts, friction).");
}
}  // namespace

void cost_section(ReportBuilder& r, const Data& d) {
  const Row& big = d.big;
  r.heading(1, "How far grainproof's own engine goes on one machine");
  measured(r, d);
  r.paragraph(
      "Extrapolation for this study at the best measured CPU rate (the loading half period must stay ~17 elastic "
      "round trips, so the number of steps grows as n, i.e. N^(1/3), and the cost as N^(4/3)), per axis:");
  std::vector<std::vector<std::string>> t;
  for (double N : {1e5, 1e6, 1e7, 1e8}) {
    const double steps = static_cast<double>(big.steps) * std::pow(N / static_cast<double>(big.N), 1.0 / 3);
    t.push_back({fmt("%.0e", N), fmt("%.2e", steps), fmt("%.1e", N * steps), fmt("%.2f", dem_hours(N, big)) + " h",
                 fmt("%.2f", N * big.bytes_per_sphere / 1e9) + " GB"});
  }
  r.table({"N", "steps (relax + load, scaled with n)", "particle-steps", "one core at the measured CPU rate", "memory"}, t);
  double cpu = 0;
  for (const auto& w : d.all) cpu += w.cpu_s;
  r.paragraph(
      "When to switch to LAMMPS under MPI: grainproof is single-threaded; per core it is 3.3-4.1x faster than serial "
      "LAMMPS gran/hooke on a quiet machine (bench/README.md) and 2.5x at load 4-5 (reports/lammps-crosscheck.md, "
      "same deck). LAMMPS' spatial decomposition typically scales close to linearly while every rank keeps >= ~1e4 "
      "spheres (not measured here: this machine has 2 cores, both busy: 2 MPI ranks ran 1.8x slower than one at load 3-5, 28x at load 15), "
      "so with P cores it overtakes grainproof at P >~ 4 for N >~ 4e4. On this 2-core machine grainproof is the "
      "faster engine for every size; the 1e5 study costs minutes of one core per axis (" +
      fmt("%.0f", cpu / 60) + " min CPU for all " + std::to_string(d.all.size()) +
      " runs here). Switch when a run would take more than about a day on one core "
      "(here: N >~ 5e6 for this quasi-static study) or needs more memory than one machine has (N >~ 1e8 at " +
      fmt("%.0f", big.bytes_per_sphere) + " B/sphere), with `grainproof export lammps` and `grainproof import lammps` for the round trip.");
}

}  // namespace grainproof::report::scale
